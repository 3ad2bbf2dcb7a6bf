#pragma once
// graincal bench --scheduling (scheduling_bench.cpp): what the worker pool costs per run, alone
// or under mpirun, with runs that do nothing.

#include <nlohmann/json.hpp>

#include <optional>

namespace graincal::bench {

struct SchedulingBenchOptions {
    int runs = 500;
    int workers = 1;  ///< threads per rank
};

/// `runs` runs of a laboratory that returns at once, through the store and the pool. Under
/// mpirun only rank 0 returns figures; the other ranks serve runs and return nullopt.
std::optional<nlohmann::json> schedulingBench(const SchedulingBenchOptions& options);

}  // namespace graincal::bench
