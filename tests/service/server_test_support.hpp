#pragma once
// What the server's tests share: temporary directories, a real server on a loopback port with
// the test laboratory, a plain HTTP/1.1 client over a socket (so hostile requests go out byte
// for byte, without a client library tidying them), polling for a run's status, and direct
// SQLite access to compare the database before and after.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <sys/types.h>
#include <nlohmann/json.hpp>

#include "graincal/http/server.hpp"
#include "test_laboratory.hpp"

namespace graincal::server::testing {

/// execv's argument vector over `arguments` (which must outlive it), null-terminated; built
/// before fork, since the child of a threaded process should not allocate.
std::vector<char*> argumentVector(std::vector<std::string>& arguments);

/// The exit code of child `pid`, 128 + signal when killed, or -1 when it is still running after
/// the timeout.
int waitForExit(pid_t pid, std::chrono::milliseconds timeout);

class TemporaryDirectory {
  public:
    TemporaryDirectory();
    ~TemporaryDirectory();
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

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

struct Reply {
    int status = 0;                              ///< 0 when no answer came
    std::map<std::string, std::string> headers;  ///< names in lower case
    std::string body;
    nlohmann::json json() const;  ///< the body parsed; discarded when it is not JSON
    std::string header(const std::string& lowerCaseName) const;  ///< "" when absent
};

/// Sends exactly these bytes on a new connection and reads the answer until the server closes.
Reply sendRaw(int port, const std::string& bytes);
/// A request with Host, Connection: close and (with a body) Content-Length added.
std::string buildRequest(const std::string& method, const std::string& target,
                         const std::string& body = "",
                         const std::vector<std::string>& headerLines = {});
Reply get(int port, const std::string& target);
/// POST with Content-Type: application/json.
Reply postJson(int port, const std::string& target, const std::string& body,
               const std::vector<std::string>& headerLines = {});
Reply deleteRequest(int port, const std::string& target,
                    const std::vector<std::string>& headerLines = {});

/// A web root in directory/web: index.html, app.js, style.css, logo.svg, sub/index.html, a
/// hidden .secret, and two symlinks leading outside it (escape.txt to a file, outside/ to a
/// directory) next to directory/outside.txt, which must never be served.
std::filesystem::path makeWebRoot(const std::filesystem::path& directory);

/// Options for a test server: loopback, a free port, the database in directory, one worker,
/// progress written every 20 ms, no shutdown grace (tests end fast).
ServerOptions testServerOptions(const std::filesystem::path& directory);

/// A started Server with the test laboratory.
class ServerUnderTest {
  public:
    explicit ServerUnderTest(ServerOptions options,
                             std::shared_ptr<LabCalls> calls = std::make_shared<LabCalls>());
    int port() const { return port_; }
    Server& server() { return server_; }
    LabCalls& calls() { return *calls_; }

  private:
    std::shared_ptr<LabCalls> calls_;
    Server server_;
    int port_;
};

/// Polls GET /api/runs/{id} until its status is one of `statuses`; fails the test (and
/// returns the last answer) after the timeout.
nlohmann::json waitForRunStatus(int port, std::int64_t runId, const std::set<std::string>& statuses,
                                std::chrono::milliseconds timeout = std::chrono::seconds(10));

/// Every row of a query on a connection of its own, columns joined by '|'.
std::vector<std::string> queryRows(const std::filesystem::path& database, const std::string& sql);
/// The schema and every row of runs, curves and studies: equal snapshots mean nothing changed.
std::vector<std::string> databaseSnapshot(const std::filesystem::path& database);

}  // namespace graincal::server::testing
