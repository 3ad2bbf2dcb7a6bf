#include "load_generator.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <thread>

#include "loopback_server.hpp"

namespace graincal::service::testing {

double LoadResult::percentileMs(double fraction) const {
    if (latenciesMs.empty()) return 0;
    std::vector<double> sorted = latenciesMs;
    std::ranges::sort(sorted);
    const auto rank = static_cast<std::size_t>(std::ceil(fraction * sorted.size()));
    return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

LoadResult runLoad(int port, int clients, int requestsPerClient,
                   const std::function<std::string(int client, int index)>& request,
                   const std::function<int(int client, int index)>& expectedStatus) {
    using Clock = std::chrono::steady_clock;
    LoadResult result;
    std::mutex mutex;
    std::vector<std::thread> threads;
    const Clock::time_point started = Clock::now();
    for (int client = 0; client < clients; ++client) {
        threads.emplace_back([&, client] {
            std::vector<double> latencies;
            std::vector<std::string> errors;
            for (int index = 0; index < requestsPerClient; ++index) {
                const std::string bytes = request(client, index);
                const Clock::time_point sent = Clock::now();
                const Reply reply = sendRaw(port, bytes);
                latencies.push_back(
                    std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
                if (reply.status != expectedStatus(client, index)) {
                    errors.push_back("status " + std::to_string(reply.status) + " for " +
                                     bytes.substr(0, bytes.find('\r')));
                }
            }
            std::lock_guard lock(mutex);
            result.latenciesMs.insert(result.latenciesMs.end(), latencies.begin(), latencies.end());
            result.errors.insert(result.errors.end(), errors.begin(), errors.end());
        });
    }
    for (std::thread& thread : threads)
        thread.join();
    result.wallSeconds = std::chrono::duration<double>(Clock::now() - started).count();
    return result;
}

}  // namespace graincal::service::testing
