#pragma once
// The benchmarks' way of running independent DEM runs side by side: `workers` threads take the
// jobs 0..count-1 in order, each job once, and return when all are done.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace graincal::bench {

template <class Job>
void runJobs(std::size_t count, int workers, Job&& job) {
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t j = next++; j < count; j = next++)
            job(j);
    };
    std::vector<std::thread> threads;
    for (int w = 0; w < std::max(1, workers); ++w)
        threads.emplace_back(work);
    for (auto& t : threads)
        t.join();
}

}  // namespace graincal::bench
