#pragma once
// graincal bench --recovery (recovery_bench.cpp): calibrations from cold stores to targets made
// by one DEM test at known particle parameters; whether each truth lies in its 90 % interval.

#include <nlohmann/json.hpp>

namespace graincal::bench {

/// Runs every truth; `quiet` keeps progress off stderr.
nlohmann::json recoveryBench(bool quiet);

}  // namespace graincal::bench
