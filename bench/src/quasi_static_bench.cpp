// graincal bench --quasi-static: is the shear quasi-static at any friction?
//
// At each φ_μ (30°, 60°, 89° by default), on packings of seeds 1..N of one sample (study size
// 50 × 100 mm, n 0.16, 100 kPa, plane strain by default), three biaxial runs each:
//  - adaptive: the rate control (its limits as asked) under the ceiling I = 1e-3;
//  - slow: a fixed rate four times below that ceiling (I = 2.5e-4), the yardstick;
//  - fixed: the fixed ceiling I = 1e-3 (what the shear did before the rate control).
// Per φ_μ: each run's peak friction (fitted and measured), the mean and SD over the packings,
// the mean paired difference to the slow run with its SD and standard error, and wall times.
// The goal (issue 9): the adaptive peak within 0.5° of the slow one on average. It asserts
// nothing.

#include "graincal/bench/quasi_static_bench.hpp"
#include "graincal/lab/runner.hpp"
#include "graincal/lab/stored_packings.hpp"
#include "graincal/store/store.hpp"

#include <cmath>
#include <iostream>
#include <map>
#include <string>

namespace graincal::bench {

namespace {

using nlohmann::json;

constexpr double kCeiling = 1e-3;

struct Variant {
    const char* name;
    double inertialNumber;
    bool adaptive;
};

constexpr Variant kVariants[] = {
    {"adaptive", kCeiling, true}, {"slow", 0.25 * kCeiling, false}, {"fixed", kCeiling, false}};

struct Stats {
    double mean = NAN, sd = NAN, se = NAN;
};

Stats stats(const std::vector<double>& v) {
    Stats s;
    if (v.empty()) return s;
    double sum = 0;
    for (const double x : v)
        sum += x;
    s.mean = sum / double(v.size());
    if (v.size() < 2) return s;
    double squares = 0;
    for (const double x : v)
        squares += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(squares / double(v.size() - 1));
    s.se = s.sd / std::sqrt(double(v.size()));
    return s;
}

json finite(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}

json toJson(const Stats& s) {
    return {{"mean", finite(s.mean)}, {"sd", finite(s.sd)}, {"se", finite(s.se)}};
}

double number(const json& j) {
    return j.is_number() ? j.get<double>() : NAN;
}

struct Run {
    double fittedDeg = NAN, measuredDeg = NAN, wallSeconds = NAN;
    json summary;
};

Run runOne(const QuasiStaticBenchOptions& options, double frictionDeg, int seed,
           const Variant& variant, db::Store* store) {
    json spec = {{"test", "biaxial"},
                 {"material", {{"friction_deg", frictionDeg}}},
                 {"sample",
                  {{"width_mm", options.widthMm},
                   {"height_mm", options.heightMm},
                   {"porosity", options.porosity},
                   {"seed", seed}}},
                 {"confining_kPa", {100}},
                 {"axial_strain_max", options.axialStrainMax},
                 {"inertial_number_max", variant.inertialNumber}};
    auto limit = [&](double value) { return variant.adaptive && value > 0 ? json(value) : json(); };
    spec["kinetic_elastic_max"] = limit(options.kineticElasticMax);
    spec["stress_drop_max"] = limit(options.stressDropMax);
    service::LabHooks hooks;
    if (store) service::usePackingStore(hooks, *store);
    const auto result = service::runLab(service::canonicalLabSpec(spec), hooks);
    Run run;
    run.wallSeconds = number(result["wall_seconds"]);
    run.summary = {{"seed", seed}, {"status", result["status"]}, {"wall_seconds", run.wallSeconds}};
    if (result["stages"].empty()) return run;
    const auto& stage = result["stages"][0];
    run.fittedDeg = number(stage.value("peak", json::object()).value("friction_angle_deg", json()));
    run.measuredDeg =
        number(stage.value("measured_peak", json::object()).value("friction_angle_deg", json()));
    double agitation = 0;
    for (const auto& r : stage["curve"].value("non_affine_kinetic_elastic_ratio", json::array()))
        agitation = std::max(agitation, r.get<double>());
    run.summary.update({{"peak_friction_deg", finite(run.fittedDeg)},
                        {"measured_peak_friction_deg", finite(run.measuredDeg)},
                        {"shear_steps", stage["shear_steps"]},
                        {"strain_rate_per_s", stage["strain_rate_per_s"]},
                        {"min_strain_rate_per_s", stage["min_strain_rate_per_s"]},
                        {"rate_slowdowns", stage["rate_slowdowns"]},
                        {"max_non_affine_kinetic_elastic_ratio", agitation}});
    return run;
}

}  // namespace

json quasiStaticBench(const QuasiStaticBenchOptions& options, db::Store* store) {
    json out = {{"sample",
                 {{"width_mm", options.widthMm},
                  {"height_mm", options.heightMm},
                  {"porosity", options.porosity},
                  {"confining_kPa", 100},
                  {"axial_strain_max", options.axialStrainMax},
                  {"seeds", options.packings}}},
                {"runs",
                 "adaptive: rate control under I <= 1e-3; slow: fixed I = 2.5e-4; fixed: fixed "
                 "I = 1e-3"},
                {"kinetic_elastic_max", options.kineticElasticMax},
                {"stress_drop_max", options.stressDropMax},
                {"goal", "|mean(adaptive - slow)| <= 0.5 deg"}};
    json table = json::array();
    for (const double friction : options.frictionsDeg) {
        std::map<std::string, std::vector<Run>> runs;
        for (int seed = 1; seed <= options.packings; ++seed)
            for (const auto& variant : kVariants) {
                auto run = runOne(options, friction, seed, variant, store);
                if (!options.quiet)
                    std::cerr << "  phi_mu " << friction << " " << variant.name << " "
                              << run.summary.dump() << "\n";
                runs[variant.name].push_back(std::move(run));
            }
        json row = {{"friction_deg", friction}};
        auto column = [&](const std::string& name, double Run::*field) {
            std::vector<double> v;
            for (const auto& r : runs[name])
                if (std::isfinite(r.*field)) v.push_back(r.*field);
            return v;
        };
        auto difference = [&](const std::string& name, double Run::*field) {
            std::vector<double> v;
            for (std::size_t k = 0; k < runs[name].size(); ++k) {
                const double d = runs[name][k].*field - runs["slow"][k].*field;
                if (std::isfinite(d)) v.push_back(d);
            }
            return v;
        };
        for (const auto& variant : kVariants) {
            const std::string name = variant.name;
            json runList = json::array();
            for (const auto& r : runs[name])
                runList.push_back(r.summary);
            row[name] = {
                {"peak_friction_deg", toJson(stats(column(name, &Run::fittedDeg)))},
                {"measured_peak_friction_deg", toJson(stats(column(name, &Run::measuredDeg)))},
                {"wall_seconds", toJson(stats(column(name, &Run::wallSeconds)))},
                {"runs", runList}};
        }
        for (const std::string name : {"adaptive", "fixed"}) {
            const auto fitted = stats(difference(name, &Run::fittedDeg));
            const auto measured = stats(difference(name, &Run::measuredDeg));
            row[name + "_minus_slow"] = {{"peak_friction_deg", toJson(fitted)},
                                         {"measured_peak_friction_deg", toJson(measured)}};
        }
        const double fixedSeconds = stats(column("fixed", &Run::wallSeconds)).mean;
        row["wall_time_vs_fixed"] = {
            {"adaptive", finite(stats(column("adaptive", &Run::wallSeconds)).mean / fixedSeconds)},
            {"slow", finite(stats(column("slow", &Run::wallSeconds)).mean / fixedSeconds)}};
        const auto gap = stats(difference("adaptive", &Run::fittedDeg)).mean;
        const auto measuredGap = stats(difference("adaptive", &Run::measuredDeg)).mean;
        row["goal_met"] = {{"peak_friction_deg", std::abs(gap) <= 0.5},
                           {"measured_peak_friction_deg", std::abs(measuredGap) <= 0.5}};
        table.push_back(row);
    }
    out["table"] = table;
    return out;
}

}  // namespace graincal::bench
