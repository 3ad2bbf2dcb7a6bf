// Sweeps and correlations through the API, with the synthetic laboratory: a sweep's runs are
// queued, run and fitted; its correlations are listed, all or by sweep; an identical sweep is
// answered from the cache; bad requests are refused naming the field, with nothing stored; a
// sweep that a stop interrupted finishes after the restart.

#include <gtest/gtest.h>

#include <algorithm>

#include "graincal/calibration/sweep_spec.hpp"
#include "graincal/contract/sweep_request_table.hpp"
#include "server_test_support.hpp"
#include "study_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

class SweepsApi : public SweepStudyTest {
  protected:
    nlohmann::json finished(std::int64_t sweepId) {
        return waitForStatus(port(), path(sweepId), {"ok", "failed", "cancelled"});
    }
};

const json& correlationNamed(const json& correlations, const std::string& name) {
    for (const json& correlation : correlations) {
        if (correlation["name"] == name) return correlation;
    }
    static const json none;
    ADD_FAILURE() << "no correlation " << name << " in " << correlations;
    return none;
}

TEST_F(SweepsApi, SweepRunsItsDesignAndFitsTheStudysFrictionLaw) {
    const Reply accepted = postJson(port(), "/api/sweeps", sweepRequest().dump());
    ASSERT_EQ(accepted.status, 202) << accepted.body;
    const std::int64_t id = accepted.json()["id"];
    EXPECT_EQ(accepted.json()["status"], "queued");
    EXPECT_EQ(accepted.json()["runs"], 12);
    EXPECT_EQ(accepted.header("location"), "/api/sweeps/" + std::to_string(id));

    const json sweep = finished(id);
    EXPECT_EQ(sweep["status"], "ok");
    EXPECT_EQ(sweep["spec"]["test"], "biaxial");
    EXPECT_EQ(sweep["spec"]["design"]["kind"], "grid");
    EXPECT_TRUE(sweep["finished_at"].is_string());
    EXPECT_EQ(sweep["progress"], json::parse(R"({"queued": 0, "running": 0, "ok": 12, "failed": 0,
                                                 "cancelled": 0, "total": 12, "percent": 100.0})"));
    ASSERT_EQ(sweep["runs"].size(), 12u);
    // Design point slowest, confining stress next.
    EXPECT_EQ(sweep["runs"][0]["parameters"]["friction_deg"], 10.0);
    EXPECT_EQ(sweep["runs"][0]["parameters"]["confining_kPa"], 50.0);
    EXPECT_EQ(sweep["runs"][1]["parameters"]["confining_kPa"], 100.0);
    EXPECT_EQ(sweep["runs"][11]["parameters"]["friction_deg"], 45.0);
    for (const json& run : sweep["runs"]) {
        EXPECT_EQ(run["status"], "ok");
        EXPECT_EQ(run["progress_percent"], 100.0);
        const json stored = get(port(), "/api/runs/" + run["run_id"].dump()).json();
        EXPECT_EQ(stored["kind"], "biaxial");
        EXPECT_EQ(stored["spec"]["material"]["friction_deg"], run["parameters"]["friction_deg"]);
    }
    EXPECT_EQ(control_->runs, 12);

    // The model's peak friction is the study's eq. 4.17: a = 4.97, b = 17.49/0.37,
    // c = 10.756/0.37.
    const json& peak = correlationNamed(sweep["correlations"], "peak_friction");
    EXPECT_NEAR(peak["parameters"]["a"].get<double>(), 4.97, 0.05);
    EXPECT_NEAR(peak["parameters"]["b"].get<double>(), 17.49 / 0.37, 0.3);
    EXPECT_NEAR(peak["parameters"]["c"].get<double>(), 10.756 / 0.37, 0.3);
    EXPECT_GT(peak["r2"].get<double>(), 0.9999);
    EXPECT_EQ(peak["sweep_id"], id);
}

TEST_F(SweepsApi, CorrelationsAreListedAllOrBySweep) {
    const std::int64_t id = submit(sweepRequest());
    const json sweep = finished(id);
    ASSERT_FALSE(sweep["correlations"].empty());

    const json all = get(port(), "/api/correlations").json();
    ASSERT_EQ(all["items"].size(), sweep["correlations"].size());
    for (const json& correlation : all["items"]) {
        EXPECT_EQ(correlation["sweep_id"], id);
        for (const char* field : {"id", "name", "equation", "parameters", "r2", "points", "ranges",
                                  "validity", "checks", "fitted_at"})
            EXPECT_TRUE(correlation.contains(field)) << field << " in " << correlation;
        EXPECT_TRUE(correlation["ranges"].is_array());
        EXPECT_FALSE(correlation["validity"].get<std::string>().empty());
    }
    const json first = all["items"][0];
    EXPECT_EQ(get(port(), "/api/correlations/" + first["id"].dump()).json(), first);
    EXPECT_EQ(get(port(), "/api/correlations?sweep_id=" + std::to_string(id)).json(), all);

    EXPECT_EQ(get(port(), "/api/correlations?sweep_id=999").status, 404);
    EXPECT_EQ(get(port(), "/api/correlations?sweep_id=abc").status, 400);
    EXPECT_EQ(get(port(), "/api/correlations?sweep_id=0").status, 400);
    EXPECT_EQ(get(port(), "/api/correlations?sweep=1").status, 400);
    EXPECT_EQ(get(port(), "/api/correlations/999").status, 404);
}

TEST_F(SweepsApi, IdenticalSweepIsAnsweredFromTheCache) {
    const json first = finished(submit(sweepRequest()));
    ASSERT_EQ(first["status"], "ok");
    ASSERT_EQ(control_->runs, 12);

    const std::int64_t secondId = submit(sweepRequest());
    const json second = finished(secondId);
    EXPECT_EQ(second["status"], "ok");
    EXPECT_EQ(control_->runs, 12);
    EXPECT_EQ(get(port(), "/api/runs?limit=0").json()["total"], 12);
    ASSERT_EQ(second["runs"].size(), first["runs"].size());
    for (std::size_t index = 0; index < first["runs"].size(); ++index)
        EXPECT_EQ(second["runs"][index]["run_id"], first["runs"][index]["run_id"]);
    // Fitted again from the same runs, under the second sweep's id.
    const json& peak = correlationNamed(second["correlations"], "peak_friction");
    EXPECT_EQ(peak["sweep_id"], secondId);
    EXPECT_EQ(peak["parameters"],
              correlationNamed(first["correlations"], "peak_friction")["parameters"]);

    const json listing = get(port(), "/api/sweeps").json();
    EXPECT_EQ(listing["total"], 2);
    ASSERT_EQ(listing["items"].size(), 2u);
    EXPECT_EQ(listing["items"][0]["id"], secondId);
    EXPECT_FALSE(listing["items"][0].contains("runs"));
    EXPECT_EQ(listing["items"][0]["progress"]["ok"], 12);
    const json older = get(port(), "/api/sweeps?limit=1&offset=1").json();
    ASSERT_EQ(older["items"].size(), 1u);
    EXPECT_EQ(older["items"][0]["id"], first["id"]);
    EXPECT_EQ(older["limit"], 1);
    EXPECT_EQ(older["offset"], 1);
}

TEST_F(SweepsApi, BadSweepsAreRefusedNamingTheFieldAndStoreNothing) {
    const std::vector<std::string> before = databaseSnapshot(database());
    json noDesign = sweepRequest();
    noDesign.erase("design");
    expectRefused(noDesign, "/design");
    json unknownKind = sweepRequest();
    unknownKind["design"]["kind"] = "sobol";
    expectRefused(unknownKind, "/design/kind");
    json unknownField = sweepRequest();
    unknownField["colour"] = "red";
    expectRefused(unknownField, "/colour");
    json notShear = sweepRequest();
    notShear["test"] = "oedometer";
    expectRefused(notShear, "/test");
    json notAList = sweepRequest();
    notAList["design"]["friction_deg"] = "steep";
    expectRefused(notAList, "/design/friction_deg");

    EXPECT_EQ(postJson(port(), "/api/sweeps", "[1, 2]").status, 400);
    EXPECT_EQ(postJson(port(), "/api/sweeps", "{\"design\":").status, 400);
    EXPECT_EQ(sendRaw(port(), buildRequest("POST", "/api/sweeps", sweepRequest().dump(),
                                           {"Content-Type: text/plain"}))
                  .status,
              415);
    EXPECT_EQ(databaseSnapshot(database()), before);
    EXPECT_EQ(control_->runs, 0);
}

TEST_F(SweepsApi, StudiesNeedTheTokenAndKeepTheBodyLimit) {
    ServerOptions options = testServerOptions(directory_.path());
    options.token = "s3cret";
    options.maxBodyBytes = 4096;
    start(options);
    const std::string bearer = "Authorization: Bearer s3cret";
    EXPECT_EQ(postJson(port(), "/api/sweeps", sweepRequest().dump()).status, 401);
    EXPECT_EQ(postJson(port(), "/api/calibrations", calibrationRequest().dump()).status, 401);
    EXPECT_EQ(deleteRequest(port(), "/api/calibrations/1").status, 401);
    json large = sweepRequest();
    large["design"]["friction_deg"] = std::vector<double>(1000, 30.0);
    EXPECT_EQ(postJson(port(), "/api/sweeps", large.dump(), {bearer}).status, 413);
    EXPECT_EQ(get(port(), "/api/sweeps").json()["total"], 0);

    const Reply sweep = postJson(port(), "/api/sweeps", sweepRequest().dump(), {bearer});
    EXPECT_EQ(sweep.status, 202) << sweep.body;
    const Reply calibration =
        postJson(port(), "/api/calibrations", calibrationRequest().dump(), {bearer});
    ASSERT_EQ(calibration.status, 202) << calibration.body;
    // Reads stay open.
    EXPECT_EQ(get(port(), "/api/calibrations/" + calibration.json()["id"].dump()).status, 200);
    EXPECT_EQ(get(port(), "/api/sweeps/" + sweep.json()["id"].dump()).status, 200);
}

TEST_F(SweepsApi, UnknownSweepsAndMethodsAreRefused) {
    EXPECT_EQ(get(port(), "/api/sweeps/999").status, 404);
    EXPECT_EQ(get(port(), "/api/sweeps/abc").status, 404);
    EXPECT_EQ(get(port(), "/api/sweeps/0").status, 404);
    const Reply deleted = deleteRequest(port(), "/api/sweeps/1");
    EXPECT_EQ(deleted.status, 405);
    EXPECT_EQ(deleted.header("allow"), "GET, HEAD");
    const Reply put = sendRaw(
        port(), buildRequest("PUT", "/api/correlations", "{}", {"Content-Type: application/json"}));
    EXPECT_EQ(put.status, 405);
    EXPECT_EQ(put.header("allow"), "GET, HEAD");
    EXPECT_EQ(get(port(), "/api/sweeps?status=ok").status, 400);
    EXPECT_EQ(get(port(), "/api/sweeps?limit=501").status, 400);
}

TEST_F(SweepsApi, SweepIsRefusedWhileTheQueueIsFull) {
    startWithQueueLimit(1);
    control_->runMilliseconds = 10000;
    submit(sweepRequest());
    json other = sweepRequest();
    other["confining_kPa"] = {300};
    expectQueueFull(other, 1);
}

TEST_F(SweepsApi, SweepInterruptedByAStopFinishesAfterTheRestart) {
    control_->runMilliseconds = 100;
    const std::int64_t id = submit(sweepRequest());
    waitForRunCount(port(), "ok", 2);
    server_.reset();

    // The stop left the sweep unfinished and its runs to run, not cancelled.
    EXPECT_EQ(queryRows(database(), "SELECT status FROM sweeps WHERE id = " + std::to_string(id)),
              std::vector<std::string>{"running"});
    EXPECT_EQ(queryRows(database(), "SELECT COUNT(*) FROM runs WHERE status = 'cancelled'"),
              std::vector<std::string>{"0"});
    const int runsBefore = control_->runs;
    EXPECT_LT(runsBefore, 12);

    control_->runMilliseconds = 0;
    start();
    const json sweep = finished(id);
    EXPECT_EQ(sweep["status"], "ok");
    EXPECT_EQ(sweep["progress"]["ok"], 12);
    EXPECT_FALSE(sweep["correlations"].empty());
}

/// The schema the served components declare at `pointer` under the component `root`, through
/// the $refs on the way; null where there is none.
json declaredAt(const json& schemas, const std::string& root, const std::string& pointer) {
    json schema = schemas.value(root, json());
    for (std::size_t from = 1; from < pointer.size() && schema.is_object();) {
        const auto slash = std::min(pointer.find('/', from), pointer.size());
        schema = schema["properties"].value(pointer.substr(from, slash - from), json());
        while (schema.is_object() && schema.contains("$ref")) {
            const std::string ref = schema["$ref"];
            schema = schemas.value(ref.substr(ref.rfind('/') + 1), json());
        }
        from = slash + 1;
    }
    return schema;
}

/// Every field of `table` in `variant` that `given` leaves out is stored with the served
/// default; one without a default is not filled in. Returns how many were compared.
int expectServedDefaults(const json& given, const json& stored, const json& schemas,
                         const contract::detail::SpecTable& table,
                         const contract::detail::Variant& variant, const std::string& root) {
    int checked = 0;
    for (const auto& row : table.rows) {
        using contract::detail::FieldType;
        if (row.type == FieldType::object || row.type == FieldType::embedded ||
            !row.where.covers(variant))
            continue;
        const json::json_pointer at(row.pointer);
        if (given.contains(at)) continue;
        const json declared = declaredAt(schemas, root, row.pointer);
        if (!declared.contains("default")) {
            EXPECT_FALSE(stored.contains(at)) << row.pointer << " has no default but was stored";
            continue;
        }
        EXPECT_EQ(stored.at(at), declared["default"]) << table.at + row.pointer;
        ++checked;
    }
    return checked;
}

TEST_F(SweepsApi, AFieldLeftOutIsStoredWithTheSchemasDefault) {
    const json schemas = get(port(), "/api/openapi.json").json()["components"]["schemas"];
    const auto& request = contract::detail::sweepRequestTable();
    const auto& design = contract::detail::sweepDesignTable();
    for (const std::string kind : {"grid", "lhs"}) {
        // A grid left to its defaults is one run; a hypercube is its default number of points.
        const json given = {{"design", {{"kind", kind}}}};
        const std::int64_t id = submit(given);
        const json stored = finished(id)["spec"];
        const int labFields = expectServedDefaults(
            given, stored, schemas, request, request.variants.front(), "SweepRequest.biaxial");
        EXPECT_GT(labFields, 30) << kind;
        const int designFields =
            expectServedDefaults(given["design"], stored["design"], schemas, design, {kind, ""},
                                 "SweepRequest.design." + kind);
        EXPECT_EQ(designFields, kind == "grid" ? 5 : 7) << stored["design"];
    }
}

// The table's design defaults are the lab spec's; a request that sets the material or the
// sample's seed moves them, as the server has always done.
TEST(SweepRequest, ADesignParameterLeftOutIsTheMaterialsValue) {
    for (const std::string kind : {"grid", "lhs"}) {
        const auto plan = calibration::readSweepSpec({{"material", {{"friction_deg", 25}}},
                                                      {"sample", {{"seed", 3}}},
                                                      {"design", {{"kind", kind}}}});
        const json& design = plan.canonical["design"];
        EXPECT_EQ(design["friction_deg"], kind == "grid" ? json({25.0}) : json({25.0, 25.0}));
        EXPECT_EQ(design["E_MPa"], kind == "grid" ? json({800.0}) : json({800.0, 800.0}));
        EXPECT_EQ(design["seeds"], json({3.0}));
    }
}

}  // namespace
}  // namespace graincal::service::testing
