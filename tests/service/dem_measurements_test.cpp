// The calibration's laboratory starts from what the store already measured, but only from runs
// the current engine and interpretation made: an older version's result is not evidence. An
// E_oed^ref target's oedometer twins are the oedometer specs of the calibration's sample, through
// the broker (cached per packing), and the store's oedometer runs of that sample - a soil
// report's among them - are known to it.

#include <gtest/gtest.h>

#include "graincal/calibration/report_measurements.hpp"
#include "graincal/calibration/request_spec.hpp"
#include "graincal/calibration/soil_report.hpp"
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

TEST(DemMeasurements, AnOedometerRequestIsTheOedometerOfTheSamplesPackingAndSoilReportsShareIt) {
    const TemporaryDirectory directory;
    db::Store store(directory.path() / "graincal.sqlite");
    const auto control = std::make_shared<SyntheticLabControl>();
    const RunBackend laboratory = modelRunBackend(control);
    const json sample = {{"width_mm", 25}, {"height_mm", 50}, {"relative_density", 0.9}};

    // A soil report's oedometer runs on three packings, stored as its runs would be.
    const auto report =
        calibration::readSoilReportRequest({{"test", "biaxial"},
                                            {"material", {{"friction_deg", 30}, {"E_MPa", 800}}},
                                            {"sample", sample}});
    std::vector<json> reportOedometers;
    for (const auto& run : report.runs) {
        if (run.kind != calibration::SoilReportRun::Kind::oedometer) continue;
        reportOedometers.push_back(run.spec);
        const auto submission = store.submitRun({run.spec.dump(), kSyntheticEngineVersion,
                                                 "oedometer", kSyntheticInterpretationVersion});
        store.claimNextRun();
        db::RunOutcome outcome;
        outcome.resultJson = laboratory.run(run.spec, {}).dump();
        store.finishRun(submission.run.id, outcome);
    }
    ASSERT_EQ(reportOedometers.size(), 3u);
    // Workers of its own, started once the report's runs are in the store.
    const auto own = RunBroker::withOwnWorkers(store, laboratory, 1);
    RunBroker& broker = *own;

    // A calibration of the same sample with an E_oed^ref target: its default stages at p_ref
    // 100 kPa are the soil report's.
    const auto plan = calibration::readCalibrationSpec(
        {{"test", "biaxial"}, {"targets", {{"E_oed_MPa", 16}}}, {"sample", sample}});
    DemMeasurements::Oedometer oedometer;
    for (const double pa : calibration::oedometerStagesPaOf(plan.request.targets))
        oedometer.stagesKPa.push_back(pa / 1e3);
    DemMeasurements dem(broker, plan.baseSpec, {}, {}, oedometer);
    const auto known = dem.known();
    int knownOedometers = 0;
    for (const auto& m : known) {
        if (m.request.test != calibration::MeasurementTest::Oedometer) continue;
        ++knownOedometers;
        EXPECT_TRUE(m.response.ok) << m.response.reason;
        EXPECT_EQ(m.request.parameters.frictionDeg, 30);
        EXPECT_EQ(m.request.parameters.youngModulusPa, 800e6);
        EXPECT_EQ(m.request.confiningPa, 100e3);
        // Read as the soil report reads it: the tangent of the loading curve at p_ref.
        EXPECT_NEAR(m.response.oedometerModulusPa /
                        syntheticOedometerModulusPa(m.request.parameters, 100e3),
                    1.0, 0.02);
    }
    EXPECT_EQ(knownOedometers, 3);

    // Asking for the report's packings is answered from the store; a new packing runs the
    // oedometer spec of that packing, which is the soil report's spec for it.
    const int runsBefore = control->runs.load();
    calibration::MeasurementRequest asked;
    asked.parameters = {30.0, 800e6, 0.25, 0.0};
    asked.confiningPa = 100e3;
    asked.test = calibration::MeasurementTest::Oedometer;
    asked.seed = known.empty() ? 1 : known.front().request.seed;
    calibration::MeasurementRequest fresh = asked;
    fresh.seed = 7;
    fresh.parameters.frictionDeg = 40.0;
    calibration::MeasurementRequest shear = fresh;
    shear.test = calibration::MeasurementTest::Shear;
    const auto measured = dem.measure({asked, fresh, shear});
    ASSERT_EQ(measured.size(), 3u);
    EXPECT_TRUE(measured[0].fromCache);
    EXPECT_FALSE(measured[1].fromCache);
    EXPECT_EQ(control->runs.load(), runsBefore + 2);
    for (const auto& m : measured)
        EXPECT_TRUE(m.response.ok) << m.response.reason;
    EXPECT_EQ(measured[1].request.test, calibration::MeasurementTest::Oedometer);
    EXPECT_NEAR(measured[1].response.oedometerModulusPa /
                    syntheticOedometerModulusPa(fresh.parameters, 100e3),
                1.0, 0.02);
    EXPECT_NEAR(
        measured[2].response.secantModulus50Pa / syntheticSecantModulusPa(fresh.parameters, 100e3),
        1.0, 1e-9);
    const auto stored = store.getRun(dem.runIds()[1]);
    ASSERT_TRUE(stored.has_value());
    json expected = reportOedometers.front();
    expected["sample"]["seed"] = 7;
    expected["material"]["friction_deg"] = 40.0;
    EXPECT_EQ(json::parse(stored->specJson), laboratory.canonicalSpec(expected));
    EXPECT_EQ(json::parse(stored->specJson)["test"], "oedometer");

    // Without an oedometer offered, none is known and an oedometer request fails in its place.
    DemMeasurements shearOnly(broker, plan.baseSpec);
    for (const auto& m : shearOnly.known())
        EXPECT_EQ(m.request.test, calibration::MeasurementTest::Shear);
    const auto refused = shearOnly.measure({fresh, shear});
    ASSERT_EQ(refused.size(), 2u);
    EXPECT_FALSE(refused[0].response.ok);
    EXPECT_NE(refused[0].response.reason.find("oedometer"), std::string::npos);
    EXPECT_TRUE(refused[1].response.ok);

    // Other stages are another test: their runs are not known.
    DemMeasurements::Oedometer other{{25, 50, 100, 200, 400}, 100};
    DemMeasurements otherStages(broker, plan.baseSpec, {}, {}, other);
    for (const auto& m : otherStages.known())
        EXPECT_EQ(m.request.test, calibration::MeasurementTest::Shear);
}

}  // namespace
}  // namespace graincal::service::testing
