// graincal bench --recovery: does a calibration find the particle parameters that made its
// targets, and does its 90 % interval hold them?
//
// Six ground truths spread over φ_μ 10–60° and E_p 0.3–30 GPa. For each, one DEM biaxial test
// at the truth on a packing no calibration uses (seed 101) gives the targets, as one laboratory
// sample would: its peak friction and E50 at 100 kPa. Each is then calibrated from a cold store
// (a new one), with tolerances of 1.5° and 15 % (about what one 25 × 50 mm sample's scatter
// allows) and three replicates at the answer. Per truth it prints whether the truth lies in
// the answer's intervals, their widths beside what the tolerance alone implies (2 · tolerance /
// |sensitivity| at the answer), whether the targets identify each parameter, the status, the
// runs and the wall time; then the share of truths inside and the median runs. It asserts nothing:
// the figures are for the README and the lead.

#include "graincal/bench/recovery_bench.hpp"
#include "cold_store_calibration.hpp"
#include "graincal/calibration/report_measurements.hpp"
#include "graincal/lab/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <thread>

namespace graincal::bench {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct Truth {
    double frictionDeg;
    double modulusMPa;
};

constexpr Truth kTruths[] = {{10, 300},  {20, 3000},  {30, 30000},
                             {40, 1000}, {50, 10000}, {60, 800}};
constexpr std::uint64_t kTargetSeed = 101;

// A dense sample as the lab spec asks it by default (D_r 0.9 of each seed's own range): n 0.16,
// the study's porosity, does not pack at 25 x 50 mm (its densest there is about 0.17).
json sample() {
    return {{"width_mm", 25}, {"height_mm", 50}, {"relative_density", 0.9}};
}

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// The one test that stands for the laboratory sample: peak friction and E50 at 100 kPa.
std::optional<calibration::MacroResponse> targetTest(const Truth& truth) {
    const json spec = {
        {"test", "biaxial"},
        {"material", {{"friction_deg", truth.frictionDeg}, {"E_MPa", truth.modulusMPa}}},
        {"sample",
         [] {
             json targetSample = sample();
             targetSample["seed"] = kTargetSeed;
             return targetSample;
         }()},
        {"confining_kPa", {100}}};
    const json result = lab::runLab(lab::canonicalLabSpec(spec));
    const auto measured = calibration::measurementsOf(result);
    if (measured.empty() || !measured.front().response.ok) return std::nullopt;
    return measured.front().response;
}

json recoverOne(const Truth& truth, bool quiet) {
    json row = {{"truth", {{"friction_deg", truth.frictionDeg}, {"E_MPa", truth.modulusMPa}}}};
    const auto target = targetTest(truth);
    if (!target || !std::isfinite(target->peakFrictionDeg) || !(target->secantModulus50Pa > 0.0)) {
        row["status"] = "target test failed";
        return row;
    }
    row["targets"] = {{"friction_deg", target->peakFrictionDeg},
                      {"E_MPa", target->secantModulus50Pa / 1e6}};
    const json request = {{"targets",
                           {{"friction_deg", target->peakFrictionDeg},
                            {"E_MPa", target->secantModulus50Pa / 1e6},
                            {"E_definition", "E50"},
                            {"reference_confining_kPa", 100}}},
                          {"tolerances", {{"friction_deg", 1.5}, {"E_relative", 0.15}}},
                          {"sample", sample()},
                          {"bounds", {{"friction_deg", {0, 70}}, {"E_MPa", {100, 100000}}}},
                          {"budget", {{"max_runs", 40}, {"max_minutes", 30}, {"replicates", 3}}}};
    const auto plan = calibration::readCalibrationSpec(request);
    {
        ColdStoreCalibration calibration("graincal-recovery-", quiet);
        const auto start = Clock::now();
        const json answer = calibration.calibrate(plan);
        row["wall_seconds"] = std::chrono::duration<double>(Clock::now() - start).count();
        row["status"] = answer["status"];
        row["runs_used"] = answer["runs_used"];
        row["parameters"] = answer["parameters"];
        row["verified"] = answer["verified"];
        row["verdicts"] = answer["verdicts"];
        const json& intervals = answer["intervals"];
        const json& friction = intervals["friction_deg"];
        const json& modulus = intervals["E_MPa"];
        const bool bounded = friction["lower"].is_number() && modulus["lower"].is_number();
        row["interval_friction_deg"] = {friction["lower"], friction["upper"]};
        row["interval_E_MPa"] = {modulus["lower"], modulus["upper"]};
        if (bounded) {
            const bool frictionInside = truth.frictionDeg >= friction["lower"].get<double>() &&
                                        truth.frictionDeg <= friction["upper"].get<double>();
            const bool modulusInside = truth.modulusMPa >= modulus["lower"].get<double>() &&
                                       truth.modulusMPa <= modulus["upper"].get<double>();
            row["inside"] = {{"friction_deg", frictionInside},
                             {"E_MPa", modulusInside},
                             {"both", frictionInside && modulusInside}};
            row["width_friction_deg"] =
                friction["upper"].get<double>() - friction["lower"].get<double>();
            row["width_E_ratio"] = modulus["upper"].get<double>() / modulus["lower"].get<double>();
        } else {
            row["inside"] = {{"friction_deg", false}, {"E_MPa", false}, {"both", false}};
        }
        // Beside each width, what the tolerance alone implies at the answer: 2 tolerances over
        // the pinning target's sensitivity (tolerances per step: 1° of φ_μ, 10 % of E_p), i.e.
        // 2 · tolerance / |sensitivity|; and whether the targets identify the parameter at all.
        const auto implied = [&](const char* parameter, double step) {
            double strongest = 0.0;
            for (const auto& [target, perParameter] :
                 answer["uncertainty"]["sensitivities"].items()) {
                if (!perParameter.contains(parameter)) continue;
                const json& tps = perParameter[parameter]["tolerances_per_step"];
                if (tps.is_number()) strongest = std::max(strongest, std::abs(tps.get<double>()));
            }
            return strongest > 0.0 ? json(2.0 * step / strongest) : json();
        };
        row["implied_width_friction_deg"] = implied("friction_deg", 1.0);
        const json lnWidth = implied("E_MPa", std::log(1.1));
        row["implied_E_ratio"] =
            lnWidth.is_number() ? json(std::exp(lnWidth.get<double>())) : json();
        row["identified"] = {{"friction_deg", friction.value("identified", true)},
                             {"E_MPa", modulus.value("identified", true)}};
        row["most_probable"] = {{"friction_deg", friction["most_probable"]},
                                {"E_MPa", modulus["most_probable"]}};
    }
    return row;
}

}  // namespace

json recoveryBench(bool quiet) {
    json rows = json::array();
    int inside = 0;
    std::vector<double> runs;
    std::vector<double> seconds;
    for (const Truth& truth : kTruths) {
        if (!quiet)
            std::cerr << "truth phi_mu " << truth.frictionDeg << " deg, E_p " << truth.modulusMPa
                      << " MPa\n";
        json row = recoverOne(truth, quiet);
        if (row.contains("inside") && row["inside"]["both"].get<bool>()) ++inside;
        if (row.contains("runs_used")) runs.push_back(row["runs_used"].get<double>());
        if (row.contains("wall_seconds")) seconds.push_back(row["wall_seconds"].get<double>());
        if (!quiet) std::cerr << "  " << row.dump() << "\n";
        rows.push_back(std::move(row));
    }
    const double truths = double(std::size(kTruths));
    return {{"sample", sample()},
            {"tolerances", {{"friction_deg", 1.5}, {"E_relative", 0.15}}},
            {"target_seed", kTargetSeed},
            {"truths", rows},
            {"inside_share", inside / truths},
            {"median_runs", median(runs)},
            {"median_wall_seconds", median(seconds)},
            {"workers", int(std::max(1u, std::thread::hardware_concurrency()))}};
}

}  // namespace graincal::bench
