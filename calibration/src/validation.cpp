// validateCalibrationRequest: every field of a calibration request checked against its physical
// range, each error naming the field by the JSON name the service uses.

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "graincal/calibration/report_measurements.hpp"
#include "graincal/interpretation/argument_checks.hpp"

namespace graincal::calibration {

namespace {

using interpretation::detail::formatNumber;

[[noreturn]] void refuse(const std::string& field, const std::string& message) {
    throw std::invalid_argument(field + ": " + message);
}

void requireFrictionAngle(const std::string& field, double deg) {
    if (!std::isfinite(deg) || deg < 0.0 || deg >= 90.0)
        refuse(field, formatNumber(deg) + "° is not a friction angle in [0, 90)");
}

void requirePoisson(const std::string& field, double nu) {
    if (!std::isfinite(nu) || nu <= -1.0 || nu >= 0.5)
        refuse(field, formatNumber(nu) + " is not a Poisson's ratio in (−1, 0.5)");
}

void requirePositive(const std::string& field, double value, const std::string& what) {
    if (!std::isfinite(value) || !(value > 0.0))
        refuse(field, formatNumber(value) + " must be a positive " + what);
}

void requireWeight(const std::string& field, double weight) {
    if (!std::isfinite(weight) || weight < 0.0)
        refuse(field, formatNumber(weight) + " must be a weight ≥ 0 (0: report, do not calibrate)");
}

void requireOrdered(const std::string& field, const double (&range)[2]) {
    if (!(range[0] <= range[1]))
        refuse(field, "the lower bound " + formatNumber(range[0]) + " exceeds the upper bound " +
                          formatNumber(range[1]));
}

// E_oed^ref is read on primary loading between the stages around the reference stress.
void validateOedometerTarget(const CalibrationTargets& t) {
    if (!t.oedometerModulusPa) return;
    requirePositive("targets.E_oed_MPa", *t.oedometerModulusPa, "oedometric modulus");
    std::vector<double> stagesKPa;
    for (const double pa : oedometerStagesPaOf(t))
        stagesKPa.push_back(pa / 1e3);
    const std::string problem =
        oedometerStagesProblem(stagesKPa, t.referenceConfiningPa / 1e3, "reference_confining_kPa");
    if (!problem.empty()) refuse("targets.oedometer_stages_kPa", problem);
}

void validateTargets(const CalibrationTargets& t) {
    if (!t.peakFrictionDeg && !t.residualFrictionDeg && !t.youngModulusPa && !t.poissonRatio &&
        !t.dilatancyDeg && !t.stressExponent && !t.oedometerModulusPa)
        refuse("targets",
               "at least one target (friction_deg, residual_friction_deg, E_MPa, "
               "E_oed_MPa, poisson, psi_deg, m) is needed");
    if (t.peakFrictionDeg) requireFrictionAngle("targets.friction_deg", *t.peakFrictionDeg);
    if (t.residualFrictionDeg)
        requireFrictionAngle("targets.residual_friction_deg", *t.residualFrictionDeg);
    if (t.peakFrictionDeg && t.residualFrictionDeg &&
        t.frictionDefinition == FrictionDefinition::Residual)
        refuse("targets.residual_friction_deg",
               "friction_deg under friction_definition residual is already the residual "
               "friction: give one of them");
    if (t.youngModulusPa) requirePositive("targets.E_MPa", *t.youngModulusPa, "Young's modulus");
    if (t.poissonRatio) requirePoisson("targets.poisson", *t.poissonRatio);
    // ψ of a dilating sand: 0 (critical state; the stage reads a contracting sample as 0) up to
    // below 45°, where sin ψ = 1/√2 would need the sample to grow laterally as fast as it
    // shortens; dense sands reach about 20° (Bolton).
    if (t.dilatancyDeg &&
        (!std::isfinite(*t.dilatancyDeg) || *t.dilatancyDeg < 0.0 || *t.dilatancyDeg >= 45.0))
        refuse("targets.psi_deg",
               formatNumber(*t.dilatancyDeg) + "° is not a dilatancy angle in [0, 45)");
    requirePositive("targets.reference_confining_kPa", t.referenceConfiningPa, "confining stress");
    validateOedometerTarget(t);
    if (!t.stressExponent) return;
    // Hardening Soil's m: 0 < m ≤ 1 (0.5 for sands, 1 for soft clays; PLAXIS's range).
    if (!std::isfinite(*t.stressExponent) || *t.stressExponent <= 0.0 || *t.stressExponent > 1.0)
        refuse("targets.m",
               formatNumber(*t.stressExponent) + " is not a stress exponent m of E50 in (0, 1]");
    if (!t.youngModulusPa || t.modulusDefinition != ModulusDefinition::Secant50)
        refuse("targets.m",
               "m is E50's stress exponent: it needs E50^ref, targets.E_MPa under E_definition "
               "E50 (at reference_confining_kPa)");
    const double second = secondConfiningPaOf(t);
    requirePositive("targets.second_confining_kPa", second, "confining stress");
    if (std::abs(second / t.referenceConfiningPa - 1.0) < 0.1)
        refuse("targets.second_confining_kPa",
               formatNumber(second / 1e3) + " kPa must differ from reference_confining_kPa (" +
                   formatNumber(t.referenceConfiningPa / 1e3) +
                   " kPa) by at least 10 %: m is the slope between the two");
}

void validateTolerances(const CalibrationTolerances& t) {
    requirePositive("tolerances.friction_deg", t.frictionDeg, "tolerance");
    requirePositive("tolerances.E_relative", t.modulusRelative, "tolerance");
    requirePositive("tolerances.poisson", t.poisson, "tolerance");
    requirePositive("tolerances.psi_deg", t.dilatancyDeg, "tolerance");
    requirePositive("tolerances.m", t.stressExponent, "tolerance");
    requirePositive("tolerances.E_oed_relative", t.oedometerModulusRelative, "tolerance");
    requireWeight("weights.friction", t.frictionWeight);
    requireWeight("weights.E", t.modulusWeight);
    requireWeight("weights.poisson", t.poissonWeight);
    requireWeight("weights.psi", t.dilatancyWeight);
    requireWeight("weights.m", t.stressExponentWeight);
    requireWeight("weights.E_oed", t.oedometerModulusWeight);
}

void validateWeights(const CalibrationRequest& r) {
    const CalibrationTargets& t = r.targets;
    const CalibrationTolerances& w = r.tolerances;
    const bool anyWeighted =
        ((t.peakFrictionDeg || t.residualFrictionDeg) && w.frictionWeight > 0) ||
        (t.youngModulusPa && w.modulusWeight > 0) || (t.poissonRatio && w.poissonWeight > 0) ||
        (t.dilatancyDeg && w.dilatancyWeight > 0) ||
        (t.stressExponent && w.stressExponentWeight > 0) ||
        (t.oedometerModulusPa && w.oedometerModulusWeight > 0);
    if (!anyWeighted) refuse("weights", "every target has weight 0: there is nothing to calibrate");
}

void validateBounds(const ParameterBounds& b) {
    for (double deg : b.frictionDeg)
        requireFrictionAngle("bounds.friction_deg", deg);
    requireOrdered("bounds.friction_deg", b.frictionDeg);
    for (double e : b.youngModulusPa)
        requirePositive("bounds.E_MPa", e, "particle Young's modulus");
    requireOrdered("bounds.E_MPa", b.youngModulusPa);
    for (double nu : b.poissonRatio)
        requirePoisson("bounds.poisson", nu);
    requireOrdered("bounds.poisson", b.poissonRatio);
    for (double mu : b.rollingResistance) {
        if (!std::isfinite(mu) || mu < 0.0)
            refuse("bounds.rolling_resistance",
                   formatNumber(mu) + " is not a rolling resistance coefficient (≥ 0)");
    }
    requireOrdered("bounds.rolling_resistance", b.rollingResistance);
}

void validateBudget(const CalibrationBudget& b) {
    if (b.maxRuns < 1) refuse("budget.max_runs", std::to_string(b.maxRuns) + " must be ≥ 1");
    requirePositive("budget.max_seconds", b.maxSeconds, "number of seconds");
    if (b.replicates < 1)
        refuse("budget.replicates", std::to_string(b.replicates) + " must be ≥ 1");
}

}  // namespace

void validateCalibrationRequest(const CalibrationRequest& request) {
    validateTargets(request.targets);
    validateTolerances(request.tolerances);
    validateWeights(request);
    validateBounds(request.bounds);
    validateBudget(request.budget);
}

}  // namespace graincal::calibration
