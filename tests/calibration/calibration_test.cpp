// Calibration against SyntheticModel, whose laws have the study's forms but not the surrogate's
// prior constants (model_run_backend.hpp): the figures the tests expect are the closed form's,
// inverted by hand; the claims are checked on the result's numbers and codes, never its words.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "result_lookups.hpp"
#include "synthetic_measurements.hpp"

namespace graincal::calibration {
namespace {

using testing::interval;
using testing::outcome;
using testing::SyntheticMeasurements;
using testing::SyntheticModel;
using testing::targetPoisson;

constexpr double kReferencePa = 100e3;

/// Targets the synthetic model produces at known parameters.
CalibrationRequest requestFor(const SyntheticModel& model, const ParticleParameters& truth) {
    CalibrationRequest r;
    r.targets.peakFrictionDeg = model.peakFriction(truth);
    r.targets.youngModulusPa = model.secantModulus(truth, kReferencePa);
    r.targets.modulusDefinition = ModulusDefinition::Secant50;
    targetPoisson(r, model.poisson(truth));
    r.targets.referenceConfiningPa = kReferencePa;
    r.budget.maxRuns = 20;
    r.budget.replicates = 3;
    return r;
}

/// The parameters that made the targets lie in the answer's 90 % intervals.
void expectInsideIntervals(const CalibrationResult& result, const ParticleParameters& truth) {
    const ParameterInterval& f = interval(result, Parameter::Friction);
    const ParameterInterval& e = interval(result, Parameter::Modulus);
    EXPECT_FALSE(result.uncertainty.regionEmpty);
    EXPECT_LE(f.lower, truth.frictionDeg) << result.explanation;
    EXPECT_GE(f.upper, truth.frictionDeg) << result.explanation;
    EXPECT_LE(e.lower, truth.youngModulusPa) << result.explanation;
    EXPECT_GE(e.upper, truth.youngModulusPa) << result.explanation;
}

void expectAllWithinTolerance(const CalibrationResult& result) {
    for (const TargetOutcome& o : result.targets) {
        EXPECT_TRUE(o.withinTolerance)
            << o.name << " verified " << o.verified << " against " << o.target;
        EXPECT_LE(std::abs(o.error), o.tolerance) << o.name;
        EXPECT_TRUE(o.reachable) << o.name;
    }
}

ParticleParameters truth() {
    ParticleParameters p;
    p.frictionDeg = 35.0;
    p.youngModulusPa = 2e9;
    p.poissonRatio = 0.25;
    p.rollingResistance = 0.0;
    return p;
}

TEST(Calibration, RecoversKnownParametersOfSyntheticModelInFewRuns) {
    const SyntheticModel model;
    SyntheticMeasurements lab(model);
    CalibrationRequest request = requestFor(model, truth());
    // Tight enough that meeting them pins the parameters down (dφ_peak/dφ_μ ≈ 0.4 at 35°).
    request.tolerances.frictionDeg = 0.5;
    request.tolerances.modulusRelative = 0.05;
    request.tolerances.poisson = 0.02;
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    EXPECT_EQ(result.stop, StopReason::Converged);
    // dφ_peak/dφ_μ = b c/(c + φ_μ)² = 0.256 at 35°: 0.5° of tolerance leaves ±1.95° of φ_μ. E50 ∝
    // E_p^0.6 and ∂ln E50/∂φ_μ = 0.0063/°: 5 % of E50 and those 1.95° leave ±11 % of E_p.
    EXPECT_NEAR(result.parameters.frictionDeg, 35.0, 1.95);
    EXPECT_NEAR(result.parameters.youngModulusPa / 2e9, 1.0, 0.11);
    expectAllWithinTolerance(result);
    expectInsideIntervals(result, truth());
    EXPECT_LE(result.runsUsed, 20);
    EXPECT_EQ(result.runsUsed, lab.newRuns());
    EXPECT_EQ(result.verification.size(), 3u);
    // m = 0.4, not the prior's 1/3: the data span E_p, so σ_c/E_p, and the fit finds it.
    EXPECT_NEAR(result.stiffnessExponent, 0.4, 0.05);
    // The surrogate's prediction stands next to the DEM mean, and is close to it.
    EXPECT_NEAR(outcome(result, "friction_deg").predicted, outcome(result, "friction_deg").verified,
                0.5);
    std::printf("[ runs     ] exact targets: %d new runs, %d verifications\n", result.runsUsed,
                result.iterations);
}

TEST(Calibration, ConvergesWithinToleranceOnNoisyReplicates) {
    SyntheticModel model;
    model.frictionNoiseDeg = 0.3;
    model.modulusNoise = 0.03;
    model.poissonNoise = 0.01;
    SyntheticMeasurements lab(model);
    CalibrationRequest request = requestFor(SyntheticModel{}, truth());
    request.budget.maxRuns = 25;
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    expectAllWithinTolerance(result);
    // Converged says the expected responses (the noise-free law) at the answer meet the targets.
    const SyntheticModel exact;
    EXPECT_LE(std::abs(exact.peakFriction(result.parameters) - *request.targets.peakFrictionDeg),
              request.tolerances.frictionDeg);
    EXPECT_LE(std::abs(exact.secantModulus(result.parameters, kReferencePa) /
                           *request.targets.youngModulusPa -
                       1.0),
              request.tolerances.modulusRelative);
    expectInsideIntervals(result, truth());
    EXPECT_LE(result.runsUsed, 25);
    // Replicates scatter, and the scatter is reported.
    EXPECT_GT(outcome(result, "friction_deg").scatter, 0.0);
    EXPECT_EQ(outcome(result, "friction_deg").verifiedRuns, 3);
    std::printf("[ runs     ] noisy targets: %d new runs, %d verifications\n", result.runsUsed,
                result.iterations);
}

TEST(Calibration, AMissWithinTheScatterIsSettledOnMorePackings) {
    // The parameters are fixed at the truth, so only more packings can tell noise from a real
    // miss: packings 1–3 give ν 0.012 high on average (scatter 0.01), packings 4–6 as much low.
    class Scattered : public SyntheticMeasurements {
      public:
        std::vector<Measurement> measure(const std::vector<MeasurementRequest>& r) override {
            static constexpr double kOffset[] = {0.002, 0.012, 0.022, -0.022, -0.012, -0.002};
            std::vector<Measurement> out = SyntheticMeasurements::measure(r);
            for (Measurement& m : out)
                m.response.poissonRatio += kOffset[(m.request.seed - 1) % 6];
            return out;
        }
    };
    Scattered lab;
    CalibrationRequest request = requestFor(lab.model(), truth());
    request.tolerances.poisson = 0.01;
    request.bounds.frictionDeg[0] = request.bounds.frictionDeg[1] = truth().frictionDeg;
    request.bounds.youngModulusPa[0] = request.bounds.youngModulusPa[1] = truth().youngModulusPa;
    const CalibrationResult result = calibrate(request, lab);
    // The first three packings' mean (0.012 high) misses; the model's probability that the
    // expected ν is within 0.01 settles only once the low packings have pulled it back: more
    // than the 3 replicates, every run at the answer, and a mean within tolerance.
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    EXPECT_GT(outcome(result, "poisson").verifiedRuns, 3);
    EXPECT_EQ(result.verification.size(),
              static_cast<std::size_t>(outcome(result, "poisson").verifiedRuns));
    EXPECT_LE(std::abs(outcome(result, "poisson").error), request.tolerances.poisson);
    EXPECT_EQ(result.runsUsed, outcome(result, "poisson").verifiedRuns);
    EXPECT_LE(result.runsUsed, request.budget.maxRuns);
}

TEST(Calibration, ConvergesWhenTheModelIsNotTheSurrogatesTrend) {
    // A stiffness exponent of 0.45, a friction law unlike the study's and a stiffness that
    // grows with φ_μ unlike the trend's s: the verification loop has to correct the trend.
    SyntheticModel model;
    model.stiffnessExponent = 0.45;
    model.frictionBaseDeg = 12.0;
    model.frictionGainDeg = 30.0;
    model.frictionSaturationDeg = 8.0;
    SyntheticMeasurements lab(model);
    ParticleParameters p = truth();
    p.frictionDeg = 22.0;
    p.youngModulusPa = 30e9;
    CalibrationRequest request = requestFor(model, p);
    request.targets.poissonRatio.reset();
    request.targets.modulusDefinition = ModulusDefinition::Initial;
    request.targets.youngModulusPa = 1.8 * model.secantModulus(p, kReferencePa);
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    expectAllWithinTolerance(result);
    EXPECT_LE(result.runsUsed, 20);
    EXPECT_NEAR(result.stiffnessExponent, 0.45, 0.05);
    std::printf("[ runs     ] m = 0.45 model: %d new runs\n", result.runsUsed);
}

/// A calibration to 46° of peak friction at 60 MPa with μ_r searched up to
/// `rollingResistanceMax`: smooth spheres give 9 + 40 · 89/107 = 42.3° at most (φ_μ = 89°).
CalibrationResult calibrateAboveSmoothSpheres(double rollingResistanceMax) {
    const SyntheticModel model;
    SyntheticMeasurements lab(model);
    CalibrationRequest request;
    request.targets.peakFrictionDeg = 46.0;
    request.targets.youngModulusPa = 60e6;
    request.bounds.rollingResistance[1] = rollingResistanceMax;
    request.budget.maxRuns = 30;
    return calibrate(request, lab);
}

TEST(Calibration, FrictionAboveSmoothSpheresIsInfeasibleWithoutRollingResistance) {
    const CalibrationResult result = calibrateAboveSmoothSpheres(0.0);
    EXPECT_EQ(result.status, CalibrationStatus::Infeasible) << result.explanation;
    const TargetOutcome& friction = outcome(result, "friction_deg");
    EXPECT_FALSE(friction.reachable);
    EXPECT_TRUE(outcome(result, "E_MPa").reachable);
    EXPECT_TRUE(outcome(result, "E_MPa").withinTolerance) << result.explanation;
    // The nearest reachable answer: as much friction as the bounds give.
    EXPECT_GT(result.parameters.frictionDeg, 85.0);
    EXPECT_NEAR(friction.reachableMax, 9.0 + 40.0 * 89.0 / 107.0, 0.5);
    // What would reach it: allowing rolling resistance (φ_μ is at its bound already).
    ASSERT_TRUE(friction.remedy.has_value()) << result.explanation;
    EXPECT_EQ(friction.remedy->field, "bounds.rolling_resistance");
    EXPECT_EQ(friction.remedy->end, BoundsRemedy::End::Upper);
    EXPECT_FALSE(outcome(result, "E_MPa").remedy.has_value());
    EXPECT_FALSE(result.conflict.has_value());
    EXPECT_LE(result.runsUsed, 30);
    std::printf("[ runs     ] infeasible friction: %d new runs\n", result.runsUsed);
}

TEST(Calibration, RollingResistanceReachesFrictionAboveSmoothSpheres) {
    const CalibrationResult result = calibrateAboveSmoothSpheres(0.3);
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    expectAllWithinTolerance(result);
    EXPECT_GT(result.parameters.rollingResistance, 0.0);
    EXPECT_LE(result.runsUsed, 30);
    std::printf("[ runs     ] friction with rolling resistance: %d new runs\n", result.runsUsed);
}

TEST(Calibration, PoissonRatioNoParametersGiveIsInfeasible) {
    const SyntheticModel model;
    SyntheticMeasurements lab(model);
    CalibrationRequest request = requestFor(model, truth());
    targetPoisson(request, 0.15);  // the model spans 0.284 (φ_μ = 89°) to 0.44
    request.tolerances.poisson = 0.02;
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.status, CalibrationStatus::Infeasible) << result.explanation;
    const TargetOutcome& nu = outcome(result, "poisson");
    EXPECT_FALSE(nu.reachable);
    EXPECT_TRUE(outcome(result, "friction_deg").reachable);
    EXPECT_NEAR(nu.reachableMin, 0.44 - 0.2 * 89.0 / 114.0, 0.02);
    // ν_p is fixed: freeing it is the first thing to try.
    ASSERT_TRUE(nu.remedy.has_value());
    EXPECT_EQ(nu.remedy->field, "bounds.poisson");
    EXPECT_EQ(nu.remedy->end, BoundsRemedy::End::Either);
    EXPECT_LE(result.runsUsed, 20);
}

TEST(Calibration, AModulusOutOfReachLeavesTheOtherTargetsMet) {
    const SyntheticModel model;
    SyntheticMeasurements lab(model);
    CalibrationRequest request = requestFor(model, truth());
    request.targets.youngModulusPa = 1e9;     // 1 GPa of soil modulus ...
    request.bounds.youngModulusPa[1] = 10e9;  // ... needs E_p far above 10 GPa
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.status, CalibrationStatus::Infeasible) << result.explanation;
    EXPECT_FALSE(outcome(result, "E_MPa").reachable);
    EXPECT_TRUE(outcome(result, "friction_deg").withinTolerance) << result.explanation;
    EXPECT_TRUE(outcome(result, "poisson").withinTolerance) << result.explanation;
    EXPECT_EQ(result.parameters.youngModulusPa, 10e9);
    // What would reach it: E_p up to where the law gives 1 GPa at the stiffest corner (φ_μ = 89°,
    // where E50 is largest): (1 GPa / E50(89°, 10 GPa))^(1/0.6) · 10 GPa ≈ 1.1 TPa. The remedy
    // extrapolates with the fitted m, so it is good to the m it found.
    const TargetOutcome& modulus = outcome(result, "E_MPa");
    ASSERT_TRUE(modulus.remedy.has_value()) << result.explanation;
    EXPECT_EQ(modulus.remedy->field, "bounds.E_MPa");
    EXPECT_EQ(modulus.remedy->end, BoundsRemedy::End::Upper);
    ParticleParameters corner = result.parameters;
    corner.frictionDeg = 89.0;
    corner.youngModulusPa = modulus.remedy->value;
    EXPECT_NEAR(std::log(model.secantModulus(corner, kReferencePa) / 1e9), 0.0, std::log(1.3))
        << modulus.remedy->value;
}

// The closed form inverted: peak friction 24 ± 1° needs φ_μ in [9.7°, 12.0°] (10.8° on the
// target), ν 0.34 ± 0.01 needs φ_μ in [20.5°, 30.6°] (25° on the target).
constexpr double kFrictionAloneDeg[] = {9.69, 12.0};
constexpr double kPoissonAloneDeg[] = {20.45, 30.56};

CalibrationRequest conflictingFrictionAndPoisson() {
    // Friction and ν both follow φ_μ alone here (ν_p fixed at its default), at values no φ_μ
    // gives together.
    CalibrationRequest request;
    request.targets.peakFrictionDeg = 24.0;
    targetPoisson(request, 0.34);
    request.tolerances.poisson = 0.01;
    request.bounds.youngModulusPa[0] = request.bounds.youngModulusPa[1] = 800e6;
    return request;
}

TEST(Calibration, ConflictingTargetsKeepTheWeightierAndGiveUpPoissonsRatio) {
    const SyntheticModel model;
    SyntheticMeasurements lab(model);
    const CalibrationResult result = calibrate(conflictingFrictionAndPoisson(), lab);
    EXPECT_EQ(result.status, CalibrationStatus::Infeasible) << result.explanation;
    EXPECT_TRUE(outcome(result, "friction_deg").reachable);
    EXPECT_TRUE(outcome(result, "poisson").reachable);
    // At equal weights ν gives way: friction is met, ν taken as close as that allows.
    EXPECT_TRUE(outcome(result, "friction_deg").withinTolerance) << result.explanation;
    EXPECT_FALSE(outcome(result, "friction_deg").relaxed);
    EXPECT_TRUE(outcome(result, "poisson").relaxed);
    EXPECT_GE(result.parameters.frictionDeg, kFrictionAloneDeg[0]);
    EXPECT_LE(result.parameters.frictionDeg, kFrictionAloneDeg[1]);
    EXPECT_NEAR(outcome(result, "poisson").verified, model.poisson(result.parameters), 1e-9);
    // Reachable one by one, not together: the account of the conflict.
    ASSERT_TRUE(result.conflict.has_value()) << result.explanation;
    EXPECT_EQ(result.conflict->parameter, Parameter::Friction);
}

TEST(Calibration, TheTradeOffNamesOnlyTheTargetsThatPinAParameter) {
    // With E_p free, E50 can be met at any φ_μ: only friction and ν disagree about φ_μ.
    const SyntheticModel model;
    SyntheticMeasurements lab(model);
    CalibrationRequest request = conflictingFrictionAndPoisson();
    request.bounds.youngModulusPa[0] = 100e6;
    request.bounds.youngModulusPa[1] = 100e9;
    request.targets.youngModulusPa = 30e6;
    request.budget.maxRuns = 40;
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.status, CalibrationStatus::Infeasible) << result.explanation;
    EXPECT_TRUE(outcome(result, "E_MPa").withinTolerance) << result.explanation;
    // They pull apart on φ_μ, which friction and ν pin; E50 follows E_p at any φ_μ.
    ASSERT_TRUE(result.conflict.has_value()) << result.explanation;
    EXPECT_EQ(result.conflict->parameter, Parameter::Friction);
    EXPECT_EQ(result.conflict->targets, (std::vector<std::string>{"friction_deg", "poisson"}));
    // What each alone would need: the closed form's φ_μ.
    const TargetOutcome& friction = outcome(result, "friction_deg");
    const TargetOutcome& nu = outcome(result, "poisson");
    ASSERT_TRUE(friction.alone && nu.alone && outcome(result, "E_MPa").alone);
    EXPECT_GE(friction.alone->frictionDeg, kFrictionAloneDeg[0]);
    EXPECT_LE(friction.alone->frictionDeg, kFrictionAloneDeg[1]);
    EXPECT_GE(nu.alone->frictionDeg, kPoissonAloneDeg[0]);
    EXPECT_LE(nu.alone->frictionDeg, kPoissonAloneDeg[1]);
}

TEST(Calibration, ConflictingTargetsGiveUpTheLighterOne) {
    const SyntheticModel model;
    SyntheticMeasurements lab(model);
    CalibrationRequest request = conflictingFrictionAndPoisson();
    request.tolerances.poissonWeight = 3.0;
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.status, CalibrationStatus::Infeasible) << result.explanation;
    EXPECT_TRUE(outcome(result, "poisson").withinTolerance) << result.explanation;
    EXPECT_TRUE(outcome(result, "friction_deg").relaxed);
    EXPECT_FALSE(outcome(result, "poisson").relaxed);
    EXPECT_GE(result.parameters.frictionDeg, kPoissonAloneDeg[0]);
    EXPECT_LE(result.parameters.frictionDeg, kPoissonAloneDeg[1]);
    ASSERT_TRUE(result.conflict.has_value());
}

TEST(Calibration, AWeightOfZeroReportsATargetWithoutCalibratingIt) {
    const SyntheticModel model;
    SyntheticMeasurements lab(model);
    CalibrationRequest request = requestFor(model, truth());
    targetPoisson(request, 0.15);  // out of reach, but only monitored
    request.tolerances.poissonWeight = 0.0;
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    EXPECT_TRUE(outcome(result, "friction_deg").withinTolerance);
    EXPECT_TRUE(outcome(result, "E_MPa").withinTolerance);
    EXPECT_FALSE(outcome(result, "poisson").withinTolerance);
    EXPECT_EQ(outcome(result, "poisson").verifiedRuns, 3);
    EXPECT_FALSE(outcome(result, "poisson").calibrated);
    EXPECT_TRUE(outcome(result, "friction_deg").calibrated);
    // Out of reach, but only monitored: nothing to remedy, and no interval is for it.
    EXPECT_FALSE(outcome(result, "poisson").remedy.has_value());
    EXPECT_EQ(result.uncertainty.targets, (std::vector<std::string>{"friction_deg", "E_MPa"}));
    // 1° of friction tolerance at 0.256 per degree of φ_μ.
    EXPECT_NEAR(result.parameters.frictionDeg, 35.0, 3.9);
    expectInsideIntervals(result, truth());
}

TEST(Calibration, NeverRunsMoreThanItsBudget) {
    for (int maxRuns : {1, 2, 5, 7}) {
        SyntheticMeasurements lab;
        CalibrationRequest request = requestFor(lab.model(), truth());
        request.tolerances.frictionDeg = 0.05;  // hard to meet: the budget decides
        request.budget.maxRuns = maxRuns;
        const CalibrationResult result = calibrate(request, lab);
        EXPECT_LE(lab.newRuns(), maxRuns);
        EXPECT_EQ(result.runsUsed, lab.newRuns());
        EXPECT_LE(static_cast<int>(lab.largestBatch()), maxRuns);
    }
}

TEST(Calibration, RunOutOfBudgetReportsItAndTheBestVerifiedAnswer) {
    SyntheticMeasurements lab;
    CalibrationRequest request = requestFor(lab.model(), truth());
    request.tolerances.frictionDeg = 0.01;
    request.tolerances.modulusRelative = 0.001;
    request.tolerances.poisson = 0.0001;
    request.budget.maxRuns = 8;
    SyntheticModel noisy;
    noisy.frictionNoiseDeg = 0.5;
    SyntheticMeasurements noisyLab(noisy);
    const CalibrationResult result = calibrate(request, noisyLab);
    // Tolerances far below the scatter: no verdict either way, and the best answer with its
    // runs. The loop ends on the run budget, or before it once no run could change the answer's
    // (nil) chance of meeting them.
    EXPECT_EQ(result.status, CalibrationStatus::BudgetExhausted) << result.explanation;
    EXPECT_FALSE(result.verification.empty());
    EXPECT_TRUE(std::isfinite(result.weightedError));
    EXPECT_TRUE(result.stop == StopReason::RunBudget || result.stop == StopReason::Settled)
        << toString(result.stop);
    EXPECT_LE(result.runsUsed, 8);
    EXPECT_GE(result.runsUsed, request.budget.replicates);
}

TEST(Calibration, TimeBudgetIsHonouredBetweenSteps) {
    SyntheticMeasurements lab;
    CalibrationRequest request = requestFor(lab.model(), truth());
    request.budget.maxSeconds = 1e-9;
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.status, CalibrationStatus::BudgetExhausted);
    EXPECT_TRUE(result.verification.empty());
    EXPECT_TRUE(std::isnan(outcome(result, "friction_deg").verified));
    EXPECT_EQ(outcome(result, "friction_deg").verifiedRuns, 0);
    EXPECT_EQ(result.stop, StopReason::TimeBudget);
}

TEST(Calibration, CancellationIsHonouredBetweenSteps) {
    SyntheticMeasurements lab;
    const CalibrationRequest request = requestFor(lab.model(), truth());
    const CalibrationResult before = calibrate(request, lab, {}, [] { return true; });
    EXPECT_EQ(before.status, CalibrationStatus::Cancelled);
    EXPECT_EQ(before.stop, StopReason::Cancelled);
    EXPECT_EQ(lab.newRuns(), 0);

    SyntheticMeasurements second;
    bool cancel = false;
    int runsWhenCancelled = -1;
    const CalibrationResult during = calibrate(
        request, second,
        [&](const CalibrationProgress& p) {
            if (p.phase == "surrogate search" && !cancel) {
                cancel = true;
                runsWhenCancelled = second.newRuns();
            }
        },
        [&] { return cancel; });
    EXPECT_EQ(during.status, CalibrationStatus::Cancelled);
    EXPECT_EQ(second.newRuns(), runsWhenCancelled);
    EXPECT_EQ(during.stop, StopReason::Cancelled);
}

TEST(Calibration, ReportsProgressThroughItsPhases) {
    SyntheticMeasurements lab;
    const CalibrationRequest request = requestFor(lab.model(), truth());
    std::vector<CalibrationProgress> reports;
    const CalibrationResult result =
        calibrate(request, lab, [&](const CalibrationProgress& p) { reports.push_back(p); });
    ASSERT_FALSE(reports.empty());
    EXPECT_EQ(reports.front().phase, "initial design");
    EXPECT_EQ(reports.front().bestError, -1.0);
    EXPECT_EQ(reports.back().phase, "done");
    EXPECT_EQ(reports.back().runsDone, result.runsUsed);
    EXPECT_GE(reports.back().bestError, 0.0);
    EXPECT_LE(reports.back().bestError, 1.0);
    for (std::size_t i = 1; i < reports.size(); ++i)
        EXPECT_GE(reports[i].runsDone, reports[i - 1].runsDone);
}

TEST(Calibration, KnownMeasurementsSpareNewRuns) {
    SyntheticMeasurements first;
    const CalibrationRequest request = requestFor(first.model(), truth());
    const CalibrationResult a = calibrate(request, first);
    ASSERT_EQ(a.status, CalibrationStatus::Converged);

    // The same calibration against a laboratory that already holds the first one's runs.
    SyntheticMeasurements second(SyntheticModel{}, first.everything());
    const CalibrationResult b = calibrate(request, second);
    EXPECT_EQ(b.status, CalibrationStatus::Converged) << b.explanation;
    EXPECT_LE(b.runsUsed, 3);
    EXPECT_EQ(b.runsUsed, second.newRuns());

    // A sweep already run (3 × 3 grid at the reference stress) replaces the initial design.
    std::vector<Measurement> sweep;
    for (double f : {10.0, 40.0, 70.0}) {
        for (double e : {300e6, 3e9, 30e9}) {
            ParticleParameters p;
            p.frictionDeg = f;
            p.youngModulusPa = e;
            const MeasurementRequest r{p, kReferencePa, 1};
            sweep.push_back({r, SyntheticModel{}.respond(r), true});
        }
    }
    SyntheticMeasurements third(SyntheticModel{}, sweep);
    const CalibrationResult c = calibrate(request, third);
    EXPECT_EQ(c.status, CalibrationStatus::Converged) << c.explanation;
    EXPECT_LT(c.runsUsed, a.runsUsed);
    std::printf("[ runs     ] fresh %d, with its runs known %d, with a sweep known %d\n",
                a.runsUsed, b.runsUsed, c.runsUsed);
}

TEST(Calibration, FailedRunsAreNotData) {
    // A laboratory that fails every run at φ_μ above 60°.
    class Failing : public SyntheticMeasurements {
      public:
        std::vector<Measurement> measure(const std::vector<MeasurementRequest>& r) override {
            std::vector<Measurement> out = SyntheticMeasurements::measure(r);
            for (Measurement& m : out) {
                if (m.request.parameters.frictionDeg > 60.0) {
                    m.response = MacroResponse{};
                    m.response.reason = "a particle left the box";
                }
            }
            return out;
        }
    };
    Failing lab;
    const CalibrationRequest request = requestFor(lab.model(), truth());
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    expectAllWithinTolerance(result);
}

TEST(Calibration, FixedParametersAreVerifiedAsTheyAre) {
    SyntheticMeasurements lab;
    CalibrationRequest request = requestFor(lab.model(), truth());
    request.bounds.frictionDeg[0] = request.bounds.frictionDeg[1] = 35.0;
    request.bounds.youngModulusPa[0] = request.bounds.youngModulusPa[1] = 2e9;
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    EXPECT_EQ(result.parameters.frictionDeg, 35.0);
    EXPECT_EQ(result.parameters.youngModulusPa, 2e9);
    EXPECT_EQ(result.runsUsed, 3);
}

}  // namespace
}  // namespace graincal::calibration
