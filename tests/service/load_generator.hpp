#pragma once
// Concurrent clients against a running server, for the load test and the benchmark: each
// client sends its requests one after another (a new connection each, as a page's fetches
// without keep-alive would), and every answer's status and latency is recorded.

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace graincal::service::testing {

struct LoadResult {
    std::vector<double> latenciesMs;  // one per request, in no particular order
    std::vector<std::string> errors;  // "status N for REQUEST"; empty when all were expected
    double wallSeconds = 0;

    double percentileMs(double fraction) const;  // 0.5 for the median
};

/// request(client, index) gives the raw bytes of one request; expectedStatus(...) the status it
/// must get.
LoadResult runLoad(int port, int clients, int requestsPerClient,
                   const std::function<std::string(int client, int index)>& request,
                   const std::function<int(int client, int index)>& expectedStatus);

}  // namespace graincal::service::testing
