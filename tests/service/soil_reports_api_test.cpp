// Soil reports through the API, with a laboratory whose every test follows Hardening Soil
// exactly (hardening_soil_run_backend.hpp): a report's runs are queued, run and read into the
// parameters the curves were made from; its tables export as CSV and PLAXIS's; the same report
// again runs nothing; bad requests are refused with 400 at the field's pointer, with nothing
// stored; a running report is cancelled with its runs; a stop leaves it to finish after the
// restart.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>

#include "graincal/http/server.hpp"
#include "hardening_soil_run_backend.hpp"
#include "server_test_support.hpp"
#include "study_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

const std::set<std::string> kFinished = {"ok", "failed", "cancelled"};

/// Biaxial, a 20 x 40 mm sample at four stresses on three packings: 3 x (1 + 4) = 15 runs.
json reportRequest() {
    return {{"test", "biaxial"},
            {"sample", {{"width_mm", 20}, {"height_mm", 40}}},
            {"confining_kPa", {50, 100, 200, 400}},
            {"replicates", 3}};
}

class SoilReportsApi : public ::testing::Test {
  protected:
    SoilReportsApi() { start(); }

    void start() {
        server_.reset();
        server_ = std::make_unique<Server>(testServerOptions(directory_.path()),
                                           hardeningSoilRunBackend(control_));
        port_ = server_->start();
    }
    int port() const { return port_; }
    std::string database() const { return (directory_.path() / "graincal.sqlite").string(); }
    static std::string path(std::int64_t id) { return "/api/soil_reports/" + std::to_string(id); }

    std::int64_t submit(const json& request) {
        const Reply reply = postJson(port(), "/api/soil_reports", request.dump());
        EXPECT_EQ(reply.status, 202) << reply.body;
        return reply.json().value("id", std::int64_t{0});
    }
    json finished(std::int64_t id) { return waitForStatus(port(), path(id), kFinished); }
    void expectRefused(const json& request, const std::string& field) {
        const Reply reply = postJson(port(), "/api/soil_reports", request.dump());
        EXPECT_EQ(reply.status, 400) << request << " -> " << reply.body;
        EXPECT_EQ(reply.json().value("field", ""), field) << reply.body;
        EXPECT_FALSE(reply.json().value("error", "").empty()) << reply.body;
    }

    TemporaryDirectory directory_;
    std::shared_ptr<SyntheticLabControl> control_ = std::make_shared<SyntheticLabControl>();
    std::unique_ptr<Server> server_;
    int port_ = 0;
};

/// The number in the cell after `name` of the first line of `text` that begins with it.
double cellAfter(const std::string& text, const std::string& name, char separator) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind(name + separator, 0) != 0) continue;
        const std::string rest = line.substr(name.size() + 1);
        return std::stod(rest.substr(0, rest.find(separator)));
    }
    ADD_FAILURE() << "no row " << name << " in\n" << text;
    return std::nan("");
}

TEST_F(SoilReportsApi, ReportRunsEveryTestAndReadsTheSoilItsCurvesFollow) {
    const Reply accepted = postJson(port(), "/api/soil_reports", reportRequest().dump());
    ASSERT_EQ(accepted.status, 202) << accepted.body;
    const std::int64_t id = accepted.json()["id"];
    EXPECT_EQ(accepted.json()["status"], "queued");
    EXPECT_EQ(accepted.json()["runs"], 15);
    EXPECT_EQ(accepted.header("location"), path(id));

    const json done = finished(id);
    ASSERT_EQ(done["status"], "ok") << done;
    EXPECT_EQ(done["outcome"], "ok");
    EXPECT_EQ(done["progress"]["runs_done"], 15);
    EXPECT_EQ(done["progress"]["runs_total"], 15);
    EXPECT_EQ(done["progress"]["percent"], 100.0);
    EXPECT_TRUE(done["finished_at"].is_string());
    EXPECT_EQ(done["request"]["replicates"], 3);
    EXPECT_EQ(done["request"]["p_ref_kPa"], 100.0);
    EXPECT_EQ(control_->runs, 15);

    // The plan's order: per packing the oedometer, then the shear test at each stress.
    ASSERT_EQ(done["runs"].size(), 15u);
    EXPECT_EQ(done["runs"][0]["test"], "oedometer");
    EXPECT_EQ(done["runs"][0]["confining_kPa"], nullptr);
    EXPECT_EQ(done["runs"][1]["test"], "shear");
    EXPECT_EQ(done["runs"][1]["confining_kPa"], 50.0);
    EXPECT_EQ(done["runs"][14]["seed"], 3);
    EXPECT_EQ(done["runs"][14]["confining_kPa"], 400.0);
    for (const json& run : done["runs"]) {
        EXPECT_EQ(run["status"], "ok");
        EXPECT_EQ(run["from_cache"], false);
        const json stored = get(port(), "/api/runs/" + run["run_id"].dump()).json();
        EXPECT_EQ(stored["kind"], run["test"] == "oedometer" ? "oedometer" : "biaxial");
        EXPECT_EQ(stored["spec"]["sample"]["seed"], run["seed"]);
    }

    // Stiffness factors 0.9, 1.0, 1.1 on E50^ref 30 MPa: per packing 27, 30, 33 — mean 30,
    // SD 3, SE √3; every other parameter the same on each packing.
    const json& report = done["report"];
    ASSERT_TRUE(report["problems"].empty()) << report["problems"];
    EXPECT_EQ(report["status"], "ok");
    EXPECT_EQ(report["soil_report_id"], id);
    EXPECT_EQ(report["runs_from_cache"], 0);
    const json& p = report["parameters"];
    EXPECT_NEAR(p["E50_ref_MPa"]["mean"].get<double>(), 30.0, 1e-6);
    EXPECT_NEAR(p["E50_ref_MPa"]["sd"].get<double>(), 3.0, 1e-6);
    EXPECT_NEAR(p["E50_ref_MPa"]["se"].get<double>(), std::sqrt(3.0), 1e-6);
    EXPECT_EQ(p["E50_ref_MPa"]["packings"], 3);
    EXPECT_NEAR(p["m"]["mean"].get<double>(), 0.5, 1e-9);
    EXPECT_NEAR(p["E_ur_ref_MPa"]["mean"].get<double>(), 90.0, 1e-5);
    EXPECT_NEAR(p["nu_ur"]["mean"].get<double>(), 0.2, 1e-12);
    EXPECT_NEAR(p["phi_deg"]["mean"].get<double>(), 35.0, 1e-9);
    EXPECT_NEAR(p["psi_deg"]["mean"].get<double>(), 8.0, 1e-12);
    EXPECT_NEAR(p["R_f"]["mean"].get<double>(), 0.85, 1e-6);
    EXPECT_NEAR(p["E_oed_ref_MPa"]["mean"].get<double>(), 25.0, 1e-6);
    EXPECT_NEAR(p["K0_nc"]["mean"].get<double>(), 0.45, 1e-12);
    // What the page draws: each packing's E50 and peak at every stress.
    ASSERT_EQ(report["packings"].size(), 3u);
    ASSERT_EQ(report["packings"][0]["stresses"].size(), 4u);
    EXPECT_NEAR(report["packings"][0]["stresses"][3]["E50_MPa"].get<double>(), 0.9 * 30 * 2, 1e-9);
}

TEST_F(SoilReportsApi, ReportExportsItsTableAsCsvAndAsPlaxisNamesIt) {
    const std::int64_t id = submit(reportRequest());
    ASSERT_EQ(finished(id)["status"], "ok");

    const Reply csv = get(port(), path(id) + "/export?format=csv");
    ASSERT_EQ(csv.status, 200) << csv.body;
    EXPECT_EQ(csv.json()["soil_report_id"], id);
    EXPECT_EQ(csv.json()["filename"], "soil-report-" + std::to_string(id) + ".csv");
    EXPECT_EQ(csv.json()["media_type"], "text/csv");
    const std::string csvText = csv.json()["text"];
    EXPECT_NEAR(cellAfter(csvText, "E50_ref_MPa,MPa", ','), 30.0, 1e-4);
    EXPECT_NEAR(cellAfter(csvText, "phi_deg,deg", ','), 35.0, 1e-4);

    const Reply plaxis = get(port(), path(id) + "/export?format=plaxis");
    ASSERT_EQ(plaxis.status, 200) << plaxis.body;
    const std::string table = plaxis.json()["text"];
    // PLAXIS's kN/m2: 30 MPa is 30000.
    EXPECT_NEAR(cellAfter(table, "E50ref", '\t'), 30000.0, 0.1);
    EXPECT_NEAR(cellAfter(table, "Eoedref", '\t'), 25000.0, 0.1);
    EXPECT_NEAR(cellAfter(table, "Rf", '\t'), 0.85, 1e-5);

    const Reply unknown = get(port(), path(id) + "/export?format=xml");
    EXPECT_EQ(unknown.status, 400);
    EXPECT_EQ(unknown.json()["field"], "format");
    EXPECT_EQ(get(port(), path(id) + "/export").status, 400);
    EXPECT_EQ(get(port(), path(id) + "/export?format=csv&x=1").status, 400);
    EXPECT_EQ(get(port(), "/api/soil_reports/999/export?format=csv").status, 404);
}

TEST_F(SoilReportsApi, TheSameReportAgainRunsNothing) {
    const json first = finished(submit(reportRequest()));
    ASSERT_EQ(first["status"], "ok");
    ASSERT_EQ(control_->runs, 15);

    const std::int64_t secondId = submit(reportRequest());
    const json second = finished(secondId);
    ASSERT_EQ(second["status"], "ok") << second;
    EXPECT_EQ(control_->runs, 15);
    EXPECT_EQ(get(port(), "/api/runs?limit=0").json()["total"], 15);
    EXPECT_EQ(second["report"]["runs_from_cache"], 15);
    ASSERT_EQ(second["runs"].size(), first["runs"].size());
    for (std::size_t k = 0; k < first["runs"].size(); ++k) {
        EXPECT_EQ(second["runs"][k]["run_id"], first["runs"][k]["run_id"]);
        EXPECT_EQ(second["runs"][k]["from_cache"], true);
    }
    EXPECT_EQ(second["report"]["parameters"], first["report"]["parameters"]);

    const json listing = get(port(), "/api/soil_reports").json();
    EXPECT_EQ(listing["total"], 2);
    ASSERT_EQ(listing["items"].size(), 2u);
    EXPECT_EQ(listing["items"][0]["id"], secondId);
    EXPECT_EQ(listing["items"][0]["outcome"], "ok");
    EXPECT_FALSE(listing["items"][0].contains("runs"));
    EXPECT_FALSE(listing["items"][0].contains("report"));
    const json older = get(port(), "/api/soil_reports?limit=1&offset=1").json();
    ASSERT_EQ(older["items"].size(), 1u);
    EXPECT_EQ(older["items"][0]["id"], first["id"]);
}

TEST_F(SoilReportsApi, BadReportsAreRefusedAtTheFieldAndStoreNothing) {
    const std::vector<std::string> before = databaseSnapshot(database());
    json twoStresses = reportRequest();
    twoStresses["confining_kPa"] = {50, 100};
    expectRefused(twoStresses, "/confining_kPa");
    json unknownField = reportRequest();
    unknownField["colour"] = "red";
    expectRefused(unknownField, "/colour");
    json notShear = reportRequest();
    notShear["test"] = "oedometer";
    expectRefused(notShear, "/test");
    json noReplicates = reportRequest();
    noReplicates["replicates"] = 0;
    expectRefused(noReplicates, "/replicates");
    json negativeStress = reportRequest();
    negativeStress["p_ref_kPa"] = -100;
    expectRefused(negativeStress, "/p_ref_kPa");
    json pRefAboveTheStages = reportRequest();
    pRefAboveTheStages["p_ref_kPa"] = 1000;  // the default stages end at 512 kPa
    expectRefused(pRefAboveTheStages, "/oedometer_stages_kPa");
    json badGrain = reportRequest();
    badGrain["material"] = {{"friction_deg", 95}};
    expectRefused(badGrain, "/material/friction_deg");

    EXPECT_EQ(postJson(port(), "/api/soil_reports", "[1, 2]").status, 400);
    EXPECT_EQ(postJson(port(), "/api/soil_reports", "{\"test\":").status, 400);
    EXPECT_EQ(databaseSnapshot(database()), before);
    EXPECT_EQ(control_->runs, 0);
    EXPECT_EQ(get(port(), "/api/soil_reports").json()["total"], 0);
}

TEST_F(SoilReportsApi, CancellingARunningReportCancelsItsRuns) {
    control_->runMilliseconds = 20000;
    const std::int64_t id = submit(reportRequest());
    waitForRunCount(port(), "running", 1);
    // The report turns running when its study's follower starts, which may come a moment after
    // a worker has taken its first run.
    const json running = waitForStatus(port(), path(id), {"running", "ok", "failed", "cancelled"},
                                       std::chrono::seconds(20));
    EXPECT_EQ(running["status"], "running");
    EXPECT_EQ(get(port(), path(id) + "/export?format=csv").status, 409);

    const Reply requested = deleteRequest(port(), path(id));
    ASSERT_EQ(requested.status, 202) << requested.body;
    EXPECT_EQ(requested.json()["cancel_requested"], true);
    const json cancelled = waitForStatus(port(), path(id), kFinished, std::chrono::seconds(20));
    EXPECT_EQ(cancelled["status"], "cancelled") << cancelled;
    EXPECT_EQ(cancelled["report"], nullptr);
    EXPECT_EQ(get(port(), "/api/runs?limit=0&status=queued").json()["total"], 0);
    EXPECT_EQ(get(port(), "/api/runs?limit=0&status=running").json()["total"], 0);
    EXPECT_EQ(get(port(), "/api/runs?limit=0&status=cancelled").json()["total"], 15);
    EXPECT_EQ(deleteRequest(port(), path(id)).status, 409);
    EXPECT_EQ(deleteRequest(port(), "/api/soil_reports/999").status, 404);
}

TEST_F(SoilReportsApi, ReportInterruptedByAStopFinishesAfterTheRestart) {
    control_->runMilliseconds = 100;
    const std::int64_t id = submit(reportRequest());
    waitForRunCount(port(), "ok", 2);
    server_.reset();

    // The stop left the report unfinished and its runs to run, not cancelled.
    EXPECT_EQ(
        queryRows(database(), "SELECT status FROM soil_reports WHERE id = " + std::to_string(id)),
        std::vector<std::string>{"running"});
    EXPECT_EQ(queryRows(database(), "SELECT COUNT(*) FROM runs WHERE status = 'cancelled'"),
              std::vector<std::string>{"0"});
    EXPECT_LT(control_->runs, 15);

    control_->runMilliseconds = 0;
    start();
    const json report = finished(id);
    EXPECT_EQ(report["status"], "ok");
    EXPECT_EQ(report["progress"]["ok"], 15);
    EXPECT_NEAR(report["report"]["parameters"]["m"]["mean"].get<double>(), 0.5, 1e-9);
}

TEST_F(SoilReportsApi, TheServedOpenApiDeclaresTheRequestAndItsRoutes) {
    const json document = get(port(), "/api/openapi.json").json();
    const json& paths = document["paths"];
    EXPECT_EQ(paths["/api/soil_reports"]["post"]["requestBody"]["content"]["application/json"]
                   ["schema"]["$ref"],
              "#/components/schemas/SoilReportRequest");
    EXPECT_TRUE(paths["/api/soil_reports"]["post"]["responses"].contains("422"));
    for (const char* route : {"/api/soil_reports/{id}", "/api/soil_reports/{id}/export"})
        EXPECT_TRUE(paths.contains(route)) << route;
    EXPECT_TRUE(paths["/api/soil_reports/{id}"].contains("delete"));
    // The request's variants come from the table the server reads requests with.
    const json& request = document["components"]["schemas"]["SoilReportRequest"];
    ASSERT_TRUE(request.contains("oneOf")) << request;
    EXPECT_EQ(request["oneOf"].size(), 2u);
}

TEST_F(SoilReportsApi, UnknownReportsAndMethodsAreRefused) {
    EXPECT_EQ(get(port(), "/api/soil_reports/999").status, 404);
    EXPECT_EQ(get(port(), "/api/soil_reports/abc").status, 404);
    EXPECT_EQ(get(port(), "/api/soil_reports?status=ok").status, 400);
    EXPECT_EQ(get(port(), "/api/soil_reports?limit=501").status, 400);
    const Reply put = sendRaw(port(), buildRequest("PUT", "/api/soil_reports/1", "{}",
                                                   {"Content-Type: application/json"}));
    EXPECT_EQ(put.status, 405);
    EXPECT_EQ(put.header("allow"), "GET, DELETE, HEAD");
}

}  // namespace
}  // namespace graincal::service::testing
