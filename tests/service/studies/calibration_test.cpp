// Calibration end to end on real DEM runs (a few hundred grains): targets measured by a DEM run
// at known particle parameters are recovered; a friction target beyond what smooth spheres reach
// is reported as such; a second identical calibration is answered from the store, and one for
// the same targets with another budget needs at most one new run.
#include "study_fixture.hpp"

#include "graincal/service/measurements.hpp"

namespace graincal::server {
namespace {

using nlohmann::json;

TEST_F(StudyTest, CalibrationRecoversTheInterparticleFrictionOfADemTarget) {
    // The "soil": a DEM run at φ_μ = 25°, E_p = 1500 MPa.
    const json truth = {{"test", "biaxial"},
                        {"material", {{"friction_deg", 25}, {"E_MPa", 1500}}},
                        {"sample", smallSample()},
                        {"confining_kPa", {100}},
                        {"axial_strain_max", 0.1}};
    const auto measured = broker_->runAll({truth});
    ASSERT_EQ(measured[0].run.status, db::JobStatus::ok);
    const auto target = service::measurementsOf(json::parse(*measured[0].run.resultJson))[0];
    ASSERT_TRUE(target.response.ok) << target.response.reason;

    const json request = {{"targets",
                           {{"friction_deg", target.response.peakFrictionDeg},
                            {"E_MPa", target.response.secantModulus50Pa / 1e6},
                            {"E_definition", "E50"},
                            {"reference_confining_kPa", 100}}},
                          {"tolerances", {{"friction_deg", 1.5}, {"E_relative", 0.15}}},
                          {"sample", smallSample()},
                          {"bounds", {{"friction_deg", {5, 60}}, {"E_MPa", {100, 20000}}}},
                          {"budget", {{"max_runs", 30}, {"max_minutes", 8}, {"replicates", 1}}}};
    const auto plan = service::readCalibrationSpec(request);
    const auto record = store_->createCalibration(plan.canonical.dump());
    const auto answer = runCalibration(*broker_, record.id, plan, {});

    EXPECT_EQ(answer["status"], "converged") << answer["explanation"];
    EXPECT_NEAR(answer["parameters"]["friction_deg"].get<double>(), 25.0, 3.0)
        << answer["explanation"];
    EXPECT_TRUE(answer["within_tolerance"]["friction_deg"].get<bool>());
    EXPECT_TRUE(answer["within_tolerance"]["E_MPa"].get<bool>());
    EXPECT_LE(answer["runs_used"].get<int>(), 30);
    const auto stored = store_->getCalibration(record.id);
    ASSERT_TRUE(stored && stored->answerJson);
    EXPECT_EQ(stored->status, db::JobStatus::ok);

    // The same calibration again: its answer is in the store.
    const auto again = store_->createCalibration(plan.canonical.dump());
    const auto repeated = runCalibration(*broker_, again.id, plan, {});
    EXPECT_EQ(repeated["status"], "converged");
    EXPECT_EQ(repeated["runs_used"].get<int>(), 0);
    EXPECT_EQ(repeated["cached_from"]["calibration_id"].get<std::int64_t>(), record.id);
    EXPECT_EQ(repeated["calibration_id"].get<std::int64_t>(), again.id);
    EXPECT_EQ(repeated["parameters"], answer["parameters"]);
    EXPECT_EQ(repeated["explanation"].get<std::string>().rfind("Answered from calibration", 0), 0u)
        << repeated["explanation"];
    EXPECT_EQ(store_->getCalibration(again.id)->status, db::JobStatus::ok);

    // A different request for the same targets (another budget) calibrates again, from the
    // runs the first one stored.
    json wider = request;
    wider["budget"]["max_runs"] = 40;
    const auto widerPlan = service::readCalibrationSpec(wider);
    const auto third = store_->createCalibration(widerPlan.canonical.dump());
    const auto warm = runCalibration(*broker_, third.id, widerPlan, {});
    EXPECT_EQ(warm["status"], "converged") << warm["explanation"];
    EXPECT_FALSE(warm.contains("cached_from"));
    EXPECT_LE(warm["runs_used"].get<int>(), 1);
}

TEST_F(StudyTest, FrictionBeyondSmoothSpheresIsReportedUnreachable) {
    const json request = {{"targets", {{"friction_deg", 60}, {"reference_confining_kPa", 100}}},
                          {"sample", smallSample()},
                          {"axial_strain_max", 0.08},
                          {"bounds", {{"friction_deg", {10, 89}}, {"rolling_resistance", {0, 0}}}},
                          {"budget", {{"max_runs", 12}, {"max_minutes", 6}, {"replicates", 1}}}};
    const auto plan = service::readCalibrationSpec(request);
    const auto record = store_->createCalibration(plan.canonical.dump());
    const auto answer = runCalibration(*broker_, record.id, plan, {});
    EXPECT_EQ(answer["status"], "infeasible") << answer["explanation"];
    EXPECT_FALSE(answer["reachable"]["friction_deg"].get<bool>());
    EXPECT_NE(answer["explanation"].get<std::string>().find("rolling"), std::string::npos)
        << answer["explanation"];
    EXPECT_LT(answer["verified"]["friction_deg"].get<double>(), 55.0);
}

TEST_F(StudyTest, BadCalibrationRequestsAreRefusedBeforeAnythingRuns) {
    auto refused = [&](const json& request, const std::string& field) {
        try {
            service::readCalibrationSpec(request);
            ADD_FAILURE() << request.dump();
        } catch (const service::SpecError& e) {
            EXPECT_EQ(e.field(), field) << e.what();
        }
    };
    refused({{"sample", smallSample()}}, "/targets");
    refused({{"targets", json::object()}}, "/targets");
    refused({{"targets", {{"poisson", 0.5}}}}, "/targets/poisson");
    refused({{"targets", {{"E_MPa", -20}}}}, "/targets/E_MPa");
    refused({{"targets", {{"friction_deg", 90}}}}, "/targets/friction_deg");
    refused({{"targets", {{"friction_deg", 30}}}, {"tolerances", {{"friction_deg", 0}}}},
            "/tolerances/friction_deg");
    refused({{"targets", {{"friction_deg", 30}}}, {"bounds", {{"friction_deg", {40, 20}}}}},
            "/bounds/friction_deg");
    refused({{"targets", {{"friction_deg", 30}}}, {"budget", {{"max_runs", 0}}}},
            "/budget/max_runs");
    refused({{"targets", {{"friction_deg", 30}}}, {"sample", {{"porosity", 0.05}}}},
            "/sample/porosity");
    refused({{"targets", {{"friction_deg", 30}, {"colour", "red"}}}}, "/targets/colour");
    EXPECT_EQ(runsInStore(), 0);
}

}  // namespace
}  // namespace graincal::server
