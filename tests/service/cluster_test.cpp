// The commands under mpirun (-np 3 --oversubscribe, one worker per rank): server_test_main's
// sweep with the synthetic laboratory and serve with the test laboratory, as graincal runs them.
// A sweep on three ranks stores what one process stores, and a calibration gives the answer one
// process gives; a rank killed or hung in the middle of
// a run loses only that run, which another rank runs; a job killed whole resumes with the same
// command, keeping what finished and running nothing twice; serve answers the API and its runs
// execute on the ranks. Each run writes "RANK PID SPEC-HASH" to a log as it starts, which is how
// the tests see where runs went.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "server_test_support.hpp"
#include "study_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

// A command in a process group of its own (so the whole job can be killed at once), its stdout
// and stderr in a file.
class Job {
  public:
    Job(std::vector<std::string> arguments, const std::map<std::string, std::string>& environment,
        const std::filesystem::path& output) {
        std::vector<char*> argv = argumentVector(arguments);
        pid_ = fork();
        if (pid_ == 0) {
            setpgid(0, 0);
            const int file = open(output.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
            dup2(file, STDOUT_FILENO);
            dup2(file, STDERR_FILENO);
            close(file);
            for (const auto& [name, value] : environment)
                setenv(name.c_str(), value.c_str(), 1);
            execv(argv[0], argv.data());
            _exit(127);
        }
        setpgid(pid_, pid_);
    }
    ~Job() {
        if (!exited_) killAll();
    }
    Job(const Job&) = delete;
    Job& operator=(const Job&) = delete;

    // The exit code, 128 + signal when killed, or -1 when still running after the timeout.
    int wait(milliseconds timeout) {
        const int code = waitForExit(pid_, timeout);
        exited_ = code >= 0;
        return code;
    }

    void signal(int number) const { kill(pid_, number); }

    void killAll() {
        kill(-pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
        exited_ = true;
    }

  private:
    pid_t pid_ = -1;
    bool exited_ = false;
};

struct LoggedRun {
    int rank = 0;
    pid_t pid = 0;
    std::string spec;  // a hash of the canonical spec
};

std::vector<LoggedRun> readRunLog(const std::filesystem::path& log) {
    std::vector<LoggedRun> runs;
    std::ifstream file(log);
    LoggedRun run;
    while (file >> run.rank >> run.pid >> run.spec)
        runs.push_back(run);
    return runs;
}

// Polls the log until `accept` holds for it; the timeout only bounds a broken job.
std::vector<LoggedRun> waitForLog(const std::filesystem::path& log,
                                  const std::function<bool(const std::vector<LoggedRun>&)>& accept,
                                  milliseconds timeout = seconds(60)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::vector<LoggedRun> runs = readRunLog(log);
    while (!accept(runs) && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(milliseconds(5));
        runs = readRunLog(log);
    }
    return runs;
}

std::string fileText(const std::filesystem::path& path) {
    std::ifstream file(path);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

// The port serve announced in its output ("graincal serving on http://127.0.0.1:PORT/ ..."), or 0
// when it announced none within 30 s.
int servingPort(const std::filesystem::path& output) {
    int port = 0;
    const auto deadline = std::chrono::steady_clock::now() + seconds(30);
    constexpr std::string_view prefix = "graincal serving on http://127.0.0.1:";
    while (port == 0 && std::chrono::steady_clock::now() < deadline) {
        const std::string text = fileText(output);
        if (const auto at = text.find(prefix); at != std::string::npos)
            port = std::atoi(text.c_str() + at + prefix.size());
        std::this_thread::sleep_for(milliseconds(10));
    }
    return port;
}

// A triaxial run of two steps labelled `label` that waits for `hold`, with `spec`'s fields too.
json heldRun(const std::string& label, const RunHold& hold, json spec = json::object()) {
    spec["test"] = "triaxial";
    spec["steps"] = 2;
    spec["label"] = label;
    spec["hold_until_file"] = hold.path();
    return spec;
}

// Twelve single-stress biaxial runs of the synthetic laboratory.
const json kSweep = {
    {"test", "biaxial"},
    {"confining_kPa", {100}},
    {"design",
     {{"kind", "grid"}, {"friction_deg", {10, 20, 30, 40}}, {"E_MPa", {800, 3200, 12800}}}}};
constexpr std::size_t kSweepRuns = 12;

// The rank's run, lost with it, must have run again elsewhere and been stored once.
void expectLostRunRanAgain(const std::vector<LoggedRun>& runs, pid_t lostPid) {
    std::string lostSpec;
    for (const LoggedRun& run : runs)
        if (run.pid == lostPid) lostSpec = run.spec;
    int elsewhere = 0;
    for (const LoggedRun& run : runs)
        if (run.spec == lostSpec && run.pid != lostPid) ++elsewhere;
    EXPECT_EQ(elsewhere, 1) << "the lost rank's last run, handed out again once";
}

class ClusterTest : public ::testing::Test {
  protected:
    void SetUp() override {
        request_ = directory_.path() / "sweep.json";
        std::ofstream(request_) << kSweep.dump();
    }

    std::vector<std::string> sweepCommand(const std::filesystem::path& database, int ranks,
                                          std::vector<std::string> mpirunOptions = {}) const {
        std::vector<std::string> command;
        if (ranks > 0) {
            command = {GRAINCAL_MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-np",
                       std::to_string(ranks)};
            command.insert(command.end(), mpirunOptions.begin(), mpirunOptions.end());
        }
        const std::vector<std::string> sweep = {GRAINCAL_SERVER_TEST_MAIN,
                                                "sweep",
                                                request_.string(),
                                                "--db",
                                                database.string(),
                                                "--workers",
                                                "1",
                                                "--rank-silence",
                                                "3",
                                                "--out",
                                                database.string() + ".out.json"};
        command.insert(command.end(), sweep.begin(), sweep.end());
        return command;
    }

    std::map<std::string, std::string> environment(int runMilliseconds) const {
        return {{"GRAINCAL_TEST_RUN_MS", std::to_string(runMilliseconds)},
                {"GRAINCAL_TEST_RUN_LOG", log_.string()}};
    }

    // The sweep in one plain process, as the reference.
    std::filesystem::path referenceSweep() {
        const auto database = directory_.path() / "reference.sqlite";
        Job job(sweepCommand(database, 0), {{"GRAINCAL_TEST_RUN_MS", "0"}},
                directory_.path() / "reference.log");
        EXPECT_EQ(job.wait(seconds(60)), 0) << fileText(directory_.path() / "reference.log");
        return database;
    }

    static std::vector<std::string> storedRuns(const std::filesystem::path& database) {
        return queryRows(database,
                         "SELECT spec_json, status, result_json FROM runs ORDER BY spec_json");
    }
    static std::vector<std::string> storedCorrelations(const std::filesystem::path& database) {
        return queryRows(database,
                         "SELECT name, form, parameters_json, r_squared, valid_range_json "
                         "FROM correlations ORDER BY name");
    }
    static std::vector<std::string> duplicates(const std::filesystem::path& database) {
        return queryRows(database,
                         "SELECT spec_hash, COUNT(*) FROM runs GROUP BY spec_hash "
                         "HAVING COUNT(*) > 1");
    }

    // serve under mpirun on three ranks with one worker each, then `options`; its output in
    // `output`.
    Job serveOnThreeRanks(const std::filesystem::path& database,
                          const std::filesystem::path& output,
                          const std::vector<std::string>& options = {}) const {
        std::vector<std::string> command = {GRAINCAL_MPIEXEC,
                                            "--allow-run-as-root",
                                            "--oversubscribe",
                                            "-np",
                                            "3",
                                            GRAINCAL_SERVER_TEST_MAIN,
                                            "serve",
                                            "--port",
                                            "0",
                                            "--db",
                                            database.string(),
                                            "--workers",
                                            "1"};
        command.insert(command.end(), options.begin(), options.end());
        return Job(command, {{"GRAINCAL_TEST_RUN_LOG", log_.string()}}, output);
    }

    // Once the log shows a run on `rank`: the runs started by then, and the process of that
    // rank's latest.
    std::pair<std::vector<LoggedRun>, pid_t> runOnRank(int rank) const {
        const auto started = waitForLog(log_, [rank](const std::vector<LoggedRun>& runs) {
            return std::ranges::any_of(runs,
                                       [rank](const LoggedRun& run) { return run.rank == rank; });
        });
        pid_t pid = 0;
        for (const LoggedRun& run : started)
            if (run.rank == rank) pid = run.pid;
        return {started, pid};
    }

    // A sweep that lost the rank of `lostPid` on the way, once its job has ended: stored as the
    // reference stored it, each run once, the lost rank's run run again elsewhere.
    void expectStoredDespiteTheLoss(const std::filesystem::path& database,
                                    const std::filesystem::path& reference, pid_t lostPid) const {
        EXPECT_EQ(storedRuns(database), storedRuns(reference))
            << fileText(directory_.path() / "job.log");
        EXPECT_EQ(duplicates(database), std::vector<std::string>{});
        EXPECT_EQ(storedCorrelations(database), storedCorrelations(reference));
        expectLostRunRanAgain(readRunLog(log_), lostPid);
    }

    TemporaryDirectory directory_;
    std::filesystem::path request_;
    std::filesystem::path log_ = directory_.path() / "runs.log";
};

std::set<pid_t> processes(const std::vector<LoggedRun>& runs) {
    std::set<pid_t> pids;
    for (const LoggedRun& run : runs)
        pids.insert(run.pid);
    return pids;
}

TEST_F(ClusterTest, SweepOnThreeRanksStoresWhatOneProcessStores) {
    const auto reference = referenceSweep();
    const auto database = directory_.path() / "ranks.sqlite";
    Job job(sweepCommand(database, 3), environment(50), directory_.path() / "job.log");
    ASSERT_EQ(job.wait(seconds(60)), 0) << fileText(directory_.path() / "job.log");

    EXPECT_EQ(storedRuns(database).size(), kSweepRuns);
    EXPECT_EQ(storedRuns(database), storedRuns(reference));
    EXPECT_FALSE(storedCorrelations(database).empty());
    EXPECT_EQ(storedCorrelations(database), storedCorrelations(reference));
    const auto runs = readRunLog(log_);
    EXPECT_EQ(runs.size(), kSweepRuns);
    std::set<int> ranks;
    for (const LoggedRun& run : runs)
        ranks.insert(run.rank);
    EXPECT_EQ(ranks, (std::set<int>{0, 1, 2})) << "runs went to every rank";
}

TEST_F(ClusterTest, AKilledRankLosesOnlyItsRunAndTheSweepFinishes) {
    const auto reference = referenceSweep();
    const auto database = directory_.path() / "ranks.sqlite";
    Job job(sweepCommand(database, 3, {"--enable-recovery"}), environment(400),
            directory_.path() / "job.log");
    const auto [started, killed] = runOnRank(1);
    ASSERT_NE(killed, 0);
    ASSERT_LT(started.size(), kSweepRuns - 3) << "the kill should come early in the sweep";
    kill(killed, SIGKILL);
    EXPECT_NE(job.wait(seconds(60)), -1) << fileText(directory_.path() / "job.log");

    expectStoredDespiteTheLoss(database, reference, killed);
}

TEST_F(ClusterTest, AHungRankLosesOnlyItsRunAndTheSweepFinishes) {
    const auto reference = referenceSweep();
    const auto database = directory_.path() / "ranks.sqlite";
    Job job(sweepCommand(database, 3), environment(400), directory_.path() / "job.log");
    const auto [started, stopped] = runOnRank(2);
    ASSERT_NE(stopped, 0);
    ASSERT_LT(started.size(), kSweepRuns - 3) << "the stop should come early in the sweep";
    kill(stopped, SIGSTOP);
    // The hung rank never finishes; rank 0 ends the job once the sweep is stored.
    EXPECT_NE(job.wait(seconds(60)), -1) << fileText(directory_.path() / "job.log");
    kill(stopped, SIGKILL);

    expectStoredDespiteTheLoss(database, reference, stopped);
}

TEST_F(ClusterTest, AKilledJobResumesWithTheSameCommandRunningNothingTwice) {
    const auto reference = referenceSweep();
    const auto database = directory_.path() / "ranks.sqlite";
    std::vector<std::string> finishedBefore;
    {
        Job job(sweepCommand(database, 3), environment(300), directory_.path() / "job.log");
        // Killed with runs finished and others going, as a lost node or a wall-time limit would.
        waitForLog(log_, [](const std::vector<LoggedRun>& runs) { return runs.size() >= 6; });
        job.killAll();
        finishedBefore = queryRows(database, "SELECT spec_hash FROM runs WHERE status = 'ok'");
    }
    const std::size_t runsBefore = readRunLog(log_).size();
    ASSERT_LT(finishedBefore.size(), kSweepRuns);

    Job again(sweepCommand(database, 3), environment(0), directory_.path() / "again.log");
    ASSERT_EQ(again.wait(seconds(60)), 0) << fileText(directory_.path() / "again.log");
    EXPECT_EQ(storedRuns(database), storedRuns(reference));
    EXPECT_EQ(duplicates(database), std::vector<std::string>{});
    EXPECT_EQ(storedCorrelations(database), storedCorrelations(reference));
    EXPECT_EQ(queryRows(database, "SELECT COUNT(*), status FROM sweeps"),
              std::vector<std::string>{"1|ok"})
        << "the same sweep taken up again";
    // What had finished was not run again: the second job ran exactly the rest.
    const auto runs = readRunLog(log_);
    EXPECT_EQ(runs.size() - runsBefore, kSweepRuns - finishedBefore.size());
}

// The answer without what depends on the clock: durations, and the explanation, whose sentence
// quotes one ("6 new DEM runs in 0.22 s").
json withoutTimings(json answer) {
    if (answer.is_object()) {
        for (auto item = answer.begin(); item != answer.end();) {
            if (item.key().find("seconds") != std::string::npos || item.key() == "explanation") {
                item = answer.erase(item);
            } else {
                *item = withoutTimings(*item);
                ++item;
            }
        }
    } else if (answer.is_array()) {
        for (json& element : answer)
            element = withoutTimings(element);
    }
    return answer;
}

TEST_F(ClusterTest, CalibrateOnThreeRanksGivesTheAnswerOfOneProcess) {
    const auto request = directory_.path() / "calibration.json";
    std::ofstream(request) << calibrationRequest().dump();
    const auto calibrate = [&](const std::string& name, int ranks) {
        std::vector<std::string> command;
        if (ranks > 0) {
            command = {GRAINCAL_MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-np",
                       std::to_string(ranks)};
        }
        const auto database = directory_.path() / (name + ".sqlite");
        const auto answer = directory_.path() / (name + ".json");
        for (const std::string& argument :
             {std::string(GRAINCAL_SERVER_TEST_MAIN), std::string("calibrate"), request.string(),
              std::string("--db"), database.string(), std::string("--workers"), std::string("1"),
              std::string("--out"), answer.string()})
            command.push_back(argument);
        const auto output = directory_.path() / (name + ".log");
        Job job(command, {{"GRAINCAL_TEST_RUN_MS", "0"}}, output);
        EXPECT_EQ(job.wait(seconds(120)), 0) << fileText(output);
        return json::parse(fileText(answer), nullptr, false);
    };
    const json alone = calibrate("alone", 0);
    const json ranks = calibrate("ranks", 3);
    ASSERT_TRUE(alone.is_object()) << alone;
    EXPECT_EQ(alone.value("status", ""), "converged");
    EXPECT_EQ(ranks.value("runs_used", 0), alone.value("runs_used", -1));
    EXPECT_EQ(withoutTimings(ranks), withoutTimings(alone));
}

TEST_F(ClusterTest, ServeUnderMpirunAnswersTheApiAndRunsOnTheRanks) {
    const auto database = directory_.path() / "serve.sqlite";
    const RunHold hold(directory_.path());
    const auto output = directory_.path() / "serve.log";
    Job job = serveOnThreeRanks(database, output);
    const int port = servingPort(output);
    ASSERT_NE(port, 0) << fileText(output);
    EXPECT_NE(fileText(output).find("1 worker and 2 on 2 other ranks"), std::string::npos)
        << fileText(output);
    EXPECT_EQ(get(port, "/api/health").status, 200);

    // Three held runs on one worker per rank run at once only if every rank has one. They share
    // a packing that one of them made: the two on other ranks read it from rank 0's store.
    const json made = waitForRunStatus(
        port,
        postJson(port, "/api/runs", json{{"test", "packing"}, {"packing_key", "shared"}}.dump())
            .json()["id"]
            .get<std::int64_t>(),
        {"ok"});
    EXPECT_EQ(made["result"]["packing_source"], "generated");
    std::vector<std::int64_t> ids;
    for (const char* label : {"a", "b", "c"}) {
        const Reply reply =
            postJson(port, "/api/runs", heldRun(label, hold, {{"packing_key", "shared"}}).dump());
        ASSERT_EQ(reply.status, 202) << reply.body;
        ids.push_back(reply.json()["id"].get<std::int64_t>());
    }
    for (std::int64_t id : ids)
        waitForRunStatus(port, id, {"running"});
    const auto runs =
        waitForLog(log_, [](const std::vector<LoggedRun>& logged) { return logged.size() >= 4; });
    EXPECT_EQ(processes({runs.begin() + 1, runs.end()}).size(), 3u)
        << "each held run on a process of its own";
    hold.release();
    for (std::int64_t id : ids) {
        const json run = waitForRunStatus(port, id, {"ok"});
        EXPECT_EQ(run["result"]["steps_done"], 2);
        EXPECT_EQ(run["result"]["packing_source"], "cache");
    }
    // The cache answers on rank 0, with no rank asked.
    const Reply cached =
        postJson(port, "/api/runs", heldRun("a", hold, {{"packing_key", "shared"}}).dump());
    EXPECT_EQ(cached.status, 200) << cached.body;
    EXPECT_EQ(readRunLog(log_).size(), 4u);

    job.signal(SIGTERM);
    EXPECT_NE(job.wait(seconds(20)), -1) << fileText(output);
    EXPECT_EQ(queryRows(database, "SELECT COUNT(*) FROM runs WHERE status = 'ok'"),
              std::vector<std::string>{"4"});
}

// Three runs that never end, one on each rank: the wall-time limit stops each where it runs (on
// another rank through a cancel message) and each fails with reason_code timeout, once.
TEST_F(ClusterTest, RunsThatNeverEndFailAtTheirWallTimeLimitOnEveryRank) {
    const auto database = directory_.path() / "timeout.sqlite";
    const RunHold neverReleased(directory_.path());
    const auto output = directory_.path() / "timeout.log";
    Job job = serveOnThreeRanks(database, output, {"--run-timeout", "1"});
    const int port = servingPort(output);
    ASSERT_NE(port, 0) << fileText(output);
    std::vector<std::int64_t> ids;
    for (const char* label : {"a", "b", "c"}) {
        const Reply reply = postJson(port, "/api/runs", heldRun(label, neverReleased).dump());
        ASSERT_EQ(reply.status, 202) << reply.body;
        ids.push_back(reply.json()["id"].get<std::int64_t>());
    }
    for (std::int64_t id : ids) {
        const json run = waitForRunStatus(port, id, {"failed"}, seconds(15));
        EXPECT_EQ(run["result"]["reason_code"], "timeout") << run;
        EXPECT_EQ(run["attempts"], 1);
    }
    const auto runs = readRunLog(log_);
    EXPECT_EQ(runs.size(), 3u) << "each run started once, none again";
    EXPECT_EQ(processes(runs).size(), 3u) << "one on each rank";

    job.signal(SIGTERM);
    EXPECT_NE(job.wait(seconds(20)), -1) << fileText(output);
}

}  // namespace
}  // namespace graincal::service::testing
