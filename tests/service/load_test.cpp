// Bounded load on loopback: 50 concurrent clients x 20 requests against cached results while a
// run is going; every request is answered correctly. The latency figures are server_bench's.

#include <gtest/gtest.h>

#include "load_generator.hpp"
#include "server_test_support.hpp"

namespace graincal::service::testing {
namespace {

TEST(Load, FiftyClientsOnCachedResultsWhileARunGoes) {
    TemporaryDirectory directory;
    ServerOptions options = testServerOptions(directory.path());
    options.workers = 2;
    ServerUnderTest server(options);
    const std::string cachedSpec = R"({"test": "triaxial", "label": "cached"})";
    const nlohmann::json accepted = postJson(server.port(), "/api/runs", cachedSpec).json();
    waitForRunStatus(server.port(), accepted["id"], {"ok"});
    const nlohmann::json running =
        postJson(server.port(), "/api/runs", R"({"test": "biaxial", "steps": 2000, "step_ms": 5})")
            .json();
    waitForRunStatus(server.port(), running["id"], {"running"});
    const int callsBefore = server.calls().runs;

    const std::string runPath = "/api/runs/" + accepted["id"].dump();
    const std::vector<std::string> requests = {
        buildRequest("GET", runPath),
        buildRequest("POST", "/api/runs", cachedSpec, {"Content-Type: application/json"}),
        buildRequest("GET", "/api/runs?limit=10"),
        buildRequest("GET", "/api/runs/" + running["id"].dump()),
    };
    const LoadResult load = runLoad(
        server.port(), 50, 20,
        [&](int client, int index) { return requests[(client + index) % requests.size()]; },
        [](int, int) { return 200; });

    EXPECT_EQ(load.latenciesMs.size(), 1000u);
    EXPECT_TRUE(load.errors.empty()) << load.errors.size() << " errors, first: " << load.errors[0];
    EXPECT_EQ(server.calls().runs, callsBefore);
    EXPECT_EQ(get(server.port(), "/api/runs/" + running["id"].dump()).json()["status"], "running");
    EXPECT_EQ(get(server.port(), "/api/health").json()["status"], "ok");
}

}  // namespace
}  // namespace graincal::service::testing
