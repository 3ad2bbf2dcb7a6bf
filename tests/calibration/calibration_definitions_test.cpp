// A target's definition decides which measurement it is compared with: a laboratory whose
// definitions differ by known amounts is calibrated to targets named under each of them, and
// every answer is the same truth, verified by the named definition's values.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "synthetic_measurements.hpp"

namespace graincal::calibration {
namespace {

using testing::SyntheticMeasurements;
using testing::SyntheticModel;

constexpr double kReferencePa = 100e3;

/// The synthetic model's values, and the other definitions shifted from them: measured peak
/// +3°, ν50 +0.08, ν_ur −0.06, E_ur 3 E50.
/// With `loopFailsAboveDeg`, the unload-reload loop gives nothing (ν_ur and E_ur NaN) on grains
/// rougher than that, as a dense sample that still dilates in its loop.
class DefinitionsMeasurements : public MeasurementSource {
  public:
    explicit DefinitionsMeasurements(const SyntheticModel& model, double loopFailsAboveDeg = 1e9)
        : inner_(model), loopFailsAboveDeg_(loopFailsAboveDeg) {}
    std::vector<Measurement> measure(const std::vector<MeasurementRequest>& requests) override {
        std::vector<Measurement> out = inner_.measure(requests);
        for (Measurement& m : out) {
            MacroResponse& r = m.response;
            r.measuredPeakFrictionDeg = r.peakFrictionDeg + 3.0;
            r.poissonSecant50 = r.poissonRatio + 0.08;
            r.poissonUnloadReload = r.poissonRatio - 0.06;
            r.unloadReloadModulusPa = 3.0 * r.secantModulus50Pa;
            if (m.request.parameters.frictionDeg > loopFailsAboveDeg_) {
                r.poissonUnloadReload = kNotMeasured;
                r.unloadReloadModulusPa = kNotMeasured;
            }
            ++runs_;
        }
        return out;
    }
    std::vector<Measurement> known() override { return {}; }
    int runs() const { return runs_; }

  private:
    SyntheticMeasurements inner_;
    double loopFailsAboveDeg_;
    int runs_ = 0;
};

ParticleParameters truth() {
    ParticleParameters p;
    p.frictionDeg = 35.0;
    p.youngModulusPa = 2e9;
    return p;
}

CalibrationResult calibrateUnder(FrictionDefinition friction, PoissonDefinition poisson,
                                 ModulusDefinition modulus, double loopFailsAboveDeg = 1e9,
                                 int maxRuns = 20) {
    const SyntheticModel model;
    DefinitionsMeasurements lab(model, loopFailsAboveDeg);
    const ParticleParameters p = truth();
    CalibrationRequest r;
    r.targets.frictionDefinition = friction;
    r.targets.poissonDefinition = poisson;
    r.targets.modulusDefinition = modulus;
    r.targets.peakFrictionDeg =
        friction == FrictionDefinition::MeasuredPeak ? model.peakFriction(p) + 3.0
        : friction == FrictionDefinition::Residual   ? model.residualFriction(p)
                                                     : model.peakFriction(p);
    r.targets.poissonRatio =
        model.poisson(p) + (poisson == PoissonDefinition::Secant50       ? 0.08
                            : poisson == PoissonDefinition::UnloadReload ? -0.06
                                                                         : 0.0);
    const double e50 = model.secantModulus(p, kReferencePa);
    r.targets.youngModulusPa = modulus == ModulusDefinition::UnloadReload ? 3.0 * e50
                               : modulus == ModulusDefinition::Initial    ? 1.8 * e50
                                                                          : e50;
    r.targets.referenceConfiningPa = kReferencePa;
    // As tight as Calibration.RecoversKnownParametersOfSyntheticModelInFewRuns: meeting them
    // pins the parameters down.
    r.tolerances.frictionDeg = 0.5;
    r.tolerances.modulusRelative = 0.05;
    r.tolerances.poisson = 0.02;
    r.budget.maxRuns = maxRuns;
    r.budget.replicates = 3;
    return calibrate(r, lab);
}

/// ν_ur targeted while the loop gives nothing on grains rougher than `loopFailsAboveDeg`.
CalibrationResult calibrateOnAFailingLoop(double loopFailsAboveDeg, int maxRuns) {
    return calibrateUnder(FrictionDefinition::FittedPeak, PoissonDefinition::UnloadReload,
                          ModulusDefinition::Secant50, loopFailsAboveDeg, maxRuns);
}

void expectTheTruth(const CalibrationResult& result) {
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    EXPECT_NEAR(result.parameters.frictionDeg, truth().frictionDeg, 1.5);
    EXPECT_NEAR(result.parameters.youngModulusPa / truth().youngModulusPa, 1.0, 0.10);
    for (const TargetOutcome& o : result.targets)
        EXPECT_TRUE(o.withinTolerance) << o.name << " verified " << o.verified;
}

TEST(CalibrationDefinitions, MeasuredPeakSecantPoissonAndUnloadReloadModulusFindTheTruth) {
    // Compared with the fitted peak, E50 or the initial ν instead, these targets would lie 3°,
    // a factor 3 and 0.08 away: φ_μ ~9° and E_p ~5 times off, or a conflict.
    expectTheTruth(calibrateUnder(FrictionDefinition::MeasuredPeak, PoissonDefinition::Secant50,
                                  ModulusDefinition::UnloadReload));
}

TEST(CalibrationDefinitions, FrictionUnderTheResidualDefinitionIsTheResidualAndNuUrIsTheLoops) {
    const SyntheticModel model;
    const CalibrationResult result = calibrateUnder(
        FrictionDefinition::Residual, PoissonDefinition::UnloadReload, ModulusDefinition::Secant50);
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    for (const TargetOutcome& o : result.targets) {
        EXPECT_TRUE(o.withinTolerance) << o.name << " verified " << o.verified;
        if (o.name != "friction_deg") continue;
        // 16.3° of residual friction at the truth; the answer's peak lies far above it (the
        // residual pins φ_μ loosely, but to 16.3° only from φ_μ ≈ 19°, where the peak is 23.5°).
        EXPECT_NEAR(o.verified, model.residualFriction(truth()), 0.5);
        EXPECT_GT(model.peakFriction(result.parameters) - o.verified, 5.0);
    }
}

TEST(CalibrationDefinitions, ALoopThatGivesNothingOnMostGrainsIsSaidAtOnceWithWhatDoesMeasure) {
    // The loop fails above φ_μ 12°: on most of the default bounds (0-89°), as on a dense sample.
    const CalibrationResult result = calibrateOnAFailingLoop(12.0, 60);
    EXPECT_EQ(result.status, CalibrationStatus::Unmeasurable) << result.explanation;
    EXPECT_EQ(result.stop, StopReason::DefinitionNotMeasured);
    // At once: far below the budget of 60 (the initial design, or a batch after it).
    EXPECT_LE(result.runsUsed, 15) << result.explanation;
    EXPECT_NE(result.explanation.find("ν_ur gave no value on"), std::string::npos)
        << result.explanation;
    // ν50 and the initial ν were measured on every run: the explanation offers them.
    EXPECT_NE(result.explanation.find("poisson_definition secant50"), std::string::npos)
        << result.explanation;
    EXPECT_NE(result.explanation.find("poisson_definition initial"), std::string::npos)
        << result.explanation;
}

TEST(CalibrationDefinitions, ALoopThatFailsOnAFewRunsOnlyDoesNotStopTheCalibration) {
    // The loop gives nothing on the roughest grains only (above 80°, far from the truth's 35°):
    // the runs that do measure it are enough.
    const CalibrationResult result = calibrateOnAFailingLoop(80.0, 40);
    EXPECT_NE(result.status, CalibrationStatus::Unmeasurable) << result.explanation;
    EXPECT_NE(result.stop, StopReason::DefinitionNotMeasured);
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
}

TEST(CalibrationDefinitions, ResidualFrictionIsNotTargetedTwice) {
    CalibrationRequest r;
    r.targets.peakFrictionDeg = 30.0;
    r.targets.residualFrictionDeg = 25.0;
    r.targets.frictionDefinition = FrictionDefinition::Residual;
    EXPECT_THROW(validateCalibrationRequest(r), std::invalid_argument);
    r.targets.frictionDefinition = FrictionDefinition::MeasuredPeak;
    EXPECT_NO_THROW(validateCalibrationRequest(r));
}

}  // namespace
}  // namespace graincal::calibration
