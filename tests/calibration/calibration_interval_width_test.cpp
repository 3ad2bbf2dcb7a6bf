// The intervals' width against what the data allow, on the hard synthetic laboratory in the
// setting of `graincal bench --recovery`: six truths over φ_μ 10–60° and E_p 0.3–30 GPa, each
// calibrated to one noisy test at the truth (a packing no calibration uses), 25 × 50 mm scatter
// (2.2° of peak friction, 18 % of E50, half of it the packing's own), tolerances 1.5° and 15 %,
// three replicates, 40 runs.
//
// The width is compared with two references. The tolerance alone at the answer (what the bench
// prints as "implied"): 2 · tolerance / |sensitivity| along one parameter with the other held at
// the answer — conditional; and the true set: the parameters whose noise-free laws meet both
// targets, projected on each axis — joint. E50 rises with φ_μ as well as with E_p, so the
// region runs diagonally and the true set's E_p projection is itself 1.6–2.0 times the
// conditional width's logarithm (the joint linearised width, printed too, is close to it): the
// conditional figure is not what a perfect calibration's interval would be. The test holds the
// intervals to the true set's.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "result_lookups.hpp"
#include "synthetic_measurements.hpp"

namespace graincal::calibration {
namespace {

using testing::HardMeasurements;
using testing::HardModel;
using testing::interval;

constexpr double kReferencePa = 100e3;

/// 2 tolerances over the strongest target's sensitivity at the answer (the bench's "implied"),
/// in degrees or in ln E_p; NaN when no target moves the parameter.
double impliedWidth(const CalibrationResult& result, Parameter parameter) {
    double strongest = 0.0;
    for (const Sensitivity& s : result.uncertainty.sensitivities) {
        if (s.parameter == parameter)
            strongest = std::max(strongest, std::abs(s.tolerancesPerStep));
    }
    const double step = parameter == Parameter::Modulus ? std::log(1.1) : 1.0;
    return strongest > 0.0 ? 2.0 * step / strongest : std::nan("");
}

/// The same tolerances, jointly: the projection on `parameter` of the linearised set where both
/// targets are within tolerance at once, {δ : |J δ| ≤ 1}, J the tolerances per step of
/// (friction, E50) in (φ_μ, ln E_p). Its half-width is Σ_j |(J⁻¹)_ij| steps.
double jointImpliedWidth(const CalibrationResult& result, Parameter parameter) {
    double j[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
    for (const Sensitivity& s : result.uncertainty.sensitivities) {
        const int row = s.target == "friction_deg" ? 0 : s.target == "E_MPa" ? 1 : -1;
        const int column = s.parameter == Parameter::Friction  ? 0
                           : s.parameter == Parameter::Modulus ? 1
                                                               : -1;
        if (row >= 0 && column >= 0) j[row][column] = s.tolerancesPerStep;
    }
    const double det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    if (!(std::abs(det) > 0.0)) return std::nan("");
    const int i = parameter == Parameter::Friction ? 0 : 1;
    // Rows of J⁻¹: (d, −b)/det and (−c, a)/det.
    const double half = i == 0 ? (std::abs(j[1][1]) + std::abs(j[0][1])) / std::abs(det)
                               : (std::abs(j[1][0]) + std::abs(j[0][0])) / std::abs(det);
    const double step = i == 1 ? std::log(1.1) : 1.0;
    return 2.0 * half * step;
}

TEST(CalibrationIntervalWidth, OnTheRecoveryBenchsSettingTheEpIntervalStaysNearTheTrueSet) {
    // Before the runs at the intervals' ends (allocation.cpp, intervalRuns) the truth at 20° and
    // 3 GPa converged with E_p ×23 (1.3–29 GPa) against a true set of ×2.6: the region ran
    // along the ridge to φ_μ 5° and E_p 29 GPa, where no run was and the model's standard
    // deviation of friction was two to three times the answer's. Held: every converged answer's E_p
    // interval within 2.5 times the true set's log width (with them the six
    // give 1.4–2.0: the runs' own scatter at the answer).
    struct Truth {
        double frictionDeg;
        double modulusPa;
    };
    constexpr Truth kTruths[] = {{10, 300e6}, {20, 3e9},  {30, 30e9},
                                 {40, 1e9},   {50, 10e9}, {60, 800e6}};
    int k = 0;
    int converged = 0;
    for (const Truth& t : kTruths) {
        ++k;
        HardModel model;
        model.smallSample = true;
        model.noiseStream = 300 + static_cast<std::uint64_t>(k);
        const ParticleParameters truth{t.frictionDeg, t.modulusPa, 0.25, 0.0};
        const MacroResponse target = model.respond({truth, kReferencePa, 101});
        CalibrationRequest r;
        r.targets.peakFrictionDeg = target.peakFrictionDeg;
        r.targets.youngModulusPa = target.secantModulus50Pa;
        r.targets.referenceConfiningPa = kReferencePa;
        r.tolerances.frictionDeg = 1.5;
        r.tolerances.modulusRelative = 0.15;
        testing::searchTheStudyBounds(r);
        r.budget.maxRuns = 40;
        r.budget.replicates = 3;
        HardMeasurements lab(model);
        const CalibrationResult result = calibrate(r, lab);
        const ParameterInterval& f = interval(result, Parameter::Friction);
        const ParameterInterval& e = interval(result, Parameter::Modulus);

        // The true set: where the noise-free laws meet both targets.
        double fLow = 1e300, fHigh = -1e300, eLow = 1e300, eHigh = -1e300;
        testing::scanTheBounds(r, 280, 300, [&](const ParticleParameters& p) {
            if (!testing::trulyWithin(model, r, p)) return;
            fLow = std::min(fLow, p.frictionDeg);
            fHigh = std::max(fHigh, p.frictionDeg);
            eLow = std::min(eLow, p.youngModulusPa);
            eHigh = std::max(eHigh, p.youngModulusPa);
        });
        const bool reachable = fHigh >= fLow;
        if (!reachable) fLow = fHigh = eLow = eHigh = std::nan("");
        const bool empty = result.uncertainty.regionEmpty;
        std::printf(
            "[ widths   ] truth %2.0f° %5.2f GPa: %-12s %2d runs; φ_μ %4.1f–%4.1f (true "
            "%4.1f–%4.1f, implied %4.1f, joint %4.1f); E_p ×%5.2f (true ×%4.2f, implied ×%4.2f, "
            "joint ×%4.2f)\n",
            t.frictionDeg, t.modulusPa / 1e9, std::string(toString(result.status)).c_str(),
            result.runsUsed, f.lower, f.upper, fLow, fHigh,
            impliedWidth(result, Parameter::Friction),
            jointImpliedWidth(result, Parameter::Friction), e.upper / e.lower, eHigh / eLow,
            std::exp(impliedWidth(result, Parameter::Modulus)),
            std::exp(jointImpliedWidth(result, Parameter::Modulus)));
        // One noisy test makes the targets, so the truth itself need not meet them (its
        // expected response is a packing's scatter away): the coverage that matters here is the
        // true set's, which the hard lab's other tests assert.
        std::printf(
            "             targets %.2f° %.1f MPa; truth %s the intervals; the true set's "
            "friction ends %s, its E_p ends %s\n",
            *r.targets.peakFrictionDeg, *r.targets.youngModulusPa / 1e6,
            !empty && f.lower <= t.frictionDeg && t.frictionDeg <= f.upper &&
                    e.lower <= t.modulusPa && t.modulusPa <= e.upper
                ? "inside"
                : "outside",
            !empty && f.lower <= fLow && fHigh <= f.upper ? "inside" : "not inside",
            !empty && e.lower <= eLow && eHigh <= e.upper ? "inside" : "not inside");
        if (result.status != CalibrationStatus::Converged || !reachable) continue;
        ++converged;
        EXPECT_LE(std::log(e.upper / e.lower), 2.5 * std::log(eHigh / eLow))
            << "truth " << k << ": E_p " << e.lower << "–" << e.upper;
    }
    // Not vacuous: most of them converge.
    EXPECT_GE(converged, 4);
}

}  // namespace
}  // namespace graincal::calibration
