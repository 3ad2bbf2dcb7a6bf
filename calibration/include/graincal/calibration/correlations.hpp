#pragma once
// Micro → macro correlations fitted to a set of virtual tests, in the study's forms where it had
// one (Ferreira 2016, ch. 4):
//
// - peak and residual friction against φ_μ, the rational saturation of its eq. 4.17/4.18,
//       φ = a + b φ_μ/(c + d φ_μ),
//   whose b, c, d are defined only up to a common factor; it is fitted and reported with d = 1,
//   φ = a + b φ_μ/(c + φ_μ): a is the friction of frictionless spheres, a + b the asymptote, c
//   the φ_μ at half the rise (the study's peak law is a = 4.97, b = 47.27, c = 29.07°);
// - Janbu's law E_i/p_a = K (σ_c/p_a)^n for each φ_μ (eq. 4.5), and its parameters against φ_μ:
//   K linear in φ_μ (eq. 4.15, which the study forced through the origin), n = a − b ln(φ_μ + 1)
//   (eq. 4.16, natural logarithm);
// - Poisson's ratio, ν = a + b φ_μ + c ln(σ_c/p_a) (the study: ν falls with φ_μ and σ_c);
// - the particle-stiffness scaling. Hertzian grains have no stiffness but E_p, so E/E_p depends
//   on σ_c/E_p alone (and on φ_μ, ν_p, μ_r): E/E_p = A (σ_c/E_p)^m, i.e. E ∝ E_p^(1−m) σ_c^m,
//   with one m and an A per (φ_μ, ν_p, μ_r). It is checked by leaving each E_p out in turn,
//   predicting its tests from the others and comparing with what was measured.
//
// Each correlation says over what it was fitted: the range of every input with spread, and the
// values of those held fixed ("valid for φ_μ in [10, 60]°, σ_c in [50, 200] kPa; at E_p = 800 MPa,
// ν_p = 0.25, μ_r = 0"). Failed runs (ok = false) are skipped; data that cannot support a fit
// give a correlation with quality.ok = false and a message, never an exception.

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "graincal/interpretation/fit_quality.hpp"

namespace graincal::calibration {

struct InputRange {
    std::string
        name;  ///< "friction_deg", "confining_kPa", "E_MPa", "poisson", "rolling_resistance"
    std::string unit;  ///< "deg", "kPa", "MPa", ""
    double min = 0.0;
    double max = 0.0;
};

/// A prediction for data left out of the fit, against the measurement.
struct CorrelationCheck {
    std::string description;
    double predicted = 0.0;
    double measured = 0.0;
    double relativeError = 0.0;  ///< predicted / measured − 1
};

struct Correlation {
    std::string name;      ///< e.g. "peak_friction", "janbu_K", "stiffness_scaling_secant50"
    std::string equation;  ///< the fitted law, e.g. "φ_peak = a + b·φ_μ/(c + φ_μ)"
    std::vector<std::pair<std::string, double>> parameters;  ///< in the equation's order
    interpretation::FitQuality quality;                      ///< ok, R², RMSE, points, parameters
    std::vector<InputRange> ranges;  ///< the inputs the fit spanned, in the model's units
    std::string validity;            ///< the same, in words, with the inputs held fixed
    std::vector<CorrelationCheck> checks;

    /// A parameter by name; throws std::out_of_range when there is none.
    double parameter(std::string_view name) const;
};

/// y = a + b x/(c + x), c > 0: for each c (a log-spaced scan, then golden-section refinement in
/// ln c) a and b are a straight-line fit, so no starting guess is needed. Throws
/// std::invalid_argument for fewer than 3 points, arrays of different length, or negative x.
struct RationalSaturationFit {
    double a = 0.0;
    double b = 0.0;
    double c = 0.0;
    interpretation::FitQuality quality;
    double value(double x) const { return a + b * x / (c + x); }
};
RationalSaturationFit fitRationalSaturation(std::span<const double> x, std::span<const double> y);

Correlation correlatePeakFriction(std::span<const Measurement> measurements);
Correlation correlateResidualFriction(std::span<const Measurement> measurements);
/// One "janbu_initial_modulus" per parameter set with two or more confining stresses, then
/// "janbu_K" and "janbu_n" against φ_μ for each (E_p, ν_p, μ_r) with two or more φ_μ.
std::vector<Correlation> correlateJanbu(std::span<const Measurement> measurements);
Correlation correlatePoisson(std::span<const Measurement> measurements);
Correlation correlateStiffnessScaling(std::span<const Measurement> measurements,
                                      ModulusDefinition modulus);

/// Every correlation above that the data support (quality.ok), in that order.
std::vector<Correlation> fitCorrelations(std::span<const Measurement> measurements);

}  // namespace graincal::calibration
