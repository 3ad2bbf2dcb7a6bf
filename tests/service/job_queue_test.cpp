// The job queue: how runs end (ok, failed, thrown), progress reaching the store, the queue
// limit, parallel workers, and what stopping does to runs still going.

#include <gtest/gtest.h>

#include <thread>

#include "server_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

std::int64_t submit(int port, const json& spec) {
    const Reply reply = postJson(port, "/api/runs", spec.dump());
    EXPECT_EQ(reply.status, 202) << reply.body;
    return reply.json().value("id", std::int64_t{0});
}

// Each test's server runs on a fresh temporary database, with options the test may change
// before it starts the server, and can hold runs in the running state.
class JobQueue : public ::testing::Test {
  protected:
    TemporaryDirectory directory_;
    const RunHold hold_{directory_.path()};
    ServerOptions options_ = testServerOptions(directory_.path());
};

std::string statusInDatabase(const std::filesystem::path& database, std::int64_t runId) {
    return queryRows(database, "SELECT status || '/' || attempts FROM runs WHERE id = " +
                                   std::to_string(runId))
        .at(0);
}

TEST_F(JobQueue, ThrowingLaboratoryIsAFailedRunWithTheExceptionText) {
    ServerUnderTest server(options_);
    const std::int64_t id = submit(server.port(), {{"test", "triaxial"}, {"outcome", "throw"}});
    const json run = waitForRunStatus(server.port(), id, {"failed"});
    EXPECT_NE(run["reason"].get<std::string>().find("the test lab was told to throw"),
              std::string::npos)
        << run["reason"];
    EXPECT_EQ(run["result"], nullptr);
    EXPECT_EQ(get(server.port(), "/api/health").status, 200);
    waitForRunStatus(server.port(), submit(server.port(), {{"test", "triaxial"}}), {"ok"});
}

TEST_F(JobQueue, FailedRunKeepsTheReasonAndWhatItReached) {
    ServerUnderTest server(options_);
    const json spec = {{"test", "oedometer"}, {"outcome", "fail"}, {"steps", 4}};
    const std::int64_t id = submit(server.port(), spec);
    const json run = waitForRunStatus(server.port(), id, {"failed"});
    EXPECT_EQ(run["reason"], "the test lab was told to fail");
    EXPECT_EQ(run["result"]["steps_done"], 4);

    // A failure is not a cached answer: asking again runs again.
    const std::int64_t again = submit(server.port(), spec);
    EXPECT_NE(again, id);
    waitForRunStatus(server.port(), again, {"failed"});
    EXPECT_EQ(server.calls().runs, 2);
}

TEST_F(JobQueue, ProgressReachesTheStoreWhileTheRunGoes) {
    ServerUnderTest server(options_);
    // Held before its second step: the store sees 50 % and the run stays running.
    const std::int64_t id = submit(
        server.port(), {{"test", "triaxial"}, {"steps", 2}, {"hold_until_file", hold_.path()}});
    json run;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < deadline) {
        run = get(server.port(), "/api/runs/" + std::to_string(id)).json();
        if (run["progress_percent"].get<double>() > 0) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_EQ(run["status"], "running");
    EXPECT_EQ(run["progress_percent"].get<double>(), 50.0);
    EXPECT_TRUE(run["phase"].get<std::string>().starts_with("step ")) << run["phase"];
    EXPECT_TRUE(run["started_at"].is_string());
    deleteRequest(server.port(), "/api/runs/" + std::to_string(id));
}

TEST_F(JobQueue, RunsShareAPackingThroughTheStore) {
    ServerUnderTest server(options_);
    const json first = waitForRunStatus(
        server.port(), submit(server.port(), {{"test", "triaxial"}, {"packing_key", "dense-a"}}),
        {"ok"});
    const json second = waitForRunStatus(
        server.port(), submit(server.port(), {{"test", "biaxial"}, {"packing_key", "dense-a"}}),
        {"ok"});
    EXPECT_EQ(first["result"]["packing_source"], "generated");
    EXPECT_EQ(second["result"]["packing_source"], "cache");
    EXPECT_EQ(queryRows(server.server().options().databasePath,
                        "SELECT key, engine_version, particle_count FROM packings"),
              std::vector<std::string>{std::string("dense-a|") + kTestEngineVersion + "|1"});
}

TEST_F(JobQueue, FullQueueAnswers429AndStillServesTheCache) {
    options_.queueLimit = 2;
    ServerUnderTest server(options_);
    const json cachedSpec = {{"test", "packing"}};
    waitForRunStatus(server.port(), submit(server.port(), cachedSpec), {"ok"});
    const std::int64_t blocker = submit(
        server.port(), {{"test", "biaxial"}, {"steps", 2}, {"hold_until_file", hold_.path()}});
    waitForRunStatus(server.port(), blocker, {"running"});
    const std::int64_t queued = submit(server.port(), {{"test", "triaxial"}, {"label", "1"}});
    submit(server.port(), {{"test", "triaxial"}, {"label", "2"}});

    // The blocker's progress moves; which runs exist, and in what state, must not.
    const std::string runsSql = "SELECT id, spec_json, status FROM runs ORDER BY id";
    const std::vector<std::string> before = queryRows(options_.databasePath, runsSql);
    const Reply refused =
        postJson(server.port(), "/api/runs", json{{"test", "triaxial"}, {"label", "3"}}.dump());
    EXPECT_EQ(refused.status, 429) << refused.body;
    EXPECT_NE(refused.json()["error"].get<std::string>().find("queue is full"), std::string::npos);
    EXPECT_EQ(postJson(server.port(), "/api/runs", cachedSpec.dump()).status, 200);
    EXPECT_EQ(queryRows(options_.databasePath, runsSql), before);

    // Room again once a queued run is gone.
    EXPECT_EQ(deleteRequest(server.port(), "/api/runs/" + std::to_string(queued)).status, 200);
    submit(server.port(), {{"test", "triaxial"}, {"label", "3"}});
    deleteRequest(server.port(), "/api/runs/" + std::to_string(blocker));
}

TEST_F(JobQueue, WorkersRunSeveralRunsAtOnce) {
    options_.workers = 3;
    ServerUnderTest server(options_);
    std::vector<std::int64_t> ids;
    for (int index = 0; index < 3; ++index) {
        ids.push_back(submit(server.port(), {{"test", "triaxial"},
                                             {"steps", 2},
                                             {"hold_until_file", hold_.path()},
                                             {"label", std::to_string(index)}}));
    }
    for (std::int64_t id : ids)
        waitForRunStatus(server.port(), id, {"running"});
    EXPECT_EQ(get(server.port(), "/api/health").json()["running"], 3);
    for (std::int64_t id : ids)
        deleteRequest(server.port(), "/api/runs/" + std::to_string(id));
    for (std::int64_t id : ids)
        waitForRunStatus(server.port(), id, {"cancelled"});
}

TEST_F(JobQueue, StopLetsARunFinishWithinTheGrace) {
    options_.shutdownGrace = std::chrono::seconds(10);
    ServerUnderTest server(options_);
    const std::int64_t id =
        submit(server.port(), {{"test", "triaxial"}, {"steps", 30}, {"step_ms", 10}});
    waitForRunStatus(server.port(), id, {"running"});
    server.server().stop();
    EXPECT_EQ(statusInDatabase(options_.databasePath, id), "ok/1");
}

TEST_F(JobQueue, RunsOutlivingTheGraceGoBackToTheQueueAndFinishAfterRestart) {
    options_.shutdownGrace = std::chrono::milliseconds(100);
    // Never released: it ends only by being interrupted, so stop() returning at all shows that
    // the drain interrupted it.
    const json longRun = {{"test", "triaxial"}, {"steps", 2}, {"hold_until_file", hold_.path()}};
    std::int64_t interrupted = 0;
    std::int64_t waiting = 0;
    {
        ServerUnderTest server(options_);
        interrupted = submit(server.port(), longRun);
        waiting = submit(server.port(), {{"test", "packing"}});
        waitForRunStatus(server.port(), interrupted, {"running"});
        server.server().stop();
        EXPECT_EQ(statusInDatabase(options_.databasePath, interrupted), "queued/1");
        EXPECT_EQ(statusInDatabase(options_.databasePath, waiting), "queued/0");
    }
    options_.workers = 2;
    ServerUnderTest restarted(options_);
    waitForRunStatus(restarted.port(), waiting, {"ok"});
    EXPECT_EQ(get(restarted.port(), "/api/runs/" + std::to_string(interrupted)).json()["attempts"],
              2);
    deleteRequest(restarted.port(), "/api/runs/" + std::to_string(interrupted));
}

}  // namespace
}  // namespace graincal::service::testing
