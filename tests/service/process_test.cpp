// The real serve command as a child process (server_test_main: `serve` with the test lab):
// SIGKILL in the middle of runs leaves a sound database whose finished runs are intact and whose
// interrupted runs finish after a restart; SIGTERM drains and exits 0.

#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

#include "server_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

class ServeProcess {
  public:
    explicit ServeProcess(const std::vector<std::string>& options) {
        std::vector<std::string> arguments = {GRAINCAL_SERVER_TEST_MAIN, "serve"};
        arguments.insert(arguments.end(), options.begin(), options.end());
        std::vector<char*> argv = argumentVector(arguments);
        int output[2];
        if (pipe(output) != 0) throw std::runtime_error("pipe failed");
        pid_ = fork();
        if (pid_ == 0) {
            dup2(output[1], STDOUT_FILENO);
            close(output[0]);
            close(output[1]);
            execv(argv[0], argv.data());
            _exit(127);
        }
        close(output[1]);
        output_ = output[0];
    }
    ~ServeProcess() {
        if (pid_ > 0 && !exited_) {
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
        close(output_);
    }
    ServeProcess(const ServeProcess&) = delete;
    ServeProcess& operator=(const ServeProcess&) = delete;

    // The first line on stdout ("graincal serving on http://127.0.0.1:PORT/ ..."), or "" when
    // the process printed none within the timeout.
    std::string firstLine(milliseconds timeout = seconds(10)) {
        std::string line;
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (line.find('\n') == std::string::npos &&
               std::chrono::steady_clock::now() < deadline) {
            pollfd ready{.fd = output_, .events = POLLIN, .revents = 0};
            if (poll(&ready, 1, 50) <= 0) continue;
            char buffer[256];
            const ssize_t received = read(output_, buffer, sizeof buffer);
            if (received <= 0) break;
            line.append(buffer, static_cast<std::size_t>(received));
        }
        return line.substr(0, line.find('\n'));
    }

    int port() {
        const std::string line = firstLine();
        constexpr std::string_view prefix = "graincal serving on http://127.0.0.1:";
        EXPECT_TRUE(line.starts_with(prefix)) << line;
        return line.starts_with(prefix) ? std::atoi(line.c_str() + prefix.size()) : 0;
    }

    void signal(int number) const { kill(pid_, number); }

    // The exit code, 128 + signal when killed, or -1 when it is still running after the timeout.
    int waitForExit(milliseconds timeout) {
        const int code = testing::waitForExit(pid_, timeout);
        exited_ = code >= 0;
        return code;
    }

  private:
    pid_t pid_ = -1;
    int output_ = -1;
    bool exited_ = false;
};

std::vector<std::string> serveOptions(const std::filesystem::path& database, int workers,
                                      std::vector<std::string> more = {}) {
    std::vector<std::string> options = {"--port",          "0",         "--db",
                                        database.string(), "--workers", std::to_string(workers)};
    options.insert(options.end(), more.begin(), more.end());
    return options;
}

std::int64_t submit(int port, const json& spec) {
    const Reply reply = postJson(port, "/api/runs", spec.dump());
    EXPECT_EQ(reply.status, 202) << reply.body;
    return reply.json().value("id", std::int64_t{0});
}

std::vector<std::string> finishedRuns(const std::filesystem::path& database) {
    return queryRows(database,
                     "SELECT id, spec_json, result_json, finished_at FROM runs "
                     "WHERE status = 'ok' ORDER BY id");
}

std::string integrity(const std::filesystem::path& database) {
    return queryRows(database, "PRAGMA integrity_check").at(0);
}

std::string statusOf(const std::filesystem::path& database, std::int64_t runId) {
    return queryRows(database, "SELECT status FROM runs WHERE id = " + std::to_string(runId)).at(0);
}

// Polls until the server no longer accepts connections (it has taken the signal and closed its
// listener), or the timeout, which only bounds a broken server.
bool waitUntilRefused(int port, milliseconds timeout = seconds(10)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        if (get(port, "/api/health").status == 0) return true;
        std::this_thread::sleep_for(milliseconds(5));
    }
    return false;
}

TEST(ServeProcess, PrintsWhereItServes) {
    TemporaryDirectory directory;
    ServeProcess serve(serveOptions(directory.path() / "graincal.sqlite", 1));
    const std::string line = serve.firstLine();
    EXPECT_TRUE(line.starts_with("graincal serving on http://127.0.0.1:")) << line;
    EXPECT_TRUE(line.ends_with("/ (database " + (directory.path() / "graincal.sqlite").string() +
                               ", 1 worker)"))
        << line;
}

TEST(ServeProcess, RefusesToServeBeyondLoopbackWithoutAToken) {
    TemporaryDirectory directory;
    ServeProcess serve(
        serveOptions(directory.path() / "graincal.sqlite", 1, {"--host", "0.0.0.0"}));
    EXPECT_EQ(serve.waitForExit(seconds(10)), 1);
    EXPECT_EQ(serve.firstLine(milliseconds(100)), "");
}

TEST(ServeProcess, KillDuringARunLeavesASoundDatabaseAndTheRunFinishesAfterRestart) {
    TemporaryDirectory directory;
    const std::filesystem::path database = directory.path() / "graincal.sqlite";
    const RunHold hold(directory.path());
    std::int64_t interrupted = 0;
    std::vector<std::int64_t> waiting;
    std::vector<std::string> finishedBefore;
    {
        ServeProcess serve(serveOptions(database, 1));
        const int port = serve.port();
        for (const char* test : {"packing", "oedometer"})
            waitForRunStatus(port, submit(port, {{"test", test}}), {"ok"});
        interrupted = submit(
            port,
            {{"test", "triaxial"}, {"steps", 3}, {"step_ms", 5}, {"hold_until_file", hold.path()}});
        for (const char* label : {"a", "b"})
            waiting.push_back(submit(port, {{"test", "biaxial"}, {"label", label}}));
        const auto deadline = std::chrono::steady_clock::now() + seconds(10);
        while (get(port, "/api/runs/" + std::to_string(interrupted)).json()["progress_percent"] ==
                   0.0 &&
               std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(milliseconds(10));
        finishedBefore = finishedRuns(database);
        serve.signal(SIGKILL);
        EXPECT_EQ(serve.waitForExit(seconds(5)), 128 + SIGKILL);
    }
    EXPECT_EQ(integrity(database), "ok");
    EXPECT_EQ(finishedBefore.size(), 2u);
    EXPECT_EQ(finishedRuns(database), finishedBefore);
    EXPECT_EQ(
        queryRows(database, "SELECT status FROM runs WHERE id = " + std::to_string(interrupted)),
        std::vector<std::string>{"running"});

    hold.release();
    ServeProcess restarted(serveOptions(database, 2));
    const int port = restarted.port();
    const json run = waitForRunStatus(port, interrupted, {"ok"});
    EXPECT_EQ(run["attempts"], 2);
    for (std::int64_t id : waiting)
        waitForRunStatus(port, id, {"ok"});
    const std::vector<std::string> finishedAfter = finishedRuns(database);
    ASSERT_EQ(finishedAfter.size(), 5u);
    EXPECT_TRUE(std::equal(finishedBefore.begin(), finishedBefore.end(), finishedAfter.begin()));
    EXPECT_EQ(integrity(database), "ok");
}

TEST(ServeProcess, KillDuringAStreamOfRunsLosesNoFinishedRun) {
    TemporaryDirectory directory;
    const std::filesystem::path database = directory.path() / "graincal.sqlite";
    const RunHold hold(directory.path());
    std::vector<std::int64_t> ids;
    std::vector<std::string> finishedBefore;
    {
        ServeProcess serve(serveOptions(database, 2));
        const int port = serve.port();
        for (int index = 0; index < 40; ++index) {
            ids.push_back(submit(port, {{"test", "triaxial"},
                                        {"steps", 3},
                                        {"step_ms", 5},
                                        {"label", std::to_string(index)}}));
        }
        // One held run per worker after them: however fast the 40 go, some run is unfinished at
        // the kill.
        for (const char* label : {"held a", "held b"}) {
            ids.push_back(submit(
                port, {{"test", "triaxial"}, {"label", label}, {"hold_until_file", hold.path()}}));
        }
        // Kill once some have finished and others are being written.
        const auto deadline = std::chrono::steady_clock::now() + seconds(60);
        while (get(port, "/api/runs?status=ok&limit=0").json()["total"] < 10 &&
               std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(milliseconds(5));
        serve.signal(SIGKILL);
        EXPECT_EQ(serve.waitForExit(seconds(5)), 128 + SIGKILL);
        finishedBefore = finishedRuns(database);
    }
    EXPECT_EQ(integrity(database), "ok");
    EXPECT_GE(finishedBefore.size(), 10u);
    EXPECT_LT(finishedBefore.size(), ids.size());
    for (const std::string& row : finishedBefore)
        EXPECT_EQ(row.find("|NULL|"), std::string::npos) << row;

    hold.release();
    ServeProcess restarted(serveOptions(database, 2));
    const int port = restarted.port();
    for (std::int64_t id : ids)
        waitForRunStatus(port, id, {"ok"});
    const std::vector<std::string> finishedAfter = finishedRuns(database);
    EXPECT_TRUE(std::includes(finishedAfter.begin(), finishedAfter.end(), finishedBefore.begin(),
                              finishedBefore.end()));
}

TEST(ServeProcess, SigtermStopsAcceptingLetsTheRunningRunFinishAndExitsZero) {
    TemporaryDirectory directory;
    const std::filesystem::path database = directory.path() / "graincal.sqlite";
    const RunHold hold(directory.path());
    ServeProcess serve(serveOptions(database, 1));
    const int port = serve.port();
    const std::int64_t id =
        submit(port, {{"test", "triaxial"}, {"steps", 2}, {"hold_until_file", hold.path()}});
    waitForRunStatus(port, id, {"running"});
    serve.signal(SIGTERM);
    EXPECT_TRUE(waitUntilRefused(port)) << "still accepting while draining";
    // Held, the run cannot have finished: the listener closed while it was still going.
    EXPECT_EQ(statusOf(database, id), "running");
    EXPECT_EQ(serve.waitForExit(milliseconds(300)), -1) << "exited before its run finished";
    hold.release();
    EXPECT_EQ(serve.waitForExit(seconds(10)), 0);
    EXPECT_EQ(queryRows(database, "SELECT status FROM runs WHERE id = " + std::to_string(id)),
              std::vector<std::string>{"ok"});
    EXPECT_EQ(integrity(database), "ok");
}

TEST(ServeProcess, SecondSignalExitsAtOnceAndTheRunIsRequeuedAtTheNextStart) {
    TemporaryDirectory directory;
    const std::filesystem::path database = directory.path() / "graincal.sqlite";
    const RunHold hold(directory.path());
    std::int64_t id = 0;
    {
        ServeProcess serve(serveOptions(database, 1));
        const int port = serve.port();
        id = submit(port, {{"test", "triaxial"}, {"steps", 2}, {"hold_until_file", hold.path()}});
        waitForRunStatus(port, id, {"running"});
        serve.signal(SIGINT);
        // Two pending SIGINTs would be one: the second goes once the first has been taken.
        EXPECT_TRUE(waitUntilRefused(port));
        serve.signal(SIGINT);
        EXPECT_EQ(serve.waitForExit(seconds(5)), 1);
    }
    EXPECT_EQ(integrity(database), "ok");
    ServeProcess restarted(serveOptions(database, 1));
    const int port = restarted.port();
    const json run = waitForRunStatus(port, id, {"running"});
    EXPECT_EQ(run["attempts"], 2);
}

TEST(ServeProcess, SigtermAfterTheGraceRequeuesTheRunAndExitsZero) {
    TemporaryDirectory directory;
    const std::filesystem::path database = directory.path() / "graincal.sqlite";
    const RunHold hold(directory.path());
    ServeProcess serve(serveOptions(database, 1, {"--grace-seconds", "0.2"}));
    const int port = serve.port();
    const std::int64_t id =
        submit(port, {{"test", "triaxial"}, {"steps", 2}, {"hold_until_file", hold.path()}});
    waitForRunStatus(port, id, {"running"});
    serve.signal(SIGTERM);
    EXPECT_EQ(serve.waitForExit(seconds(5)), 0);
    EXPECT_EQ(
        queryRows(database, "SELECT status, attempts FROM runs WHERE id = " + std::to_string(id)),
        std::vector<std::string>{"queued|1"});
}

}  // namespace
}  // namespace graincal::service::testing
