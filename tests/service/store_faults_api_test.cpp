// The store's faults as a user of the server meets them: a disk that fills while a run is
// running (the FaultyDisk VFS of tests/store), the write lock held by a second process, a
// damaged file at start, and a run that never ends. Each checks that the server answers, that
// health and the refusals say what is wrong with SQLite's code, that no finished run is lost,
// and that the file is intact once the fault is gone.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <thread>

#include "faulty_disk.hpp"
#include "graincal/jobs/store_refusal.hpp"
#include "graincal/store/store.hpp"
#include "lock_holder.hpp"
#include "server_test_support.hpp"

namespace graincal::service::testing {
namespace {

using db::testing::LockHolder;
using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

// Polls a condition on GET answers until it holds or the timeout passes.
template <class Condition>
json waitFor(int port, const std::string& target, Condition condition,
             milliseconds timeout = seconds(10)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    json last;
    while (std::chrono::steady_clock::now() < deadline) {
        last = get(port, target).json();
        if (condition(last)) return last;
        std::this_thread::sleep_for(milliseconds(20));
    }
    ADD_FAILURE() << target << " never reached the expected state; last: " << last.dump();
    return last;
}

std::string integrity(const std::filesystem::path& database) {
    return queryRows(database, "PRAGMA integrity_check").at(0);
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class StoreFaultsApi : public ::testing::Test {
  protected:
    std::filesystem::path database() const { return directory_.path() / "graincal.sqlite"; }
    json heldRun() const {
        return {{"test", "triaxial"}, {"steps", 2}, {"hold_until_file", hold_.path()}};
    }
    std::int64_t submit(int port, const json& spec) {
        const Reply reply = postJson(port, "/api/runs", spec.dump());
        EXPECT_EQ(reply.status, 202) << reply.body;
        return reply.json().value("id", std::int64_t{0});
    }

    TemporaryDirectory directory_;
    RunHold hold_{directory_.path()};
};

TEST_F(StoreFaultsApi, ADiskThatFillsLosesNoFinishedRunAndSaysSo) {
    db::testing::FaultyDisk disk;
    auto calls = std::make_shared<LabCalls>();
    ServerUnderTest server(testServerOptions(directory_.path()), calls);
    const std::int64_t id = submit(server.port(), heldRun());
    waitForRunStatus(server.port(), id, {"running"});

    disk.fill();
    hold_.release();
    const std::string runPath = "/api/runs/" + std::to_string(id);
    const json kept = waitFor(server.port(), runPath, [](const json& run) {
        return run.value("outcome_recorded", true) == false;
    });
    EXPECT_EQ(kept["status"], "ok");
    EXPECT_EQ(kept["result"]["status"], "ok");
    EXPECT_NE(kept["finished_at"], nullptr);
    EXPECT_GT(disk.refusedWrites(), 0);

    const Reply health = get(server.port(), "/api/health");
    EXPECT_EQ(health.status, 200);
    EXPECT_EQ(health.json()["status"], "degraded");
    EXPECT_EQ(health.json()["unrecorded_runs"], 1);
    EXPECT_EQ(health.json()["database"], "full") << health.body;
    EXPECT_EQ(health.json()["database_code"], SQLITE_FULL);

    const Reply refused =
        postJson(server.port(), "/api/runs", json{{"test", "oedometer"}, {"steps", 1}}.dump());
    EXPECT_EQ(refused.status, 507) << refused.body;
    EXPECT_EQ(refused.json()["reason_code"], "database_full");
    EXPECT_EQ(refused.json()["sqlite_code"], SQLITE_FULL);
    EXPECT_TRUE(refused.json()["error"].is_string());

    // Room again: the idle worker's next look commits the kept outcome, without a restart.
    const auto healed = std::chrono::steady_clock::now();
    disk.heal();
    const json recorded = waitFor(server.port(), runPath, [](const json& run) {
        return run.value("outcome_recorded", false) == true;
    });
    EXPECT_LT(std::chrono::steady_clock::now() - healed, seconds(5));
    EXPECT_EQ(recorded["status"], "ok");
    EXPECT_EQ(recorded["result"], kept["result"]);
    EXPECT_EQ(recorded["finished_at"], kept["finished_at"]);
    EXPECT_EQ(recorded["attempts"], 1);
    EXPECT_EQ(calls->runs, 1);
    EXPECT_EQ(get(server.port(), "/api/health").json()["database"], "ok");
    EXPECT_EQ(submit(server.port(), {{"test", "oedometer"}, {"steps", 1}}) > id, true);
    EXPECT_EQ(integrity(database()), "ok");
}

TEST_F(StoreFaultsApi, AFinishedRunKeptAtStopIsRecordedAtTheNextStartNotRunAgain) {
    std::int64_t id = 0;
    auto calls = std::make_shared<LabCalls>();
    {
        db::testing::FaultyDisk disk;
        ServerUnderTest server(testServerOptions(directory_.path()), calls);
        id = submit(server.port(), heldRun());
        waitForRunStatus(server.port(), id, {"running"});
        disk.fill();
        hold_.release();
        waitFor(server.port(), "/api/runs/" + std::to_string(id),
                [](const json& run) { return run.value("outcome_recorded", true) == false; });
        server.server().stop();
    }
    EXPECT_TRUE(std::filesystem::exists(database().string() + ".unrecorded"));
    ServerUnderTest restarted(testServerOptions(directory_.path()), calls);
    const json run = get(restarted.port(), "/api/runs/" + std::to_string(id)).json();
    EXPECT_EQ(run["status"], "ok");
    EXPECT_EQ(run["outcome_recorded"], true);
    EXPECT_EQ(run["attempts"], 1);
    EXPECT_EQ(run["requeue_reason"], nullptr);
    EXPECT_EQ(calls->runs, 1);
    EXPECT_EQ(integrity(database()), "ok");
}

TEST_F(StoreFaultsApi, ALockHeldBySecondProcessDelaysAPostWithinTheRetries) {
    ServerOptions options = testServerOptions(directory_.path());
    options.storeBusyTimeout = milliseconds(100);
    ServerUnderTest server(options);
    LockHolder holder(database(), 1.5);
    const auto started = std::chrono::steady_clock::now();
    const std::int64_t id = submit(server.port(), {{"test", "triaxial"}, {"steps", 1}});
    EXPECT_GT(std::chrono::steady_clock::now() - started, milliseconds(1000));
    EXPECT_EQ(holder.finish(), 0);
    EXPECT_EQ(waitForRunStatus(server.port(), id, {"ok"})["status"], "ok");
    EXPECT_EQ(integrity(database()), "ok");
}

TEST_F(StoreFaultsApi, ALockHeldPastTheRetriesAnswers503WithRetryAfter) {
    ServerOptions options = testServerOptions(directory_.path());
    options.storeBusyTimeout = milliseconds(50);
    options.storeBusyRetryBudget = milliseconds(200);
    ServerUnderTest server(options);
    {
        LockHolder holder(database(), 2.0);
        const Reply refused =
            postJson(server.port(), "/api/runs", json{{"test", "triaxial"}, {"steps", 1}}.dump());
        EXPECT_EQ(refused.status, 503) << refused.body;
        EXPECT_EQ(refused.json()["reason_code"], "database_busy");
        EXPECT_EQ(refused.json()["sqlite_code"].get<int>() & 0xff, SQLITE_BUSY);
        EXPECT_FALSE(refused.header("retry-after").empty());
        const json health = get(server.port(), "/api/health").json();
        EXPECT_EQ(health["database"], "busy");
        EXPECT_EQ(holder.finish(), 0);
    }
    const std::int64_t id = submit(server.port(), {{"test", "triaxial"}, {"steps", 1}});
    EXPECT_EQ(waitForRunStatus(server.port(), id, {"ok"})["status"], "ok");
    EXPECT_EQ(get(server.port(), "/api/health").json()["database"], "ok");
    EXPECT_EQ(integrity(database()), "ok");
}

TEST_F(StoreFaultsApi, ARunThatNeverEndsFailsAtItsWallTimeLimitAndIsNotRetried) {
    auto calls = std::make_shared<LabCalls>();
    Server server(testServerOptions(directory_.path()),
                  withWallTimeLimit(scriptedRunBackend(calls), milliseconds(300)));
    const int port = server.start();
    const Reply accepted = postJson(port, "/api/runs", heldRun().dump());  // never released
    ASSERT_EQ(accepted.status, 202);
    const std::int64_t id = accepted.json()["id"];
    const json failed = waitForRunStatus(port, id, {"failed"}, seconds(5));
    EXPECT_EQ(failed["result"]["reason_code"], "timeout");
    EXPECT_EQ(failed["result"]["wall_time_limit_s"], 0.3);
    EXPECT_TRUE(failed["reason"].is_string());
    std::this_thread::sleep_for(milliseconds(500));
    const json later = get(port, "/api/runs/" + std::to_string(id)).json();
    EXPECT_EQ(later["status"], "failed");
    EXPECT_EQ(later["attempts"], 1);
    EXPECT_EQ(calls->runs, 1);
    EXPECT_EQ(get(port, "/api/health").status, 200);
    // The worker is free again: the next run goes through.
    const Reply next = postJson(port, "/api/runs", json{{"test", "biaxial"}, {"steps", 1}}.dump());
    EXPECT_EQ(waitForRunStatus(port, next.json()["id"], {"ok"})["status"], "ok");
}

// A store of a few runs, closed, then damaged on disk by `damage`.
template <class Damage>
void damagedStore(const std::filesystem::path& directory, Damage damage) {
    {
        ServerUnderTest server(testServerOptions(directory));
        for (int steps = 1; steps <= 6; ++steps)
            waitForRunStatus(server.port(),
                             postJson(server.port(), "/api/runs",
                                      json{{"test", "triaxial"}, {"steps", steps}}.dump())
                                 .json()["id"],
                             {"ok"});
    }
    damage(directory / "graincal.sqlite");
}

int serveExitCode(const std::filesystem::path& database) {
    // A store that was wrongly accepted would serve forever: the timeout makes that a failure.
    const std::string command = "timeout 20 " + std::string(GRAINCAL_SERVER_TEST_MAIN) +
                                " serve --port 0 --db '" + database.string() + "' > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(StoreFaultsApi, ATruncatedStoreIsRefusedAtStartUntouchedWithItsExitCode) {
    damagedStore(directory_.path(), [](const std::filesystem::path& file) {
        std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
    });
    const std::string before = readFile(database());
    Server server(testServerOptions(directory_.path()), scriptedRunBackend());
    EXPECT_THROW(server.start(), db::StoreError);
    EXPECT_EQ(serveExitCode(database()), kExitStoreDamaged);
    EXPECT_EQ(readFile(database()), before);
}

TEST_F(StoreFaultsApi, ABitFlippedStoreIsRefusedAtStartUntouchedWithItsExitCode) {
    damagedStore(directory_.path(), [](const std::filesystem::path& file) {
        std::fstream bytes(file, std::ios::in | std::ios::out | std::ios::binary);
        const int pageSize = 4096;
        // From page 2's header on (its page type first), so that the b-tree walk meets it.
        for (int offset = pageSize; offset < 2 * pageSize; offset += 97) {
            bytes.seekg(offset);
            const char byte = static_cast<char>(bytes.get());
            bytes.seekp(offset);
            bytes.put(static_cast<char>(byte ^ 0x5a));
        }
    });
    const std::string before = readFile(database());
    EXPECT_EQ(serveExitCode(database()), kExitStoreDamaged);
    EXPECT_EQ(readFile(database()), before);
}

TEST_F(StoreFaultsApi, ANewerSchemaIsRefusedAtStartWithItsOwnExitCode) {
    damagedStore(directory_.path(), [](const std::filesystem::path& file) {
        sqlite3* handle = nullptr;
        ASSERT_EQ(sqlite3_open(file.c_str(), &handle), SQLITE_OK);
        EXPECT_EQ(sqlite3_exec(handle, "PRAGMA user_version = 99", nullptr, nullptr, nullptr),
                  SQLITE_OK);
        sqlite3_close(handle);
    });
    EXPECT_EQ(serveExitCode(database()), kExitStoreNewer);
    EXPECT_EQ(queryRows(database(), "PRAGMA user_version").at(0), "99");
}

}  // namespace
}  // namespace graincal::service::testing
