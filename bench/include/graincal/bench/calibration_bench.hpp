#pragma once
// graincal bench --calibration (calibration_bench.cpp): a study-sized calibration to φ 32°,
// E50 20 MPa at 100 kPa and ν 0.3, first with a cold cache (a new store), then again with the
// warm one, on as many workers as the machine has cores.

#include <nlohmann/json.hpp>

namespace graincal::bench {

/// {"cold": figures, "warm": figures, "workers": N}; `quiet` keeps progress off stderr.
nlohmann::json calibrationBench(bool quiet);

}  // namespace graincal::bench
