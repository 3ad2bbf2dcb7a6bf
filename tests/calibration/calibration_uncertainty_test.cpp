// The calibration's uncertainty and verdicts against a laboratory whose laws are not the
// surrogate's priors and whose packings scatter by a known, parameter-dependent amount
// (CoupledModel): over many independent noise streams the intervals cover the truth at their
// stated rate and are not trivially wide; a reachable target is never called infeasible and an
// unreachable one always is, with its DEM evidence; an unsettled target says what would settle
// it; the sensitivities are the model's derivatives; the other end of a trade-off is verified by
// DEM and the give-up order holds. Assertions on the result's numbers, never on its wording.

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "result_lookups.hpp"
#include "synthetic_measurements.hpp"

namespace graincal::calibration {
namespace {

using testing::CoupledMeasurements;
using testing::CoupledModel;
using testing::interval;
using testing::outcome;
using testing::scanTheBounds;
using testing::searchTheStudyBounds;
using testing::targetPoisson;

constexpr double kReferencePa = 100e3;

bool inside(const ParameterInterval& i, double value) {
    return value >= i.lower && value <= i.upper;
}

/// A truth drawn over the range the bench spans: φ_μ 12–55°, E_p 0.5–20 GPa.
ParticleParameters drawTruth(std::mt19937_64& random) {
    ParticleParameters p;
    p.frictionDeg = std::uniform_real_distribution<double>(12.0, 55.0)(random);
    p.youngModulusPa = std::pow(10.0, std::uniform_real_distribution<double>(8.7, 10.3)(random));
    return p;
}

/// Peak friction and E50 targets whose expected responses at `truth` sit `frictionOffset` and
/// `modulusOffset` tolerances from them.
CalibrationRequest twoTargets(const CoupledModel& model, const ParticleParameters& truth,
                              double frictionOffset, double modulusOffset) {
    CalibrationRequest r;
    r.tolerances.frictionDeg = 1.0;
    r.tolerances.modulusRelative = 0.10;
    r.targets.peakFrictionDeg = model.peakFriction(truth) - frictionOffset * 1.0;
    r.targets.youngModulusPa =
        model.secantModulus(truth, kReferencePa) / (1.0 + modulusOffset * 0.10);
    r.targets.referenceConfiningPa = kReferencePa;
    searchTheStudyBounds(r);
    r.budget.maxRuns = 30;
    r.budget.replicates = 3;
    return r;
}

/// The true projection on φ_μ of the parameters whose expected responses meet both targets.
std::pair<double, double> trueFrictionInterval(const CoupledModel& model,
                                               const CalibrationRequest& r) {
    double low = 1e300;
    double high = -1e300;
    scanTheBounds(r, 1400, 300, [&](const ParticleParameters& p) {
        const bool friction = std::abs(model.peakFriction(p) - *r.targets.peakFrictionDeg) <=
                              r.tolerances.frictionDeg;
        const bool modulus =
            std::abs(model.secantModulus(p, kReferencePa) / *r.targets.youngModulusPa - 1.0) <=
            r.tolerances.modulusRelative;
        if (friction && modulus) {
            low = std::min(low, p.frictionDeg);
            high = std::max(high, p.frictionDeg);
        }
    });
    return {low, high};
}

/// The smallest share of successes in `trials` that a true rate `rate` gives with probability
/// 99 % (normal approximation to the binomial, one-sided).
double lowestShare(double rate, int trials) {
    return rate - 2.33 * std::sqrt(rate * (1.0 - rate) / trials);
}

TEST(CalibrationUncertainty, IntervalsCoverTheTruthAtTheirStatedRate) {
    // Each truth meets its friction target 0.9 tolerances from the edge of the band (alternately
    // above and below) and its E50 target anywhere in it: close to the edge of the set the
    // intervals must cover, where coverage is hardest.
    constexpr int kTruths = 60;
    std::mt19937_64 random(2027);
    int covered = 0;
    int runs = 0;
    std::vector<double> widthRatios;
    for (int k = 0; k < kTruths; ++k) {
        const ParticleParameters truth = drawTruth(random);
        CoupledModel model;
        model.noiseStream = static_cast<std::uint64_t>(k) + 1;
        const double frictionOffset = k % 2 == 0 ? 0.9 : -0.9;
        const double modulusOffset = std::uniform_real_distribution<double>(-0.9, 0.9)(random);
        const CalibrationRequest request = twoTargets(model, truth, frictionOffset, modulusOffset);
        CoupledMeasurements lab(model);
        const CalibrationResult result = calibrate(request, lab);
        runs += result.runsUsed;
        const ParameterInterval& friction = interval(result, Parameter::Friction);
        const ParameterInterval& modulus = interval(result, Parameter::Modulus);
        ASSERT_FALSE(result.uncertainty.regionEmpty) << result.explanation;
        if (inside(friction, truth.frictionDeg) && inside(modulus, truth.youngModulusPa)) ++covered;
        const auto [low, high] = trueFrictionInterval(model, request);
        widthRatios.push_back((friction.upper - friction.lower) / (high - low));
    }
    std::sort(widthRatios.begin(), widthRatios.end());
    const double coverage = double(covered) / kTruths;
    std::printf(
        "[ coverage ] truth inside its 90 %% intervals in %d of %d (%.0f %%); median "
        "width of the φ_μ interval %.2f times the true one; %.1f runs per calibration\n",
        covered, kTruths, 100.0 * coverage, widthRatios[kTruths / 2], double(runs) / kTruths);
    EXPECT_GE(coverage, lowestShare(0.9, kTruths));
    // Covering by being the whole box would be no answer: the intervals stay within a small
    // multiple of the true ones.
    EXPECT_LE(widthRatios[kTruths / 2], 2.5);
}

TEST(CalibrationUncertainty, AReachableTargetIsNeverInfeasibleAndAnUnreachableOneAlways) {
    constexpr int kTruths = 25;
    std::mt19937_64 random(11);
    int converged = 0;
    int convergedTrulyWithin = 0;
    for (int k = 0; k < kTruths; ++k) {
        const ParticleParameters truth = drawTruth(random);
        CoupledModel model;
        model.noiseStream = 100 + static_cast<std::uint64_t>(k);
        CoupledMeasurements lab(model);
        const CalibrationResult reachable = calibrate(twoTargets(model, truth, 0.0, 0.0), lab);
        EXPECT_NE(reachable.status, CalibrationStatus::Infeasible) << reachable.explanation;
        if (reachable.status == CalibrationStatus::Converged) {
            ++converged;
            // Converged says the expected responses at the answer meet the targets.
            const ParticleParameters& a = reachable.parameters;
            const CalibrationRequest r = twoTargets(model, truth, 0.0, 0.0);
            if (std::abs(model.peakFriction(a) - *r.targets.peakFrictionDeg) <= 1.0 &&
                std::abs(model.secantModulus(a, kReferencePa) / *r.targets.youngModulusPa - 1.0) <=
                    0.10)
                ++convergedTrulyWithin;
        }

        // 46° of peak friction: the law saturates near 41° (42° with the stiffest grains).
        CalibrationRequest beyond = twoTargets(model, truth, 0.0, 0.0);
        beyond.targets.peakFrictionDeg = 46.0;
        CoupledMeasurements other(model);
        const CalibrationResult unreachable = calibrate(beyond, other);
        EXPECT_EQ(unreachable.status, CalibrationStatus::Infeasible) << unreachable.explanation;
        EXPECT_FALSE(unreachable.evidence.empty());
        for (const CandidateEvidence& c : unreachable.evidence)
            EXPECT_EQ(c.verdicts[0].settled, Settlement::Outside);
        EXPECT_TRUE(unreachable.uncertainty.regionEmpty);
    }
    std::printf(
        "[ verdicts ] %d of %d reachable calibrations converged, %d of them truly "
        "within tolerance\n",
        converged, kTruths, convergedTrulyWithin);
    EXPECT_GE(converged, kTruths / 2);
    EXPECT_GE(double(convergedTrulyWithin) / converged, lowestShare(0.9, converged));
}

TEST(CalibrationUncertainty, AnUnsettledTargetSaysWhatWouldSettleIt) {
    // ν scatters by 0.06 between packings and its tolerance is 0.03: ten runs cannot settle it
    // (the model's scale at the answer stays near 0.06/√n), and the budget has no more.
    CoupledModel model;
    model.poissonNoise = 4.0;
    ParticleParameters truth;
    truth.frictionDeg = 30.0;
    truth.youngModulusPa = 2e9;
    CalibrationRequest request = twoTargets(model, truth, 0.0, 0.0);
    targetPoisson(request, model.poisson(truth));
    request.tolerances.poisson = 0.03;
    request.budget.maxRuns = 10;
    CoupledMeasurements lab(model);
    const CalibrationResult result = calibrate(request, lab);
    ASSERT_EQ(result.status, CalibrationStatus::Unsettled) << result.explanation;
    const TargetOutcome& nu = outcome(result, "poisson");
    EXPECT_EQ(nu.verdict.settled, Settlement::Unsettled);
    EXPECT_GT(nu.verdict.replicatesToSettle, nu.verifiedRuns);
    EXPECT_LE(result.runsUsed, request.budget.maxRuns);
    // The count: runs enough that the model's scale, falling as one run's scatter over the
    // runs, puts t · scale inside the margin from the location to the nearer edge. At least
    // what the packings' own scatter says: (t s / margin)² with s the sample SD.
    const double level = 1.0 - (1.0 - result.verdictLevel) / 3.0;
    const boost::math::students_t_distribution<double> t(nu.verdict.degreesOfFreedom);
    const double margin = request.tolerances.poisson - std::abs(nu.error);
    if (margin > 0.0) {
        const double byScatter = std::pow(boost::math::quantile(t, level) * nu.scatter / margin, 2);
        EXPECT_GT(nu.verdict.replicatesToSettle, 0.3 * byScatter);
        EXPECT_LT(nu.verdict.replicatesToSettle, 3.0 * byScatter + 3.0);
    }
    // Or a sample with more grains, the scatter falling as 1/√grains.
    EXPECT_GT(nu.verdict.grainsFactorToSettle, 1.0);
    // Friction and E50 scatter little: they are settled.
    EXPECT_EQ(outcome(result, "friction_deg").verdict.settled, Settlement::Within);
    EXPECT_EQ(outcome(result, "E_MPa").verdict.settled, Settlement::Within);
}

TEST(CalibrationUncertainty, SensitivitiesAreTheLawsDerivativesAndNameWhatPinsEachParameter) {
    CoupledModel model;
    model.frictionNoise = model.modulusNoise = model.poissonNoise = 0.0;
    ParticleParameters truth;
    truth.frictionDeg = 25.0;
    truth.youngModulusPa = 3e9;
    const CalibrationRequest request = twoTargets(model, truth, 0.0, 0.0);
    CoupledMeasurements lab(model);
    const CalibrationResult result = calibrate(request, lab);
    ASSERT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    const ParticleParameters& a = result.parameters;
    auto sensitivity = [&](const std::string& target, Parameter p) {
        for (const Sensitivity& s : result.uncertainty.sensitivities) {
            if (s.target == target && s.parameter == p) return s;
        }
        throw std::runtime_error("no sensitivity");
    };
    // The closed form's derivatives at the answer. They come from the surrogate, fitted to the
    // handful of runs a calibration makes (seven here), whose slope across a tolerance is good
    // to a few tens of per cent where the law bends (tanh against the trend's saturation).
    ParticleParameters up = a;
    ParticleParameters down = a;
    up.frictionDeg += 0.5;
    down.frictionDeg -= 0.5;
    const double frictionSlope = model.peakFriction(up) - model.peakFriction(down);
    const Sensitivity f = sensitivity("friction_deg", Parameter::Friction);
    EXPECT_NEAR(f.derivative, frictionSlope, 0.3 * frictionSlope);
    EXPECT_NEAR(f.tolerancesPerStep, f.derivative * 1.0 / request.tolerances.frictionDeg, 0.02);
    up = down = a;
    up.youngModulusPa *= 1.01;
    down.youngModulusPa /= 1.01;
    const double modulusSlope =
        (model.secantModulus(up, kReferencePa) - model.secantModulus(down, kReferencePa)) /
        (up.youngModulusPa - down.youngModulusPa);
    const Sensitivity e = sensitivity("E_MPa", Parameter::Modulus);
    EXPECT_NEAR(e.derivative, modulusSlope, 0.15 * modulusSlope);
    // E50 ∝ E_p^0.58: a 10 % step of E_p moves ln E50 by 0.58 ln 1.1, 0.58 tolerances of 10 %.
    EXPECT_NEAR(e.tolerancesPerStep, 0.58, 0.1);
    EXPECT_EQ(interval(result, Parameter::Friction).pinnedBy, "friction_deg");
    EXPECT_EQ(interval(result, Parameter::Modulus).pinnedBy, "E_MPa");
    EXPECT_FALSE(interval(result, Parameter::Poisson).free);
    // The answer lies inside its own region, and the most probable point is in the intervals.
    EXPECT_TRUE(result.uncertainty.answerInside);
    EXPECT_TRUE(inside(interval(result, Parameter::Friction), result.uncertainty.best.frictionDeg));
    EXPECT_TRUE(
        inside(interval(result, Parameter::Modulus), result.uncertainty.best.youngModulusPa));
}

TEST(CalibrationUncertainty, TheOtherEndOfATradeOffIsVerifiedByDemBeforeInfeasible) {
    // With E_p fixed, friction and ν both follow φ_μ: 25° of peak friction needs φ_μ ≈ 9°,
    // ν = 0.27 needs φ_μ ≈ 46°.
    CoupledModel model;
    model.frictionNoise = model.modulusNoise = model.poissonNoise = 0.3;
    CalibrationRequest request;
    request.targets.peakFrictionDeg = 25.0;
    targetPoisson(request, 0.27);
    request.tolerances.poisson = 0.01;
    request.bounds.youngModulusPa[0] = request.bounds.youngModulusPa[1] = 1e9;
    request.budget.maxRuns = 30;
    CoupledMeasurements lab(model);
    const CalibrationResult result = calibrate(request, lab);
    ASSERT_EQ(result.status, CalibrationStatus::Infeasible) << result.explanation;
    ASSERT_EQ(result.evidence.size(), 2u);
    // One candidate meets friction and misses ν beyond its scatter, the other the reverse.
    int frictionEnds = 0;
    int poissonEnds = 0;
    for (const CandidateEvidence& c : result.evidence) {
        const bool frictionMet = std::abs(c.mean[0] - 25.0) <= 1.0;
        const bool poissonMet = std::abs(c.mean[1] - 0.27) <= 0.01;
        frictionEnds += frictionMet && c.verdicts[1].settled == Settlement::Outside;
        poissonEnds += poissonMet && c.verdicts[0].settled == Settlement::Outside;
    }
    EXPECT_EQ(frictionEnds, 1) << result.explanation;
    EXPECT_EQ(poissonEnds, 1) << result.explanation;
    EXPECT_TRUE(outcome(result, "poisson").relaxed);
    EXPECT_TRUE(result.uncertainty.regionEmpty ||
                result.uncertainty.targets == std::vector<std::string>{"friction_deg"});
}

/// Two targets that both follow φ_μ alone (E_p fixed), asked at values no φ_μ gives together.
CalibrationResult conflictOf(CalibrationRequest request) {
    CoupledModel model;
    model.frictionNoise = model.modulusNoise = model.poissonNoise = 0.0;
    request.bounds.youngModulusPa[0] = request.bounds.youngModulusPa[1] = 1e9;
    request.budget.maxRuns = 30;
    CoupledMeasurements lab(model);
    return calibrate(request, lab);
}

TEST(CalibrationUncertainty, AtEqualWeightsTheGiveUpOrderIsPoissonThenEThenResidualFriction) {
    // At E_p = 1 GPa, peak friction 25° needs φ_μ ≈ 9° and E50 15 MPa φ_μ ≈ 20°: E gives way.
    CalibrationRequest frictionAndModulus;
    frictionAndModulus.targets.peakFrictionDeg = 25.0;
    frictionAndModulus.targets.youngModulusPa = 15e6;
    CalibrationResult r = conflictOf(frictionAndModulus);
    EXPECT_EQ(r.status, CalibrationStatus::Infeasible) << r.explanation;
    EXPECT_TRUE(outcome(r, "E_MPa").relaxed) << r.explanation;
    EXPECT_FALSE(outcome(r, "friction_deg").relaxed);
    EXPECT_TRUE(outcome(r, "friction_deg").withinTolerance) << r.explanation;

    // Residual friction 25.5° needs φ_μ ≈ 28°: residual gives way before peak friction.
    CalibrationRequest peakAndResidual;
    peakAndResidual.targets.peakFrictionDeg = 25.0;
    peakAndResidual.targets.residualFrictionDeg = 25.5;
    r = conflictOf(peakAndResidual);
    EXPECT_EQ(r.status, CalibrationStatus::Infeasible) << r.explanation;
    EXPECT_TRUE(outcome(r, "residual_friction_deg").relaxed) << r.explanation;
    EXPECT_TRUE(outcome(r, "friction_deg").withinTolerance) << r.explanation;

    // E50 12 MPa needs φ_μ ≈ 13°, ν = 0.27 φ_μ ≈ 46°: ν gives way before E.
    CalibrationRequest modulusAndPoisson;
    modulusAndPoisson.targets.youngModulusPa = 12e6;
    targetPoisson(modulusAndPoisson, 0.27);
    modulusAndPoisson.tolerances.poisson = 0.01;
    r = conflictOf(modulusAndPoisson);
    EXPECT_EQ(r.status, CalibrationStatus::Infeasible) << r.explanation;
    EXPECT_TRUE(outcome(r, "poisson").relaxed) << r.explanation;
    EXPECT_TRUE(outcome(r, "E_MPa").withinTolerance) << r.explanation;
}

TEST(CalibrationUncertainty, StudyScatterMakesTheReadmeExampleUnsettledNotInfeasible) {
    // The README's φ 32°, E50 20 MPa, ν 0.3 with the study's scatter between packings (≈ 1°,
    // 14 % and 0.09 at φ_μ ≈ 20°): a parameter set meets all three on the mean, so the answer
    // is never infeasible; ν cannot be settled with three packings, and the answer says so.
    CoupledModel model;
    model.frictionNoise = 1.7;
    model.modulusNoise = 2.5;
    model.poissonNoise = 5.5;
    CalibrationRequest request;
    request.targets.peakFrictionDeg = 32.0;
    request.targets.youngModulusPa = 20e6;
    targetPoisson(request, 0.30);
    request.budget.maxRuns = 60;
    for (std::uint64_t stream = 1; stream <= 5; ++stream) {
        model.noiseStream = stream;
        CoupledMeasurements lab(model);
        const CalibrationResult result = calibrate(request, lab);
        EXPECT_NE(result.status, CalibrationStatus::Infeasible) << result.explanation;
        EXPECT_LE(result.runsUsed, 60);
        for (const TargetOutcome& o : result.targets) {
            if (o.verdict.settled != Settlement::Unsettled) continue;
            EXPECT_TRUE(o.verdict.replicatesToSettle > o.verifiedRuns ||
                        o.verdict.replicatesToSettle == -1)
                << o.name;
        }
        std::printf("[ readme   ] stream %d: %s after %d runs, ν %s\n", int(stream),
                    std::string(toString(result.status)).c_str(), result.runsUsed,
                    std::string(toString(outcome(result, "poisson").verdict.settled)).c_str());
    }
}

}  // namespace
}  // namespace graincal::calibration
