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

}  // namespace
}  // namespace graincal::service::testing
