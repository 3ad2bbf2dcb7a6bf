// Calibration end to end on real DEM runs (a few hundred grains): targets measured by one DEM
// run at known particle parameters are recovered — the parameters inside the answer's 90 %
// intervals, and a target the packings' scatter cannot settle said to be so, with what would
// settle it; a friction target beyond what smooth spheres reach is reported infeasible on DEM
// evidence; a second identical calibration is answered from the store, and one for the same
// targets with another budget needs at most one new run.
#include "study_fixture.hpp"

#include "graincal/calibration/report_measurements.hpp"
#include "graincal/lab/packability.hpp"

namespace graincal::service {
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
    const auto target = calibration::measurementsOf(json::parse(*measured[0].run.resultJson))[0];
    ASSERT_TRUE(target.response.ok) << target.response.reason;

    const json request = {{"targets",
                           {{"friction_deg", target.response.peakFrictionDeg},
                            {"E_MPa", target.response.secantModulus50Pa / 1e6},
                            {"E_definition", "E50"},
                            {"friction_definition", "fitted_peak"},
                            {"reference_confining_kPa", 100}}},
                          {"tolerances", {{"friction_deg", 1.5}, {"E_relative", 0.15}}},
                          {"sample", smallSample()},
                          {"bounds", {{"friction_deg", {5, 60}}, {"E_MPa", {100, 20000}}}},
                          {"budget", {{"max_runs", 16}, {"max_minutes", 8}, {"replicates", 1}}}};
    const auto plan = calibration::readCalibrationSpec(request);
    const auto record = store_->createCalibration(plan.canonical.dump());
    const auto answer = runCalibration(*broker_, record.id, plan, {});

    // A few hundred grains scatter by about 2° of peak friction between packings, more than the
    // 1.5° tolerance: the answer meets the targets on the mean, and either settles them or says
    // how many replicates, or grains, would.
    const std::string status = answer["status"];
    EXPECT_TRUE(status == "converged" || status == "unsettled") << answer["explanation"];
    EXPECT_NEAR(answer["parameters"]["friction_deg"].get<double>(), 25.0, 3.0)
        << answer["explanation"];
    EXPECT_TRUE(answer["within_tolerance"]["friction_deg"].get<bool>());
    EXPECT_TRUE(answer["within_tolerance"]["E_MPa"].get<bool>());
    EXPECT_LE(answer["runs_used"].get<int>(), 16);
    const double grains = answer["grains_per_sample"].get<double>();
    EXPECT_GT(grains, 100.0);
    for (const char* name : {"friction_deg", "E_MPa"}) {
        const json& verdict = answer["verdicts"][name];
        if (status == "converged") {
            EXPECT_EQ(verdict["settled"], "within") << name;
        }
        if (verdict["settled"] != "unsettled") continue;
        EXPECT_GT(verdict["replicates_to_settle"].get<int>(),
                  answer["verification"].size() + 16 - answer["runs_used"].get<int>())
            << name << ": the budget had room to settle it";
        EXPECT_GT(verdict["grains_to_settle"].get<double>(), grains) << name;
    }
    // The parameters that made the target lie inside the answer's 90 % intervals.
    const json& intervals = answer["intervals"];
    EXPECT_LE(intervals["friction_deg"]["lower"].get<double>(), 25.0) << answer["explanation"];
    EXPECT_GE(intervals["friction_deg"]["upper"].get<double>(), 25.0) << answer["explanation"];
    EXPECT_LE(intervals["E_MPa"]["lower"].get<double>(), 1500.0) << answer["explanation"];
    EXPECT_GE(intervals["E_MPa"]["upper"].get<double>(), 1500.0) << answer["explanation"];
    const auto stored = store_->getCalibration(record.id);
    ASSERT_TRUE(stored && stored->answerJson);
    EXPECT_EQ(stored->status, db::JobStatus::ok);
}

TEST_F(StudyTest, FrictionBeyondSmoothSpheresIsReportedUnreachable) {
    const json request = {{"targets", {{"friction_deg", 60}, {"reference_confining_kPa", 100}}},
                          {"sample", smallSample()},
                          {"axial_strain_max", 0.08},
                          {"bounds", {{"friction_deg", {10, 89}}, {"rolling_resistance", {0, 0}}}},
                          {"budget", {{"max_runs", 12}, {"max_minutes", 6}, {"replicates", 1}}}};
    const auto plan = calibration::readCalibrationSpec(request);
    const auto record = store_->createCalibration(plan.canonical.dump());
    const auto answer = runCalibration(*broker_, record.id, plan, {});
    EXPECT_EQ(answer["status"], "infeasible") << answer["explanation"];
    EXPECT_FALSE(answer["reachable"]["friction_deg"].get<bool>());
    EXPECT_LT(answer["reachable_range"]["friction_deg"]["max"].get<double>(), 60.0 - 1.0);
    // What would reach it: rolling resistance, which the request left out.
    EXPECT_EQ(answer["remedies"]["friction_deg"]["field"], "bounds.rolling_resistance")
        << answer["explanation"];
    EXPECT_EQ(answer["remedies"]["friction_deg"]["end"], "upper");
    EXPECT_LT(answer["verified"]["friction_deg"].get<double>(), 55.0);
    // The DEM evidence: the nearest candidates miss by more than their scatter allows.
    ASSERT_FALSE(answer["evidence"].empty());
    for (const json& candidate : answer["evidence"])
        EXPECT_EQ(candidate["targets"]["friction_deg"]["settled"], "outside") << candidate;
    EXPECT_TRUE(answer["uncertainty"]["region_empty"].get<bool>());

    // The same calibration again: its answer is in the store.
    const auto again = store_->createCalibration(plan.canonical.dump());
    const auto repeated = runCalibration(*broker_, again.id, plan, {});
    EXPECT_EQ(repeated["status"], "infeasible");
    EXPECT_EQ(repeated["runs_used"].get<int>(), 0);
    EXPECT_EQ(repeated["cached_from"]["calibration_id"].get<std::int64_t>(), record.id);
    EXPECT_EQ(repeated["calibration_id"].get<std::int64_t>(), again.id);
    EXPECT_EQ(repeated["parameters"], answer["parameters"]);
    EXPECT_EQ(repeated["remedies"], answer["remedies"]);
    EXPECT_EQ(store_->getCalibration(again.id)->status, db::JobStatus::ok);

    // A different request for the same target (another budget) calibrates again, from the
    // runs the first one stored.
    json wider = request;
    wider["budget"]["max_runs"] = 20;
    const auto widerPlan = calibration::readCalibrationSpec(wider);
    const auto third = store_->createCalibration(widerPlan.canonical.dump());
    const auto warm = runCalibration(*broker_, third.id, widerPlan, {});
    EXPECT_EQ(warm["status"], "infeasible") << warm["explanation"];
    EXPECT_FALSE(warm.contains("cached_from"));
    EXPECT_LE(warm["runs_used"].get<int>(), 1);
}

TEST_F(StudyTest, AnUnpackablePorosityEndsTheCalibrationAfterOnePackingNotItsDesign) {
    // n 0.13: far denser than a few hundred discs pack to (about 0.17 at this size).
    json sample = smallSample();
    sample["porosity"] = 0.13;
    const json request = {{"targets", {{"friction_deg", 30}, {"reference_confining_kPa", 100}}},
                          {"sample", sample},
                          {"budget", {{"max_runs", 12}, {"max_minutes", 6}, {"replicates", 2}}}};
    const auto plan = calibration::readCalibrationSpec(request);
    const auto record = store_->createCalibration(plan.canonical.dump());
    try {
        runCalibration(*broker_, record.id, plan, {});
        ADD_FAILURE() << "an unpackable sample was calibrated";
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("cannot be packed"), std::string::npos) << message;
        EXPECT_NE(message.find("relative_density"), std::string::npos)
            << "says what would be accepted: " << message;
    }
    // One packing, no design run; the calibration failed with the reason.
    EXPECT_EQ(runsInStore(), 1);
    const auto stored = store_->getCalibration(record.id);
    ASSERT_TRUE(stored);
    EXPECT_EQ(stored->status, db::JobStatus::failed);
    ASSERT_TRUE(stored->failureReason);
    EXPECT_NE(stored->failureReason->find("cannot be packed"), std::string::npos);
    // What the POST checks now knows the range: the next request is refused before it is stored.
    const auto known = lab::knownUnpackable(plan.baseSpec, {1, 2}, *store_);
    ASSERT_TRUE(known);
    EXPECT_EQ(known->seed, 1u);
    EXPECT_GT(known->densest, 0.13 + known->tolerance);
}

TEST_F(StudyTest, BadCalibrationRequestsAreRefusedBeforeAnythingRuns) {
    auto refused = [&](const json& request, const std::string& field) {
        try {
            calibration::readCalibrationSpec(request);
            ADD_FAILURE() << request.dump();
        } catch (const contract::SpecError& e) {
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
}  // namespace graincal::service
