// Round trips through /api/runs: submission, the finished run's fields, the cache, the
// deduplication of identical queued specs, cancellation, listing with paging and filters.

#include <gtest/gtest.h>

#include "graincal/store/store.hpp"
#include "server_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

class RunsApi : public ServerApiTest {
  protected:
    // POST /api/runs expecting 202; returns the run's id.
    std::int64_t submit(const json& spec) {
        const Reply reply = postJson(port(), "/api/runs", spec.dump());
        EXPECT_EQ(reply.status, 202) << reply.body;
        return reply.json().value("id", std::int64_t{0});
    }

    // A run that keeps the single worker busy until cancelled.
    std::int64_t occupyWorker() {
        const std::int64_t blocker = submit({{"test", "biaxial"}, {"steps", 2000}, {"step_ms", 5}});
        waitForRunStatus(port(), blocker, {"running"});
        return blocker;
    }
};

TEST_F(RunsApi, SubmittedRunFinishesOkWithItsFields) {
    const Reply accepted =
        postJson(port(), "/api/runs", R"({"test": "triaxial", "steps": 3, "label": "dense"})");
    ASSERT_EQ(accepted.status, 202) << accepted.body;
    const std::int64_t id = accepted.json()["id"];
    EXPECT_EQ(accepted.json()["deduplicated"], false);
    EXPECT_EQ(accepted.header("location"), "/api/runs/" + std::to_string(id));

    const json run = waitForRunStatus(port(), id, {"ok"});
    EXPECT_EQ(run["id"], id);
    EXPECT_EQ(run["kind"], "triaxial");
    EXPECT_EQ(run["progress_percent"], 100.0);
    EXPECT_EQ(run["attempts"], 1);
    EXPECT_EQ(run["engine_version"], kTestEngineVersion);
    EXPECT_EQ(run["interpretation_version"], kTestInterpretationVersion);
    EXPECT_EQ(run["stale"], false);
    EXPECT_EQ(run["reason"], nullptr);
    EXPECT_EQ(run["spec"], json::parse(R"({"label": "dense", "outcome": "ok", "packing_key": "",
                                          "step_ms": 1, "steps": 3, "test": "triaxial"})"));
    EXPECT_EQ(run["result"]["status"], "ok");
    EXPECT_EQ(run["result"]["label"], "dense");
    EXPECT_GT(run["wall_seconds"].get<double>(), 0.0);
    for (const char* time : {"created_at", "started_at", "finished_at"}) {
        ASSERT_TRUE(run[time].is_string()) << time;
        EXPECT_EQ(run[time].get<std::string>().size(), 24u) << run[time];
        EXPECT_TRUE(run[time].get<std::string>().ends_with("Z")) << run[time];
    }
    EXPECT_LE(run["created_at"].get<std::string>(), run["finished_at"].get<std::string>());
}

TEST_F(RunsApi, SecondSubmissionOfTheSameSpecComesFromTheCache) {
    const std::int64_t id = submit({{"test", "oedometer"}, {"steps", 2}});
    const json finished = waitForRunStatus(port(), id, {"ok"});

    // The same test written differently: defaults spelled out, keys in another order.
    const Reply cached = postJson(
        port(), "/api/runs",
        R"({"steps": 2, "outcome": "ok", "label": "", "step_ms": 1, "test": "oedometer"})");
    ASSERT_EQ(cached.status, 200) << cached.body;
    EXPECT_EQ(cached.json()["id"], id);
    EXPECT_EQ(cached.json()["result"], finished["result"]);
    EXPECT_EQ(server_.calls().runs, 1);
}

// A packing file may change under the same path: its runs are run again, never answered from
// the cache or joined to another run of that path.
TEST_F(RunsApi, ARunThatReadsAPackingFileIsRunAgainNotServedFromTheCache) {
    const json spec = {{"test", "packing"}, {"steps", 2}, {"sample", {{"packing_file", "g.txt"}}}};
    const std::int64_t first = submit(spec);
    waitForRunStatus(port(), first, {"ok"});
    const Reply again = postJson(port(), "/api/runs", spec.dump());
    ASSERT_EQ(again.status, 202) << again.body;
    EXPECT_NE(again.json()["id"], first);
    EXPECT_EQ(again.json()["deduplicated"], false);
    waitForRunStatus(port(), again.json()["id"].get<std::int64_t>(), {"ok"});
    EXPECT_EQ(server_.calls().runs, 2);
}

TEST_F(RunsApi, IdenticalQueuedSpecJoinsTheQueuedRun) {
    const std::int64_t blocker = occupyWorker();
    const json spec = {{"test", "packing"}, {"label", "join me"}};
    const std::int64_t first = submit(spec);
    const Reply second = postJson(port(), "/api/runs", spec.dump());
    ASSERT_EQ(second.status, 202) << second.body;
    EXPECT_EQ(second.json()["id"], first);
    EXPECT_EQ(second.json()["status"], "queued");
    EXPECT_EQ(second.json()["deduplicated"], true);
    EXPECT_EQ(get(port(), "/api/runs").json()["total"], 2);

    ASSERT_EQ(deleteRequest(port(), "/api/runs/" + std::to_string(blocker)).status, 202);
    waitForRunStatus(port(), first, {"ok"});
    EXPECT_EQ(server_.calls().runs, 2);
}

TEST_F(RunsApi, CancellingAQueuedRunEndsItWithoutRunning) {
    const std::int64_t blocker = occupyWorker();
    const std::int64_t queued = submit({{"test", "triaxial"}, {"label", "never"}});

    const Reply cancelled = deleteRequest(port(), "/api/runs/" + std::to_string(queued));
    ASSERT_EQ(cancelled.status, 200) << cancelled.body;
    EXPECT_EQ(cancelled.json()["status"], "cancelled");
    EXPECT_EQ(get(port(), "/api/runs/" + std::to_string(queued)).json()["status"], "cancelled");

    const Reply again = deleteRequest(port(), "/api/runs/" + std::to_string(queued));
    EXPECT_EQ(again.status, 409) << again.body;
    EXPECT_NE(again.json()["error"].get<std::string>().find("cancelled"), std::string::npos);

    ASSERT_EQ(deleteRequest(port(), "/api/runs/" + std::to_string(blocker)).status, 202);
    waitForRunStatus(port(), blocker, {"cancelled"});
    EXPECT_EQ(server_.calls().runs, 1);
}

TEST_F(RunsApi, CancellingARunningRunStopsTheLaboratory) {
    const std::int64_t running = occupyWorker();
    const Reply requested = deleteRequest(port(), "/api/runs/" + std::to_string(running));
    ASSERT_EQ(requested.status, 202) << requested.body;
    EXPECT_EQ(requested.json()["cancel_requested"], true);

    const json run = waitForRunStatus(port(), running, {"cancelled"}, std::chrono::seconds(2));
    EXPECT_EQ(run["reason"], "cancelled on request");
    EXPECT_LT(run["result"]["steps_done"].get<int>(), 2000);
    EXPECT_TRUE(run["finished_at"].is_string());
    EXPECT_EQ(deleteRequest(port(), "/api/runs/" + std::to_string(running)).status, 409);

    // The worker is free again.
    waitForRunStatus(port(), submit({{"test", "triaxial"}}), {"ok"});
}

TEST_F(RunsApi, ListingPagesNewestFirstAndFiltersWithTotals) {
    std::vector<std::int64_t> ids;
    for (int index = 0; index < 3; ++index)
        ids.push_back(submit({{"test", "triaxial"}, {"label", std::to_string(index)}}));
    for (int index = 0; index < 2; ++index)
        ids.push_back(submit({{"test", "oedometer"}, {"label", std::to_string(index)}}));
    ids.push_back(submit({{"test", "triaxial"}, {"outcome", "fail"}}));
    for (std::int64_t id : ids)
        waitForRunStatus(port(), id, {"ok", "failed"});

    const json firstPage = get(port(), "/api/runs?limit=2").json();
    EXPECT_EQ(firstPage["total"], 6);
    EXPECT_EQ(firstPage["limit"], 2);
    EXPECT_EQ(firstPage["offset"], 0);
    ASSERT_EQ(firstPage["items"].size(), 2u);
    EXPECT_EQ(firstPage["items"][0]["id"], ids[5]);
    EXPECT_EQ(firstPage["items"][1]["id"], ids[4]);
    EXPECT_FALSE(firstPage["items"][0].contains("result"));
    EXPECT_TRUE(firstPage["items"][0].contains("spec"));

    const json lastPage = get(port(), "/api/runs?limit=2&offset=4").json();
    ASSERT_EQ(lastPage["items"].size(), 2u);
    EXPECT_EQ(lastPage["items"][1]["id"], ids[0]);
    const json beyond = get(port(), "/api/runs?offset=6").json();
    EXPECT_EQ(beyond["items"].size(), 0u);
    EXPECT_EQ(beyond["total"], 6);
    const json countOnly = get(port(), "/api/runs?limit=0").json();
    EXPECT_EQ(countOnly["items"].size(), 0u);
    EXPECT_EQ(countOnly["total"], 6);

    EXPECT_EQ(get(port(), "/api/runs?status=ok").json()["total"], 5);
    EXPECT_EQ(get(port(), "/api/runs?kind=oedometer").json()["total"], 2);
    const json failedTriaxial = get(port(), "/api/runs?status=failed&kind=triaxial").json();
    EXPECT_EQ(failedTriaxial["total"], 1);
    EXPECT_EQ(failedTriaxial["items"][0]["id"], ids[5]);
    EXPECT_EQ(get(port(), "/api/runs?kind=packing").json()["total"], 0);
}

TEST_F(RunsApi, HealthReportsTheDatabaseQueueAndWorkers) {
    const json idle = get(port(), "/api/health").json();
    EXPECT_EQ(idle["status"], "ok");
    EXPECT_EQ(idle["database"], "ok");
    EXPECT_EQ(idle["queue_length"], 0);
    EXPECT_EQ(idle["running"], 0);
    EXPECT_EQ(idle["workers"], 1);
    EXPECT_EQ(idle["engine_version"], kTestEngineVersion);
    EXPECT_EQ(idle["interpretation_version"], kTestInterpretationVersion);

    const std::int64_t blocker = occupyWorker();
    submit({{"test", "triaxial"}, {"label", "a"}});
    submit({{"test", "triaxial"}, {"label", "b"}});
    const json busy = get(port(), "/api/health").json();
    EXPECT_EQ(busy["queue_length"], 2);
    EXPECT_EQ(busy["running"], 1);
    deleteRequest(port(), "/api/runs/" + std::to_string(blocker));
}

TEST_F(RunsApi, OpenApiDocumentDescribesEveryRoute) {
    const Reply reply = get(port(), "/api/openapi.json");
    ASSERT_EQ(reply.status, 200);
    EXPECT_EQ(reply.header("content-type"), "application/json");
    const json document = reply.json();
    ASSERT_TRUE(document.is_object());
    EXPECT_TRUE(document["openapi"].get<std::string>().starts_with("3."));
    const std::map<std::string, std::vector<std::string>> routes = {
        {"/api/runs", {"get", "post"}},
        {"/api/runs/{id}", {"get", "delete"}},
        {"/api/runs/{id}/rerun", {"post"}},
        {"/api/sweeps", {"get", "post"}},
        {"/api/sweeps/{id}", {"get"}},
        {"/api/sweeps/{id}/measurements", {"get"}},
        {"/api/correlations", {"get"}},
        {"/api/correlations/{id}", {"get"}},
        {"/api/calibrations", {"get", "post"}},
        {"/api/calibrations/{id}", {"get", "delete"}},
        {"/api/calibrations/{id}/material", {"get"}},
        {"/api/health", {"get"}},
        {"/api/openapi.json", {"get"}},
        {"/api/schema", {"get"}},
    };
    for (const auto& [path, methods] : routes) {
        ASSERT_TRUE(document["paths"].contains(path)) << path;
        for (const std::string& method : methods)
            EXPECT_TRUE(document["paths"][path].contains(method)) << method << " " << path;
    }
}

// A result of an older engine or interpretation, in the store before the server starts.
std::int64_t storeFinishedRun(const std::filesystem::path& database, const json& spec,
                              const std::string& engineVersion,
                              const std::string& interpretationVersion) {
    const json canonical = scriptedRunBackend().canonicalSpec(spec);
    db::Store store(database);
    const db::RunSubmission submission = store.submitRun(
        {canonical.dump(), engineVersion, canonical["test"], interpretationVersion});
    store.claimNextRun();
    db::RunOutcome outcome;
    outcome.resultJson = R"({"status": "ok", "label": "older"})";
    store.finishRun(submission.run.id, outcome);
    return submission.run.id;
}

TEST(RunsApiVersions, AnOlderInterpretationsResultIsListedAsStaleAndRunAgain) {
    const TemporaryDirectory directory;
    const ServerOptions options = testServerOptions(directory.path());
    const json spec = {{"test", "oedometer"}, {"steps", 2}};
    const std::int64_t older =
        storeFinishedRun(options.databasePath, spec, kTestEngineVersion, "test-interpretation-0");
    ServerUnderTest server(options);

    const Reply again = postJson(server.port(), "/api/runs", spec.dump());
    ASSERT_EQ(again.status, 202) << again.body;
    const std::int64_t fresh = again.json()["id"];
    EXPECT_NE(fresh, older);
    const json current = waitForRunStatus(server.port(), fresh, {"ok"});
    EXPECT_EQ(current["stale"], false);
    EXPECT_EQ(current["interpretation_version"], kTestInterpretationVersion);
    EXPECT_EQ(current["result"]["label"], "");
    EXPECT_EQ(server.calls().runs, 1);

    const json kept = get(server.port(), "/api/runs/" + std::to_string(older)).json();
    EXPECT_EQ(kept["stale"], true);
    EXPECT_EQ(kept["engine_version"], kTestEngineVersion);
    EXPECT_EQ(kept["interpretation_version"], "test-interpretation-0");
    EXPECT_EQ(kept["result"]["label"], "older");
    const json listing = get(server.port(), "/api/runs").json();
    ASSERT_EQ(listing["total"], 2);
    EXPECT_EQ(listing["items"][0]["id"], fresh);
    EXPECT_EQ(listing["items"][0]["stale"], false);
    EXPECT_EQ(listing["items"][1]["id"], older);
    EXPECT_EQ(listing["items"][1]["stale"], true);

    // Now the current result exists, the same spec is served from it.
    const Reply cached = postJson(server.port(), "/api/runs", spec.dump());
    ASSERT_EQ(cached.status, 200) << cached.body;
    EXPECT_EQ(cached.json()["id"], fresh);
}

TEST(RunsApiVersions, ARerunOfAnOlderEnginesRunRunsItsSpecUnderTheCurrentVersions) {
    const TemporaryDirectory directory;
    const ServerOptions options = testServerOptions(directory.path());
    const json spec = {{"test", "triaxial"}, {"steps", 2}, {"label", "dense"}};
    const std::int64_t older =
        storeFinishedRun(options.databasePath, spec, "test-lab-0", kTestInterpretationVersion);
    ServerUnderTest server(options);

    const Reply rerun =
        postJson(server.port(), "/api/runs/" + std::to_string(older) + "/rerun", "{}");
    ASSERT_EQ(rerun.status, 202) << rerun.body;
    const json current = waitForRunStatus(server.port(), rerun.json()["id"], {"ok"});
    EXPECT_NE(current["id"], older);
    EXPECT_EQ(current["spec"],
              get(server.port(), "/api/runs/" + std::to_string(older)).json()["spec"]);
    EXPECT_EQ(current["engine_version"], kTestEngineVersion);
    EXPECT_EQ(current["result"]["label"], "dense");
    // A second request for the rerun is answered by it.
    const Reply again =
        postJson(server.port(), "/api/runs/" + std::to_string(older) + "/rerun", "{}");
    ASSERT_EQ(again.status, 200) << again.body;
    EXPECT_EQ(again.json()["id"], current["id"]);
    EXPECT_EQ(postJson(server.port(), "/api/runs/999/rerun", "{}").status, 404);
    EXPECT_EQ(server.calls().runs, 1);
}

}  // namespace
}  // namespace graincal::service::testing
