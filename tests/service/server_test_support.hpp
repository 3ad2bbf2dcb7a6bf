#pragma once
// What the server's tests share: the loopback server and its client (loopback_server.hpp), runs
// held in the running state, a web root with traps in it, waiting for a run's status as a test
// expectation, and direct SQLite access to compare the database before and after.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/types.h>
#include <nlohmann/json.hpp>

#include "loopback_server.hpp"

namespace graincal::service::testing {

/// execv's argument vector over `arguments` (which must outlive it), null-terminated; built
/// before fork, since the child of a threaded process should not allocate.
std::vector<char*> argumentVector(std::vector<std::string>& arguments);

/// The exit code of child `pid`, 128 + signal when killed, or -1 when it is still running after
/// the timeout.
int waitForExit(pid_t pid, std::chrono::milliseconds timeout);

/// The file that test runs given {"hold_until_file": path()} wait for before their last step:
/// they stay running until release() creates it, whichever process runs them.
class RunHold {
  public:
    explicit RunHold(const std::filesystem::path& directory) : path_(directory / "release") {}
    std::string path() const { return path_.string(); }
    void release() const;

  private:
    std::filesystem::path path_;
};

/// A web root in directory/web: index.html, app.js, style.css, logo.svg, sub/index.html, a
/// hidden .secret, and two symlinks leading outside it (escape.txt to a file, outside/ to a
/// directory) next to directory/outside.txt, which must never be served.
std::filesystem::path makeWebRoot(const std::filesystem::path& directory);

/// Polls GET /api/runs/{id} until its status is one of `statuses`; fails the test (and
/// returns the last answer) after the timeout.
nlohmann::json waitForRunStatus(int port, std::int64_t runId, const std::set<std::string>& statuses,
                                std::chrono::milliseconds timeout = std::chrono::seconds(10));

/// A fixture with a ServerUnderTest (the test laboratory) on a fresh temporary database,
/// started before the test.
class ServerApiTest : public ::testing::Test {
  protected:
    ServerApiTest() : server_(testServerOptions(directory_.path())) {}
    int port() const { return server_.port(); }

    TemporaryDirectory directory_;
    ServerUnderTest server_;
};

/// Every row of a query on a connection of its own, columns joined by '|'.
std::vector<std::string> queryRows(const std::filesystem::path& database, const std::string& sql);
/// The schema and every row of runs, curves and studies: equal snapshots mean nothing changed.
std::vector<std::string> databaseSnapshot(const std::filesystem::path& database);

}  // namespace graincal::service::testing
