// graincal bench --quasi-static: is the shear quasi-static at any friction?
//
// At each φ_μ (30°, 60°, 89° by default), on packings of seeds 1..N of one sample (study size
// 50 × 100 mm, D_r 0.9, 100 kPa, plane strain, to 10 % by default), a biaxial run per variant:
//  - default: the lab's defaults (I = 2.5e-4 until the peak has passed, then the ceiling 1e-3);
//  - slow: a fixed rate four times below the ceiling (I = 2.5e-4 throughout), the yardstick;
//  - fixed: the fixed ceiling I = 1e-3 (what the shear did before the slow part);
//  - adaptive (on request): the kinetic-energy rate control under the ceiling.
// Per φ_μ: each run's peak friction (fitted, the default definition, and measured), the mean and
// SD over the packings, the mean paired difference to the slow run with its SD and standard
// error, the residual likewise, and the steps (shear and loop) against the fixed run's. The goal
// (issue 21): |mean(default − slow)| ≤ 0.5° for at most 2× the fixed run's steps. It asserts
// nothing.

#include "graincal/bench/quasi_static_bench.hpp"
#include "graincal/lab/runner.hpp"
#include "graincal/lab/stored_packings.hpp"
#include "graincal/store/store.hpp"
#include "job_pool.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace graincal::bench {

namespace {

using nlohmann::json;

constexpr double kCeiling = 1e-3;

struct Variant {
    std::string name;
    std::string description;
};

const std::vector<Variant>& knownVariants() {
    static const std::vector<Variant> variants = {
        {"default", "the lab's defaults: I = 2.5e-4 until the peak has passed, then I = 1e-3"},
        {"slow", "fixed I = 2.5e-4 throughout (the yardstick)"},
        {"fixed", "fixed I = 1e-3 throughout"},
        {"adaptive", "kinetic-energy rate control under I = 1e-3, no slow part about the peak"}};
    return variants;
}

json variantSpec(const std::string& name, const QuasiStaticBenchOptions& options) {
    if (name == "default") return json::object();
    if (name == "slow")
        return {{"inertial_number_max", 0.25 * kCeiling}, {"peak_inertial_number", nullptr}};
    if (name == "fixed")
        return {{"inertial_number_max", kCeiling}, {"peak_inertial_number", nullptr}};
    if (name == "adaptive") {
        auto limit = [](double value) { return value > 0 ? json(value) : json(); };
        return {{"inertial_number_max", kCeiling},
                {"peak_inertial_number", nullptr},
                {"kinetic_elastic_max", limit(options.kineticElasticMax)},
                {"stress_drop_max", limit(options.stressDropMax)}};
    }
    throw std::invalid_argument("--variants: unknown variant \"" + name +
                                "\" (default, slow, fixed, adaptive)");
}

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
    double fittedDeg = NAN, measuredDeg = NAN, residualDeg = NAN, peakStrain = NAN;
    double steps = NAN, wallSeconds = NAN;
    json summary;
};

Run runOne(const QuasiStaticBenchOptions& options, double frictionDeg, int seed,
           const std::string& variant, db::Store* store) {
    json sample = {{"width_mm", options.widthMm}, {"height_mm", options.heightMm}, {"seed", seed}};
    if (options.porosity > 0)
        sample["porosity"] = options.porosity;
    else
        sample["relative_density"] = options.relativeDensity;
    json spec = {{"test", "biaxial"},
                 {"material", {{"friction_deg", frictionDeg}}},
                 {"sample", sample},
                 {"confining_kPa", {100}},
                 {"axial_strain_max", options.axialStrainMax}};
    spec.update(variantSpec(variant, options));
    lab::LabHooks hooks;
    if (store) lab::usePackingStore(hooks, *store);
    const auto result = lab::runLab(lab::canonicalLabSpec(spec), hooks);
    Run run;
    run.wallSeconds = number(result["wall_seconds"]);
    run.summary = {{"seed", seed}, {"status", result["status"]}, {"wall_seconds", run.wallSeconds}};
    if (!result.contains("stages") || result["stages"].empty()) return run;
    const auto& stage = result["stages"][0];
    auto friction = [&](const char* key) {
        return number(stage.value(key, json::object()).value("friction_angle_deg", json()));
    };
    run.fittedDeg = friction("peak");
    run.measuredDeg = friction("measured_peak");
    run.residualDeg = friction("residual");
    run.peakStrain =
        number(stage.value("measured_peak", json::object()).value("axial_strain", json()));
    const double loopSteps =
        stage.value("unload_reload", json::object()).value("steps", json(0)).get<double>();
    run.steps = number(stage["shear_steps"]) + loopSteps;
    run.summary.update({{"peak_friction_deg", finite(run.fittedDeg)},
                        {"measured_peak_friction_deg", finite(run.measuredDeg)},
                        {"measured_peak_axial_strain", finite(run.peakStrain)},
                        {"residual_friction_deg", finite(run.residualDeg)},
                        {"shear_steps", stage["shear_steps"]},
                        {"loop_steps", loopSteps},
                        {"peak_rate", stage.value("peak_rate", json())},
                        {"rate_slowdowns", stage["rate_slowdowns"]}});
    return run;
}

}  // namespace

json quasiStaticBench(const QuasiStaticBenchOptions& options, db::Store* store) {
    std::vector<std::string> variants = options.variants;
    if (std::ranges::find(variants, "slow") == variants.end()) variants.push_back("slow");
    for (const auto& v : variants)
        variantSpec(v, options);  // refuses an unknown name before any run
    json described = json::object();
    for (const auto& v : knownVariants())
        if (std::ranges::find(variants, v.name) != variants.end())
            described[v.name] = v.description;
    json sample = {{"width_mm", options.widthMm},
                   {"height_mm", options.heightMm},
                   {"confining_kPa", 100},
                   {"axial_strain_max", options.axialStrainMax},
                   {"seeds", options.packings}};
    if (options.porosity > 0)
        sample["porosity"] = options.porosity;
    else
        sample["relative_density"] = options.relativeDensity;
    json out = {{"sample", sample},
                {"runs", described},
                {"workers", options.workers},
                {"goal", "|mean(default - slow)| <= 0.5 deg, steps <= 2x the fixed run's"}};

    // Variant-major within a friction, seeds innermost: concurrent workers then make different
    // packings, and every later run takes its packing from the cache.
    struct Job {
        std::size_t friction, variant;
        int seed;
    };
    std::vector<Job> jobs;
    for (std::size_t f = 0; f < options.frictionsDeg.size(); ++f)
        for (std::size_t v = 0; v < variants.size(); ++v)
            for (int seed = 1; seed <= options.packings; ++seed)
                jobs.push_back({f, v, seed});
    std::vector<Run> done(jobs.size());
    std::mutex printing;
    runJobs(jobs.size(), options.workers, [&](std::size_t j) {
        const auto& job = jobs[j];
        done[j] = runOne(options, options.frictionsDeg[job.friction], job.seed,
                         variants[job.variant], store);
        if (!options.quiet) {
            std::lock_guard lock(printing);
            std::cerr << "  phi_mu " << options.frictionsDeg[job.friction] << " "
                      << variants[job.variant] << " " << done[j].summary.dump() << "\n";
        }
    });

    json table = json::array();
    for (std::size_t f = 0; f < options.frictionsDeg.size(); ++f) {
        std::map<std::string, std::vector<const Run*>> runs;  // by variant, in seed order
        for (std::size_t j = 0; j < jobs.size(); ++j)
            if (jobs[j].friction == f) runs[variants[jobs[j].variant]].push_back(&done[j]);
        auto column = [&](const std::string& name, double Run::*field) {
            std::vector<double> v;
            for (const auto* r : runs[name])
                if (std::isfinite(r->*field)) v.push_back(r->*field);
            return v;
        };
        auto difference = [&](const std::string& name, double Run::*field) {
            std::vector<double> v;
            for (std::size_t k = 0; k < runs[name].size(); ++k) {
                const double d = runs[name][k]->*field - runs["slow"][k]->*field;
                if (std::isfinite(d)) v.push_back(d);
            }
            return v;
        };
        json row = {{"friction_deg", options.frictionsDeg[f]}};
        for (const auto& name : variants) {
            json runList = json::array();
            for (const auto* r : runs[name])
                runList.push_back(r->summary);
            row[name] = {
                {"peak_friction_deg", toJson(stats(column(name, &Run::fittedDeg)))},
                {"measured_peak_friction_deg", toJson(stats(column(name, &Run::measuredDeg)))},
                {"residual_friction_deg", toJson(stats(column(name, &Run::residualDeg)))},
                {"steps", toJson(stats(column(name, &Run::steps)))},
                {"wall_seconds", toJson(stats(column(name, &Run::wallSeconds)))},
                {"runs", runList}};
            if (name == "slow") continue;
            row[name + "_minus_slow"] = {
                {"peak_friction_deg", toJson(stats(difference(name, &Run::fittedDeg)))},
                {"measured_peak_friction_deg", toJson(stats(difference(name, &Run::measuredDeg)))},
                {"residual_friction_deg", toJson(stats(difference(name, &Run::residualDeg)))}};
        }
        if (runs.contains("fixed")) {
            const double fixedSteps = stats(column("fixed", &Run::steps)).mean;
            json ratio = json::object();
            for (const auto& name : variants)
                if (name != "fixed")
                    ratio[name] = finite(stats(column(name, &Run::steps)).mean / fixedSteps);
            row["steps_vs_fixed"] = ratio;
        }
        if (runs.contains("default")) {
            const auto fitted = stats(difference("default", &Run::fittedDeg)).mean;
            const auto measured = stats(difference("default", &Run::measuredDeg)).mean;
            row["goal_met"] = {{"peak_friction_deg", std::abs(fitted) <= 0.5},
                               {"measured_peak_friction_deg", std::abs(measured) <= 0.5}};
        }
        table.push_back(row);
    }
    out["table"] = table;
    return out;
}

}  // namespace graincal::bench
