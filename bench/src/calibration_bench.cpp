// graincal bench --calibration: the whole calibration as graincal calibrate runs it (the DEM
// laboratory, the store, the worker pool), timed twice so that the cache's worth is one ratio.
// The request is the README's example (examples/calibrate.json), so its figures are that
// example's.
#include "graincal/bench/calibration_bench.hpp"
#include "cold_store_calibration.hpp"

#include <chrono>

namespace graincal::bench {

using nlohmann::json;

json calibrationBench(bool quiet) {
    const json request = {
        {"targets",
         {{"friction_deg", 32},
          {"E_MPa", 20},
          {"E_definition", "E50"},
          {"reference_confining_kPa", 100},
          {"poisson", 0.3}}},
        {"tolerances", {{"friction_deg", 1}, {"E_relative", 0.1}, {"poisson", 0.05}}},
        {"sample", {{"width_mm", 50}, {"height_mm", 100}, {"relative_density", 0.9}}},
        {"bounds",
         {{"friction_deg", {0, 89}}, {"E_MPa", {10, 100000}}, {"rolling_resistance", {0, 0.3}}}},
        {"budget", {{"max_runs", 60}, {"max_minutes", 15}, {"replicates", 3}}}};
    const auto plan = calibration::readCalibrationSpec(request);
    json out;
    {
        ColdStoreCalibration calibration("graincal-bench-", quiet);
        for (const char* cache : {"cold", "warm"}) {
            const auto start = std::chrono::steady_clock::now();
            const auto answer = calibration.calibrate(plan);
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            out[cache] = {{"wall_seconds", seconds},
                          {"status", answer["status"]},
                          {"runs_used", answer["runs_used"]},
                          {"runs_from_cache", answer["runs_from_cache"]},
                          {"parameters", answer["parameters"]},
                          {"verified", answer["verified"]},
                          {"scatter", answer["scatter"]},
                          {"within_tolerance", answer["within_tolerance"]},
                          {"verdicts", answer["verdicts"]},
                          {"intervals", answer["intervals"]},
                          {"explanation", answer["explanation"]}};
        }
        out["workers"] = calibration.workers();
    }
    return out;
}

}  // namespace graincal::bench
