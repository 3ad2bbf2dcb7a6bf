#pragma once
// A real server with the test laboratory on a loopback port, and a plain HTTP/1.1 client over a
// socket (so hostile requests go out byte for byte, without a client library tidying them): what
// the server's tests and its latency benchmark (bench/server_bench.cpp) share, free of GoogleTest.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "graincal/http/server.hpp"
#include "scripted_run_backend.hpp"

namespace graincal::service::testing {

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

struct RunStatusPoll {
    bool reached = false;  ///< the run's status became one of those asked for in time
    nlohmann::json run;    ///< the last answer of GET /api/runs/{id}
};

/// Polls GET /api/runs/{id} until its status is one of `statuses`, or the timeout.
RunStatusPoll pollRunStatus(int port, std::int64_t runId, const std::set<std::string>& statuses,
                            std::chrono::milliseconds timeout = std::chrono::seconds(10));

}  // namespace graincal::service::testing
