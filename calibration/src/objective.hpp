#pragma once
// The targets of a calibration and how far a value is from each. The error that the search
// minimises and the progress reports is normalised by the tolerance, so that targets in degrees,
// pascals and pure numbers weigh alike:
//     e = (value − target) / tol               friction, ν
//     e = ln(value / target) / ln(1 + tol)     E (relative tolerance; symmetric in log space)
// and the weighted normalised error of several targets is sqrt(Σ w e² / Σ w), ≤ 1 when all are
// within tolerance. The error reported to the user is value − target (relative for E).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "graincal/calibration/calibration.hpp"

namespace graincal::calibration::detail {

/// Dilatancy: ψ at the peak dilatancy rate (MacroResponse::dilatancyAngleDeg), absolute
/// tolerance in degrees, modelled as itself. StressExponent: Hardening Soil's m of E50, per
/// packing from a run and its twin at the second stress (MacroResponse::stressExponent);
/// absolute tolerance, modelled as itself.
/// OedometerModulus: E_oed^ref, per packing from a reference run's oedometer twin
/// (MacroResponse::oedometerModulusPa); a modulus like E: relative tolerance, ln(E_oed/E_p).
enum class TargetKind {
    PeakFriction,
    ResidualFriction,
    Modulus,
    Poisson,
    Dilatancy,
    StressExponent,
    OedometerModulus
};

/// A modulus: a relative tolerance and error, modelled as ln(value/E_p) (E and E_oed^ref).
inline bool isModulus(TargetKind kind) {
    return kind == TargetKind::Modulus || kind == TargetKind::OedometerModulus;
}

struct TargetSpec {
    TargetKind kind = TargetKind::PeakFriction;
    std::string name;  ///< the JSON key: "friction_deg", "E_MPa", ...
    double value = 0.0;
    double tolerance = 0.0;
    double weight = 1.0;
    // The definitions' defaults are the request's (CalibrationTargets, itself held equal to the
    // calibration request table): one declaration, so the optimizer and the service agree.
    ModulusDefinition modulus = CalibrationTargets{}.modulusDefinition;
    FrictionDefinition friction = CalibrationTargets{}.frictionDefinition;
    PoissonDefinition poisson = CalibrationTargets{}.poissonDefinition;
};

/// A target with weight 0 is monitored: reported and verified, but neither searched for nor
/// required for convergence.
inline bool calibrated(const TargetSpec& target) {
    return target.weight > 0.0;
}

/// The request's targets in a fixed order: peak friction, residual friction, E, m, E_oed, ν, ψ.
std::vector<TargetSpec> targetSpecs(const CalibrationRequest& request);

/// The measured value of a target, or nothing when the run failed or the field is unusable.
std::optional<double> observedValue(const TargetSpec& target, const MacroResponse& response);

/// m of E50 ∝ σ^m from a packing's E50 at two stresses: ln(E2/E1)/ln(σ2/σ1); NaN unless both
/// moduli are positive and finite.
double pairedStressExponent(double modulus1Pa, double confining1Pa, double modulus2Pa,
                            double confining2Pa);

/// What the surrogate models: the value itself, or ln(E/E_p) for a modulus (dimensionless, and
/// its scatter relative).
double modelVariable(const TargetSpec& target, double value, const ParticleParameters& parameters);
/// modelVariable's inverse: the value in the target's unit whose model variable is `modelled`.
double responseValue(const TargetSpec& target, double modelled,
                     const ParticleParameters& parameters);

double normalisedError(const TargetSpec& target, double value);
/// value − target, relative for E.
double reportedError(const TargetSpec& target, double value);
bool withinTolerance(const TargetSpec& target, double value);
/// sqrt(Σ w e² / Σ w) over the calibrated targets, `values` in target order.
double weightedError(std::span<const TargetSpec> targets, std::span<const double> values);

/// A value in the target's natural units for messages: "29.1°", "45.2 MPa", "0.31".
std::string describeValue(const TargetSpec& target, double value);
/// "0.299 MPa", "38.1 MPa", "3.14 GPa", "2410 GPa".
std::string describeModulus(double pa);
/// A difference or tolerance in the target's units, three significant digits: "0.05°", "1.2 %"
/// (relative for E), "0.001".
std::string describeDifference(const TargetSpec& target, double difference);
/// "peak friction", "measured peak friction", "residual friction", "E50", "E_initial", "E_ur",
/// "Poisson's ratio", "ν50", "ν_ur", "dilatancy angle ψ", "E50's stress exponent m",
/// "E_oed^ref".
std::string describeTarget(const TargetSpec& target);

}  // namespace graincal::calibration::detail
