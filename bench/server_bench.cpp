// build/bench/server_bench [--clients N] [--requests M] [--http-threads T]: latency of the API
// under concurrent load on loopback, with a run going in the background, as a page polling cached
// results would see it. Prints p50, p99 and the maximum per request kind; the goal is p99 < 50 ms.
// The server runs the test laboratory (tests/service), so the figures are the HTTP layer's and the
// queue's, not the DEM's. Built, never run by the test suite.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

#include "load_generator.hpp"
#include "loopback_server.hpp"

using namespace graincal::service;
using namespace graincal::service::testing;

namespace {

void report(const std::string& name, const LoadResult& load) {
    std::printf(
        "%-28s %6zu requests %8.1f req/s  p50 %6.2f ms  p99 %6.2f ms  max %7.2f ms"
        "  errors %zu\n",
        name.c_str(), load.latenciesMs.size(), load.latenciesMs.size() / load.wallSeconds,
        load.percentileMs(0.5), load.percentileMs(0.99), load.percentileMs(1.0),
        load.errors.size());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"graincal server latency benchmark"};
    int clients = 50;
    int requests = 20;
    app.add_option("--clients", clients, "Concurrent clients")->capture_default_str();
    app.add_option("--requests", requests, "Requests per client")->capture_default_str();
    int httpThreads = 0;
    app.add_option("--http-threads", httpThreads,
                   "Connections the server serves at once (0: the server's default)")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    TemporaryDirectory directory;
    ServerOptions options = testServerOptions(directory.path());
    options.workers = 2;
    options.httpThreads = httpThreads;
    ServerUnderTest server(options);
    const std::string cachedSpec = R"({"test": "triaxial", "label": "cached"})";
    const nlohmann::json cached = postJson(server.port(), "/api/runs", cachedSpec).json();
    if (!pollRunStatus(server.port(), cached["id"], {"ok"}).reached) {
        std::fprintf(stderr, "the cached run did not finish\n");
        return 1;
    }
    for (int index = 0; index < 200; ++index) {
        postJson(server.port(), "/api/runs",
                 nlohmann::json{{"test", "oedometer"},
                                {"steps", 1},
                                {"step_ms", 0},
                                {"label", std::to_string(index)}}
                     .dump());
    }
    const nlohmann::json running = postJson(server.port(), "/api/runs",
                                            R"({"test": "biaxial", "steps": 10000, "step_ms": 50})")
                                       .json();
    if (!pollRunStatus(server.port(), running["id"], {"running"}, std::chrono::seconds(30))
             .reached) {
        std::fprintf(stderr, "the background run did not start\n");
        return 1;
    }

    const std::vector<std::pair<std::string, std::string>> kinds = {
        {"GET /api/runs/{id} (cached)", buildRequest("GET", "/api/runs/" + cached["id"].dump())},
        {"POST /api/runs (cache hit)",
         buildRequest("POST", "/api/runs", cachedSpec, {"Content-Type: application/json"})},
        {"GET /api/runs?limit=50", buildRequest("GET", "/api/runs?limit=50")},
        {"GET /api/health", buildRequest("GET", "/api/health")},
    };
    std::printf("%d clients x %d requests each, loopback, 1 run going\n", clients, requests);
    LoadResult mixed;
    for (const auto& [name, request] : kinds) {
        const LoadResult load = runLoad(
            server.port(), clients, requests, [&](int, int) { return request; },
            [](int, int) { return 200; });
        report(name, load);
        mixed.latenciesMs.insert(mixed.latenciesMs.end(), load.latenciesMs.begin(),
                                 load.latenciesMs.end());
        mixed.errors.insert(mixed.errors.end(), load.errors.begin(), load.errors.end());
        mixed.wallSeconds += load.wallSeconds;
    }
    report("all of the above", mixed);
    return mixed.errors.empty() ? 0 : 1;
}
