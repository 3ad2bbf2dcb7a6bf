// The calibration's laboratory starts from what the store already measured, but only from runs
// the current engine and interpretation made: an older version's result is not evidence.

#include <gtest/gtest.h>

#include "graincal/calibration/report_measurements.hpp"
#include "graincal/jobs/dem_measurements.hpp"
#include "graincal/store/store.hpp"
#include "model_run_backend.hpp"
#include "server_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

TEST(DemMeasurements, KnowsOnlyTheRunsOfTheCurrentEngineAndInterpretation) {
    const TemporaryDirectory directory;
    db::Store store(directory.path() / "graincal.sqlite");
    const RunBackend laboratory = modelRunBackend(std::make_shared<SyntheticLabControl>());
    RunBroker broker(store, laboratory, [] {});
    const json base = laboratory.canonicalSpec({{"test", "biaxial"}, {"confining_kPa", {100}}});
    auto storeRun = [&](double frictionDeg, const std::string& engineVersion,
                        const std::string& interpretationVersion) {
        calibration::ParticleParameters particles = calibration::particleParametersOf(base);
        particles.frictionDeg = frictionDeg;
        const json spec = laboratory.canonicalSpec(
            calibration::withParticleParameters(base, particles, 1, {100}));
        const auto submission =
            store.submitRun({spec.dump(), engineVersion, "biaxial", interpretationVersion});
        store.claimNextRun();
        db::RunOutcome outcome;
        outcome.resultJson = laboratory.run(spec, {}).dump();
        store.finishRun(submission.run.id, outcome);
    };
    storeRun(20, kSyntheticEngineVersion, kSyntheticInterpretationVersion);
    storeRun(30, kSyntheticEngineVersion, "synthetic-interpretation-0");
    storeRun(40, "synthetic-lab-0", kSyntheticInterpretationVersion);

    DemMeasurements dem(broker, base);
    const auto known = dem.known();
    ASSERT_EQ(known.size(), 1u);
    EXPECT_EQ(known[0].request.parameters.frictionDeg, 20);
    EXPECT_TRUE(known[0].response.ok) << known[0].response.reason;
}

TEST(DemMeasurements, KnowsTheSmallSampleHalfTheWidthAndHeightAsTheLowFidelity) {
    // A sample set by its relative density (D_r means the same at every size): the small one
    // (half the width and height, otherwise the same spec) is offered, and known() gives the
    // store's runs of either sample, each as its fidelity; another size is not known.
    const TemporaryDirectory directory;
    db::Store store(directory.path() / "graincal.sqlite");
    const RunBackend laboratory = modelRunBackend(std::make_shared<SyntheticLabControl>());
    RunBroker broker(store, laboratory, [] {});
    const json base = laboratory.canonicalSpec({{"test", "biaxial"}, {"confining_kPa", {100}}});
    auto storeRun = [&](double frictionDeg, double sizeFactor) {
        calibration::ParticleParameters particles = calibration::particleParametersOf(base);
        particles.frictionDeg = frictionDeg;
        json spec = calibration::withParticleParameters(base, particles, 1, {100});
        for (const char* key : {"width_mm", "height_mm"})
            spec["sample"][key] = sizeFactor * base["sample"][key].get<double>();
        spec = laboratory.canonicalSpec(spec);
        const auto submission = store.submitRun(
            {spec.dump(), kSyntheticEngineVersion, "biaxial", kSyntheticInterpretationVersion});
        store.claimNextRun();
        db::RunOutcome outcome;
        outcome.resultJson = laboratory.run(spec, {}).dump();
        store.finishRun(submission.run.id, outcome);
    };
    storeRun(20, 1.0);
    storeRun(30, 0.5);
    storeRun(40, 0.75);

    DemMeasurements dem(broker, base);
    ASSERT_TRUE(dem.offersSmallSample());
    const auto known = dem.known();
    ASSERT_EQ(known.size(), 2u);
    for (const auto& m : known) {
        EXPECT_EQ(m.request.fidelity, m.request.parameters.frictionDeg == 30
                                          ? calibration::Fidelity::Small
                                          : calibration::Fidelity::Study);
        EXPECT_NE(m.request.parameters.frictionDeg, 40);
    }

    // A porosity need not pack at the other size: no small sample then.
    json porous = base;
    porous["sample"]["relative_density"] = nullptr;
    porous["sample"]["porosity"] = 0.18;
    DemMeasurements byPorosity(broker, laboratory.canonicalSpec(porous));
    EXPECT_FALSE(byPorosity.offersSmallSample());
}

}  // namespace
}  // namespace graincal::service::testing
