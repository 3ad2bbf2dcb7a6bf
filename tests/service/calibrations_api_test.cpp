// Calibrations through the API, with the synthetic laboratory: a calibration finds the
// parameters the model was given, through runs that are stored like any other; cancelling a
// running or a waiting one; a stop cancels the running one and keeps the waiting one for the
// next start; a restart fails a calibration a crash left running and runs a queued one; bad
// requests are refused naming the field, with nothing stored.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "graincal/calibration/report_measurements.hpp"
#include "graincal/calibration/request_spec.hpp"
#include "graincal/contract/calibration_request_table.hpp"
#include "graincal/lab/lab_spec.hpp"
#include "graincal/store/store.hpp"
#include "server_test_support.hpp"
#include "study_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

const std::set<std::string> kFinished = {"ok", "failed", "cancelled"};

using CalibrationsApi = CalibrationStudyTest;

/// The key the store files the packings of `request`'s sample under.
std::string relationOf(const json& request) {
    const auto plan = calibration::readCalibrationSpec(request);
    return db::hashSpec(lab::detail::readLabSpec(plan.baseSpec).relationKey.dump());
}

/// Leaves `trials` in the store at `database`, as earlier packings would have.
void addPackingTrials(const std::string& database, const std::vector<db::PackingTrial>& trials) {
    db::Store store(database);
    store.addPackingTrials(trials);
}

TEST_F(CalibrationsApi, CalibrationConvergesOnTheParametersOfTheModel) {
    // Runs that take a moment, so that the calibration is seen on its way.
    control_->runMilliseconds = 20;
    const Reply accepted = postJson(port(), "/api/calibrations", calibrationRequest().dump());
    ASSERT_EQ(accepted.status, 202) << accepted.body;
    const std::int64_t id = accepted.json()["id"];
    EXPECT_EQ(accepted.json()["status"], "queued");
    EXPECT_EQ(accepted.header("location"), path(id));

    const json running = waitForStatus(port(), path(id), {"running"}, std::chrono::seconds(10));
    for (const char* field : {"phase", "runs_done", "iteration", "best_error"})
        EXPECT_TRUE(running["progress"].contains(field)) << field << " in " << running["progress"];
    EXPECT_EQ(running["answer"], nullptr);
    EXPECT_TRUE(running["started_at"].is_string());

    const json calibration = waitForStatus(port(), path(id), kFinished, std::chrono::seconds(120));
    ASSERT_EQ(calibration["status"], "ok") << calibration;
    EXPECT_EQ(calibration["reason"], nullptr);
    const json& answer = calibration["answer"];
    EXPECT_EQ(answer["status"], "converged") << answer["explanation"];
    const calibration::ParticleParameters truth = calibrationTruth();
    EXPECT_NEAR(answer["parameters"]["friction_deg"].get<double>(), truth.frictionDeg, 3.0);
    EXPECT_NEAR(answer["parameters"]["E_MPa"].get<double>() / (truth.youngModulusPa / 1e6), 1.0,
                0.25);
    EXPECT_EQ(answer["parameters"]["poisson"], 0.25);
    EXPECT_LE(answer["runs_used"].get<int>(), 30);
    // The verdicts and the uncertainty: each target settled within tolerance, and the truth
    // inside the 90 % intervals of the parameters.
    EXPECT_EQ(answer["verdict_level"], 0.9);
    for (const char* target : {"friction_deg", "E_MPa", "poisson"}) {
        EXPECT_EQ(answer["verdicts"][target]["settled"], "within") << target;
        EXPECT_EQ(answer["verdicts"][target]["replicates_to_settle"], 0) << target;
    }
    const json& intervals = answer["intervals"];
    EXPECT_LE(intervals["friction_deg"]["lower"].get<double>(), truth.frictionDeg);
    EXPECT_GE(intervals["friction_deg"]["upper"].get<double>(), truth.frictionDeg);
    EXPECT_LE(intervals["E_MPa"]["lower"].get<double>(), truth.youngModulusPa / 1e6);
    EXPECT_GE(intervals["E_MPa"]["upper"].get<double>(), truth.youngModulusPa / 1e6);
    EXPECT_EQ(intervals["poisson"]["free"], false);
    EXPECT_EQ(intervals["friction_deg"]["pinned_by"], "friction_deg");
    EXPECT_EQ(intervals["E_MPa"]["pinned_by"], "E_MPa");
    // dE50/dE_p in MPa per MPa: E50 ∝ E_p^(2/3) in the synthetic model.
    const json& slope = answer["uncertainty"]["sensitivities"]["E_MPa"]["E_MPa"];
    EXPECT_EQ(slope["unit"], "MPa/MPa");
    EXPECT_NEAR(slope["derivative"].get<double>(),
                2.0 / 3.0 * answer["verified"]["E_MPa"].get<double>() /
                    answer["parameters"]["E_MPa"].get<double>(),
                0.2 * slope["derivative"].get<double>());
    EXPECT_EQ(answer["evidence"], json::array());
    // Why it stopped, and the fields of a miss, empty for an answer that meets every target.
    EXPECT_EQ(answer["stop_reason"], "converged");
    EXPECT_EQ(answer["monitored"], json::array());
    EXPECT_EQ(answer["remedies"], json::object());
    EXPECT_EQ(answer["alone"], json::object());
    EXPECT_EQ(answer["conflict"], nullptr);
    for (const char* target : {"friction_deg", "E_MPa", "poisson"}) {
        const json& range = answer["reachable_range"][target];
        EXPECT_LE(range["min"].get<double>(),
                  calibrationRequest()["targets"][target].get<double>());
        EXPECT_GE(range["max"].get<double>(),
                  calibrationRequest()["targets"][target].get<double>());
    }

    // Every field of the answer is documented in the OpenAPI document.
    const json document = get(port(), "/api/openapi.json").json();
    const json& schemas = document["components"]["schemas"];
    for (const auto& [key, value] : answer.items())
        EXPECT_TRUE(schemas["CalibrationAnswer"]["properties"].contains(key)) << key;
    for (const auto& [key, value] : answer["uncertainty"].items())
        EXPECT_TRUE(schemas["CalibrationUncertainty"]["properties"].contains(key)) << key;
    for (const auto& [key, value] : answer["verdicts"]["friction_deg"].items())
        EXPECT_TRUE(schemas["CalibrationVerdict"]["properties"].contains(key)) << key;
    EXPECT_EQ(calibration["request"]["targets"]["friction_deg"],
              calibrationRequest()["targets"]["friction_deg"]);
    EXPECT_TRUE(calibration["finished_at"].is_string());
    EXPECT_GE(calibration["progress"]["runs_done"].get<int>(), 1);

    // Its DEM runs are runs like any other: stored, finished, listed.
    ASSERT_FALSE(answer["run_ids"].empty());
    for (const json& runId : answer["run_ids"])
        EXPECT_EQ(get(port(), "/api/runs/" + runId.dump()).json()["status"], "ok");
    EXPECT_EQ(get(port(), "/api/runs?limit=0").json()["total"], control_->runs.load());

    const json listing = get(port(), "/api/calibrations").json();
    EXPECT_EQ(listing["total"], 1);
    ASSERT_EQ(listing["items"].size(), 1u);
    EXPECT_EQ(listing["items"][0]["outcome"], "converged");
    EXPECT_FALSE(listing["items"][0].contains("answer"));
    EXPECT_EQ(get(port(), "/api/calibrations?status=ok").json()["total"], 1);
    EXPECT_EQ(get(port(), "/api/calibrations?status=running").json()["total"], 0);
    EXPECT_EQ(get(port(), "/api/calibrations?status=done").status, 400);

    const Reply again = deleteRequest(port(), path(id));
    EXPECT_EQ(again.status, 409) << again.body;
}

// A calibration by E50^ref and m through the API: the synthetic laboratory's E50 grows as
// sigma3^(1/3) on every packing, so m = 1/3 is met, each reference run has its twin at the second
// stress among the runs it stored, and an m of 0.6 is out of reach with the range it spans.
TEST_F(CalibrationsApi, ACalibrationByE50RefAndMMeetsMAndPairsEveryReferenceRun) {
    json request = calibrationRequest();
    request["targets"].erase("poisson");
    request["targets"]["m"] = 1.0 / 3.0;
    request["targets"]["second_confining_kPa"] = 300;
    const json done =
        waitForStatus(port(), path(submit(request)), kFinished, std::chrono::seconds(120));
    ASSERT_EQ(done["status"], "ok") << done;
    const json& answer = done["answer"];
    EXPECT_EQ(answer["status"], "converged") << answer["explanation"];
    EXPECT_EQ(answer["verdicts"]["m"]["settled"], "within");
    EXPECT_NEAR(answer["verified"]["m"].get<double>(), 1.0 / 3.0, 1e-6);
    EXPECT_EQ(answer["reachable"]["m"], true);
    EXPECT_EQ(done["request"]["tolerances"]["m"], 0.05);
    // Every replicate at the answer carries its packing's paired m.
    ASSERT_FALSE(answer["verification"].empty());
    for (const json& replicate : answer["verification"]) {
        EXPECT_EQ(replicate["confining_kPa"], 100);
        EXPECT_NEAR(replicate["m"].get<double>(), 1.0 / 3.0, 1e-6) << replicate;
    }
    // The runs it went through: each at 100 kPa has a twin at 300 kPa on the same packing and
    // particles, stored as a run like any other.
    std::map<std::string, std::set<double>> stresses;  // particles and seed -> stresses run
    for (const json& runId : answer["run_ids"]) {
        const json run = get(port(), "/api/runs/" + runId.dump()).json();
        ASSERT_EQ(run["status"], "ok") << run;
        json packing = run["spec"];
        const json confining = packing["confining_kPa"];
        ASSERT_EQ(confining.size(), 1u) << confining;
        packing.erase("confining_kPa");
        stresses[packing.dump()].insert(confining[0].get<double>());
    }
    ASSERT_FALSE(stresses.empty());
    for (const auto& [packing, run] : stresses)
        EXPECT_EQ(run, (std::set<double>{100.0, 300.0})) << packing;

    // m = 0.6: the contacts give 1/3 at every point, so it is out of reach and said so.
    request["targets"]["m"] = 0.6;
    const json beyond =
        waitForStatus(port(), path(submit(request)), kFinished, std::chrono::seconds(120));
    ASSERT_EQ(beyond["status"], "ok") << beyond;
    const json& miss = beyond["answer"];
    EXPECT_NE(miss["status"], "converged");
    EXPECT_EQ(miss["reachable"]["m"], false);
    EXPECT_LT(miss["reachable_range"]["m"]["max"].get<double>(), 0.6 - 0.05);
    EXPECT_NE(miss["explanation"].get<std::string>().find("m "), std::string::npos)
        << miss["explanation"];
    // Friction and E50^ref are still met.
    EXPECT_EQ(miss["within_tolerance"]["friction_deg"], true);
    EXPECT_EQ(miss["within_tolerance"]["E_MPa"], true);
}

// E_oed^ref beside φ' and E50^ref: every run at the reference stress has its oedometer twin on
// the same packing, stored as an oedometer run; the answer counts them and gives each packing's
// E_oed^ref.
TEST_F(CalibrationsApi, ACalibrationByEoedRunsAnOedometerTwinOfEveryReferenceRun) {
    const calibration::ParticleParameters truth = calibrationTruth();
    json request = calibrationRequest();
    request["targets"].erase("poisson");
    request["targets"]["E_oed_MPa"] = syntheticOedometerModulusPa(truth, 100e3) / 1e6;
    const Reply accepted = postJson(port(), "/api/calibrations", request.dump());
    ASSERT_EQ(accepted.status, 202) << accepted.body;
    const std::int64_t id = accepted.json()["id"];
    const json calibration = waitForStatus(port(), path(id), kFinished, std::chrono::seconds(120));
    ASSERT_EQ(calibration["status"], "ok") << calibration;
    const json& answer = calibration["answer"];
    EXPECT_EQ(answer["status"], "converged") << answer["explanation"];
    EXPECT_EQ(answer["verdicts"]["E_oed_MPa"]["settled"], "within");
    EXPECT_NEAR(answer["parameters"]["friction_deg"].get<double>(), truth.frictionDeg, 3.0);
    EXPECT_NEAR(answer["parameters"]["E_MPa"].get<double>() / (truth.youngModulusPa / 1e6), 1.0,
                0.25);
    EXPECT_NEAR(answer["verified"]["E_oed_MPa"].get<double>() /
                    request["targets"]["E_oed_MPa"].get<double>(),
                1.0, 0.1);
    const json& range = answer["reachable_range"]["E_oed_MPa"];
    EXPECT_LE(range["min"].get<double>(), request["targets"]["E_oed_MPa"].get<double>());
    EXPECT_GE(range["max"].get<double>(), request["targets"]["E_oed_MPa"].get<double>());
    EXPECT_EQ(calibration["request"]["tolerances"]["E_oed_relative"], 0.1);
    EXPECT_EQ(calibration["request"]["targets"]["oedometer_stages_kPa"], nullptr);

    // Half the new runs are oedometers, stored as such, one per packing run at the reference.
    const json oedometers = get(port(), "/api/runs?kind=oedometer&limit=200").json();
    const json shears = get(port(), "/api/runs?kind=biaxial&limit=200").json();
    EXPECT_EQ(answer["oedometer_runs"], oedometers["total"]);
    EXPECT_EQ(oedometers["total"], shears["total"]);
    EXPECT_EQ(answer["runs_used"].get<int>(),
              oedometers["total"].get<int>() + shears["total"].get<int>());
    ASSERT_FALSE(answer["verification"].empty());
    for (const json& row : answer["verification"]) {
        ASSERT_TRUE(row["E_oed_MPa"].is_number()) << row;
        EXPECT_NEAR(row["E_oed_MPa"].get<double>() /
                        (syntheticOedometerModulusPa(
                             calibration::particleParametersFrom(answer["parameters"]), 100e3) /
                         1e6),
                    1.0, 0.02);
    }
    const json document = get(port(), "/api/openapi.json").json();
    EXPECT_TRUE(document["components"]["schemas"]["CalibrationAnswer"]["properties"].contains(
        "oedometer_runs"));
}

TEST_F(CalibrationsApi, CancellingARunningCalibrationCancelsItsRuns) {
    control_->runMilliseconds = 20000;
    const std::int64_t id = submit(calibrationRequest());
    waitForRunCount(port(), "running", 1);

    const Reply requested = deleteRequest(port(), path(id));
    ASSERT_EQ(requested.status, 202) << requested.body;
    EXPECT_EQ(requested.json()["cancel_requested"], true);

    const json calibration = waitForStatus(port(), path(id), kFinished, std::chrono::seconds(20));
    EXPECT_EQ(calibration["status"], "cancelled") << calibration;
    EXPECT_EQ(calibration["answer"]["status"], "cancelled");
    EXPECT_EQ(get(port(), "/api/runs?limit=0&status=queued").json()["total"], 0);
    EXPECT_EQ(get(port(), "/api/runs?limit=0&status=running").json()["total"], 0);
    EXPECT_GE(get(port(), "/api/runs?limit=0&status=cancelled").json()["total"], 1);
    EXPECT_EQ(deleteRequest(port(), path(id)).status, 409);
}

TEST_F(CalibrationsApi, CancellingAWaitingCalibrationEndsItBeforeItStarts) {
    // One worker, so one study at a time: the second waits behind the first.
    control_->runMilliseconds = 20000;
    const std::int64_t first = submit(calibrationRequest());
    waitForRunCount(port(), "running", 1);
    json other = calibrationRequest();
    other["targets"]["friction_deg"] = 30;
    const std::int64_t second = submit(other);

    const Reply cancelled = deleteRequest(port(), path(second));
    ASSERT_EQ(cancelled.status, 200) << cancelled.body;
    EXPECT_EQ(cancelled.json()["status"], "cancelled");
    EXPECT_EQ(cancelled.json()["reason"], "cancelled before it started");
    EXPECT_EQ(cancelled.json()["answer"], nullptr);
    EXPECT_EQ(cancelled.json()["started_at"], nullptr);
    EXPECT_EQ(deleteRequest(port(), path(second)).status, 409);

    EXPECT_EQ(get(port(), path(first)).json()["status"], "running");
    EXPECT_EQ(deleteRequest(port(), path(first)).status, 202);
    waitForStatus(port(), path(first), {"cancelled"}, std::chrono::seconds(20));
}

TEST_F(CalibrationsApi, StopCancelsTheRunningCalibrationAndKeepsTheWaitingOne) {
    control_->runMilliseconds = 20000;
    const std::int64_t running = submit(calibrationRequest());
    waitForRunCount(port(), "running", 1);
    const std::int64_t waiting = submit(calibrationRequest());
    const auto stopBegan = std::chrono::steady_clock::now();
    server_.reset();
    EXPECT_LT(std::chrono::steady_clock::now() - stopBegan, std::chrono::seconds(10));
    EXPECT_EQ(queryRows(database(), "SELECT id, status FROM calibrations ORDER BY id"),
              (std::vector<std::string>{std::to_string(running) + "|cancelled",
                                        std::to_string(waiting) + "|queued"}));
    EXPECT_EQ(queryRows(database(), "SELECT COUNT(*) FROM runs WHERE status = 'running'"),
              std::vector<std::string>{"0"});

    control_->runMilliseconds = 0;
    start();
    const json resumed = waitForStatus(port(), path(waiting), kFinished, std::chrono::seconds(120));
    EXPECT_EQ(resumed["status"], "ok") << resumed;
    EXPECT_EQ(resumed["answer"]["status"], "converged");
    EXPECT_EQ(get(port(), path(running)).json()["status"], "cancelled");
}

TEST_F(CalibrationsApi, CalibrationIsRefusedWhileTooManyStudiesWait) {
    startWithQueueLimit(1);
    control_->runMilliseconds = 20000;
    submit(calibrationRequest());
    waitForRunCount(port(), "running", 1);
    submit(calibrationRequest());
    expectQueueFull(calibrationRequest(), 2);
}

TEST_F(CalibrationsApi, APorosityTheStoreSawASeedRefuseIsRefusedBeforeAnyRun) {
    start();
    json request = calibrationRequest();
    request["sample"] = {{"width_mm", 25}, {"height_mm", 50}, {"porosity", 0.16}};
    // What a first packing of seed 2 left in the store: its densest and loosest states.
    const std::string relation = relationOf(request);
    addPackingTrials(database(), {{relation, 2, 0.16, 0.0, 0.1684},
                                  {relation, 2, 0.16, 60.0, 0.2101},
                                  {relation, 1, 0.16, 0.0, 0.1590}});
    const Reply refused = postJson(port(), "/api/calibrations", request.dump());
    EXPECT_EQ(refused.status, 422) << refused.body;
    EXPECT_EQ(refused.json().value("field", ""), "/sample/porosity") << refused.body;
    const std::string message = refused.json().value("error", "");
    EXPECT_NE(message.find("seed 2"), std::string::npos) << message;
    EXPECT_NE(message.find("0.1684 to 0.2101"), std::string::npos) << message;
    EXPECT_NE(message.find("relative_density"), std::string::npos) << message;
    EXPECT_EQ(get(port(), "/api/calibrations").json()["total"], 0) << "nothing stored";
    EXPECT_EQ(control_->runs.load(), 0);
    // Inside seed 2's range (within the tolerance), or by relative density: accepted.
    request["sample"]["porosity"] = 0.166;
    submit(request);
    request["sample"].erase("porosity");
    request["sample"]["relative_density"] = 0.9;
    submit(request);
}

// A packing that reached its own target stopped there; a denser target may still pack.
TEST_F(CalibrationsApi, APorosityASeedReachedForAnotherTargetBoundsNothing) {
    start();
    json request = calibrationRequest();
    request["sample"] = {{"width_mm", 15}, {"height_mm", 30}, {"porosity", 0.18}};
    const std::string relation = relationOf(request);
    addPackingTrials(database(), {{relation, 1, 0.185, 0.0, 0.1835}});
    submit(request);
    // The same porosity missed by a search for a denser target is a bound.
    addPackingTrials(database(), {{relation, 1, 0.13, 0.0, 0.1860}});
    request["sample"]["porosity"] = 0.178;
    const Reply refused = postJson(port(), "/api/calibrations", request.dump());
    EXPECT_EQ(refused.status, 422) << refused.body;
    EXPECT_NE(refused.json().value("error", "").find("no denser than 0.186"), std::string::npos)
        << refused.body;
}

TEST_F(CalibrationsApi, CalibrationStartsOnAFreeStudyThreadWhileASweepIsFollowed) {
    ServerOptions options = testServerOptions(directory_.path());
    options.workers = 2;
    start(options);
    control_->runMilliseconds = 20000;
    const Reply sweep = postJson(port(), "/api/sweeps", sweepRequest().dump());
    ASSERT_EQ(sweep.status, 202) << sweep.body;
    waitForStatus(port(), "/api/sweeps/" + sweep.json()["id"].dump(), {"running"},
                  std::chrono::seconds(10));
    const std::int64_t id = submit(calibrationRequest());
    waitForStatus(port(), path(id), {"running"}, std::chrono::seconds(10));
}

TEST(CalibrationRestart, CalibrationACrashLeftRunningFailsAndAQueuedOneRuns) {
    TemporaryDirectory directory;
    const ServerOptions options = testServerOptions(directory.path());
    std::int64_t interrupted = 0;
    std::int64_t queued = 0;
    {
        // What a process killed in the middle of a calibration leaves behind.
        db::Store store(options.databasePath);
        const std::string request =
            calibration::readCalibrationSpec(calibrationRequest()).canonical.dump();
        interrupted = store.createCalibration(request).id;
        store.updateCalibrationProgress(interrupted,
                                        R"({"phase": "verification", "runs_done": 4, "iteration": 1,
                             "best_error": 2.5})");
        queued = store.createCalibration(request).id;
    }
    StudyServer server(options);
    const std::string interruptedPath = "/api/calibrations/" + std::to_string(interrupted);
    const json failed = get(server.port(), interruptedPath).json();
    EXPECT_EQ(failed["status"], "failed");
    EXPECT_EQ(failed["reason"], "interrupted by a server restart");
    EXPECT_EQ(failed["progress"]["runs_done"], 4);
    EXPECT_EQ(failed["answer"], nullptr);

    const json resumed = waitForStatus(server.port(), "/api/calibrations/" + std::to_string(queued),
                                       kFinished, std::chrono::seconds(120));
    EXPECT_EQ(resumed["status"], "ok") << resumed;
    EXPECT_EQ(resumed["answer"]["status"], "converged");
}

TEST_F(CalibrationsApi, BadCalibrationsAreRefusedNamingTheFieldAndStoreNothing) {
    const std::vector<std::string> before = databaseSnapshot(database());
    json noTargets = calibrationRequest();
    noTargets.erase("targets");
    expectRefused(noTargets, "/targets");
    json emptyTargets = calibrationRequest();
    emptyTargets["targets"] = json::object();
    expectRefused(emptyTargets, "/targets");
    json incompressible = calibrationRequest();
    incompressible["targets"]["poisson"] = 0.5;
    expectRefused(incompressible, "/targets/poisson");
    json reversed = calibrationRequest();
    reversed["bounds"]["friction_deg"] = {40, 10};
    expectRefused(reversed, "/bounds/friction_deg");
    json unknownField = calibrationRequest();
    unknownField["colour"] = "red";
    expectRefused(unknownField, "/colour");
    json unknownTarget = calibrationRequest();
    unknownTarget["targets"]["cohesion_kPa"] = 5;
    expectRefused(unknownTarget, "/targets/cohesion_kPa");

    EXPECT_EQ(postJson(port(), "/api/calibrations", "\"targets\"").status, 400);
    EXPECT_EQ(databaseSnapshot(database()), before);
    EXPECT_EQ(control_->runs, 0);
}

TEST_F(CalibrationsApi, UnknownCalibrationsAndMethodsAreRefused) {
    EXPECT_EQ(get(port(), "/api/calibrations/999").status, 404);
    EXPECT_EQ(get(port(), "/api/calibrations/-1").status, 404);
    EXPECT_EQ(deleteRequest(port(), "/api/calibrations/999").status, 404);
    EXPECT_EQ(deleteRequest(port(), "/api/calibrations/abc").status, 404);
    const Reply put = sendRaw(port(), buildRequest("PUT", "/api/calibrations/1", "{}",
                                                   {"Content-Type: application/json"}));
    EXPECT_EQ(put.status, 405);
    EXPECT_EQ(put.header("allow"), "GET, DELETE, HEAD");
    const Reply deleteAll = deleteRequest(port(), "/api/calibrations");
    EXPECT_EQ(deleteAll.status, 405);
    EXPECT_EQ(deleteAll.header("allow"), "POST, GET, HEAD");
    EXPECT_EQ(get(port(), "/api/calibrations?offset=-1").status, 400);
}

// A request that leaves a field out is stored with exactly the default the schema declares.
TEST_F(CalibrationsApi, AFieldLeftOutIsStoredWithTheSchemasDefault) {
    const std::int64_t id = submit({{"targets", {{"friction_deg", 30}}}});
    const json stored = get(port(), path(id)).json()["request"];
    const json schemas = get(port(), "/api/openapi.json").json()["components"]["schemas"];
    const auto& table = contract::detail::calibrationRequestTable();
    int checked = 0;
    for (const auto& row : table.rows) {
        if (row.type == contract::detail::FieldType::object ||
            row.type == contract::detail::FieldType::embedded || row.pointer == "/test" ||
            row.pointer == "/targets/friction_deg")
            continue;
        const std::string parent = row.pointer.substr(0, row.pointer.rfind('/'));
        std::string component = "CalibrationRequest" + parent;
        std::ranges::replace(component, '/', '.');
        if (parent.empty()) component = "CalibrationRequest.biaxial";
        const json declared =
            schemas[component]["properties"][row.pointer.substr(row.pointer.rfind('/') + 1)];
        ASSERT_TRUE(declared.contains("default")) << row.pointer << " in " << component;
        EXPECT_EQ(stored.at(json::json_pointer(row.pointer)), declared["default"]) << row.pointer;
        ++checked;
    }
    EXPECT_GT(checked, 20);
}

}  // namespace
}  // namespace graincal::service::testing
