// graincal bench --scatter: how much each quantity a calibration can target scatters between
// packings of one spec, under each definition (SPEC §4: a DEM value is one draw from the
// packings a spec allows). At the study's size (50 × 100 mm, 100 kPa, plane strain, to 25 %
// axial strain) it runs N packings (seeds 1..N) at a few (φ_μ, E_p) and relative densities
// D_r (each seed's own densest and loosest states, as the lab's samples are asked) and gives, per
// quantity and definition, the mean, the standard deviation over the packings and the standard
// error SD/√N (for E also relative to the mean). `E50 (nu initial)` is E50 as the results gave
// it before the definitions (plane-strain converted with the initial ν), for comparison. The
// defaults of the calibration's definitions are those with the least scatter here (README).
// It asserts nothing.

#include "graincal/bench/scatter_bench.hpp"
#include "graincal/lab/runner.hpp"
#include "graincal/lab/stored_packings.hpp"
#include "graincal/store/store.hpp"
#include "job_pool.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace graincal::bench {

namespace {

using nlohmann::json;

/// (quantity, definition) pairs in the order of the table, and where the result keeps them.
struct Column {
    const char* quantity;
    const char* definition;
};
constexpr Column kColumns[] = {{"friction_deg", "measured_peak"},
                               {"friction_deg", "fitted_peak"},
                               {"friction_deg", "residual"},
                               {"poisson", "initial"},
                               {"poisson", "secant50"},
                               {"poisson", "unload_reload"},
                               {"E_MPa", "initial"},
                               {"E_MPa", "E50"},
                               {"E_MPa", "E_ur"},
                               {"E_MPa", "E50 (nu initial)"}};

double valueOf(const json& stage, const Column& c) {
    const bool before = std::string(c.definition) == "E50 (nu initial)";
    const char* group = before ? "elasticity" : "definitions";
    if (!stage.contains(group) || !stage[group].is_object()) return NAN;
    const json& v = before ? stage[group].value("young_modulus_50_MPa", json())
                           : stage[group][c.quantity].value(c.definition, json());
    return v.is_number() ? v.get<double>() : NAN;
}

json statistics(const std::vector<double>& values, bool relative) {
    std::vector<double> ok;
    for (const double v : values)
        if (std::isfinite(v)) ok.push_back(v);
    const double n = double(ok.size());
    if (ok.empty()) return {{"n", 0}};
    double mean = 0.0;
    for (const double v : ok)
        mean += v / n;
    double ss = 0.0;
    for (const double v : ok)
        ss += (v - mean) * (v - mean);
    const double sd = ok.size() > 1 ? std::sqrt(ss / (n - 1)) : NAN;
    json out = {{"n", ok.size()},
                {"mean", mean},
                {"sd", std::isfinite(sd) ? json(sd) : json(nullptr)},
                {"se", std::isfinite(sd) ? json(sd / std::sqrt(n)) : json(nullptr)},
                {"values", ok}};
    if (relative && std::isfinite(sd)) out["sd_percent"] = 100.0 * sd / mean;
    return out;
}

std::string fixed(const json& v, int digits) {
    if (!v.is_number()) return "-";
    std::ostringstream out;
    out.precision(digits);
    out << std::fixed << v.get<double>();
    return out.str();
}

}  // namespace

std::vector<ScatterPoint> parseScatterPoints(const std::string& text) {
    std::vector<ScatterPoint> points;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        const auto slash = item.find('/');
        if (slash == std::string::npos)
            throw std::invalid_argument("a point is phi_deg/E_MPa, e.g. 30/800: " + item);
        points.push_back({std::stod(item.substr(0, slash)), std::stod(item.substr(slash + 1))});
    }
    if (points.empty()) throw std::invalid_argument("no point given");
    return points;
}

std::string formatScatterPoints(const std::vector<ScatterPoint>& points) {
    std::ostringstream out;
    for (std::size_t p = 0; p < points.size(); ++p)
        out << (p ? "," : "") << points[p].frictionDeg << "/" << points[p].modulusMPa;
    return out.str();
}

json scatterBench(const ScatterBenchOptions& options, db::Store* store) {
    struct Job {
        std::size_t point;
        std::size_t density;
        int seed;
    };
    std::vector<Job> jobs;
    // Seed-major within a point: concurrent workers then make different packings.
    for (std::size_t d = 0; d < options.relativeDensities.size(); ++d)
        for (std::size_t p = 0; p < options.points.size(); ++p)
            for (int seed = 1; seed <= options.seeds; ++seed)
                jobs.push_back({p, d, seed});
    std::vector<json> stages(jobs.size());
    std::vector<double> seconds(jobs.size(), 0.0);
    std::vector<double> packedPorosity(jobs.size(), NAN);
    std::mutex printing;
    runJobs(jobs.size(), options.workers, [&](std::size_t j) {
        const auto& point = options.points[jobs[j].point];
        const double relativeDensity = options.relativeDensities[jobs[j].density];
        const json spec = {
            {"test", "biaxial"},
            {"material", {{"friction_deg", point.frictionDeg}, {"E_MPa", point.modulusMPa}}},
            {"sample",
             {{"width_mm", 50},
              {"height_mm", 100},
              {"relative_density", relativeDensity},
              {"seed", jobs[j].seed}}},
            {"confining_kPa", {100}}};
        lab::LabHooks hooks;
        if (store) lab::usePackingStore(hooks, *store);
        const auto start = std::chrono::steady_clock::now();
        const json result = lab::runLab(lab::canonicalLabSpec(spec), hooks);
        seconds[j] =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (result.contains("packing") && result["packing"]["porosity"].is_number())
            packedPorosity[j] = result["packing"]["porosity"].get<double>();
        stages[j] = result.contains("stages") && !result["stages"].empty() ? result["stages"][0]
                                                                           : json::object();
        if (!options.quiet) {
            std::lock_guard lock(printing);
            std::cerr << "  phi " << point.frictionDeg << " E " << point.modulusMPa << " MPa D_r "
                      << relativeDensity << " seed " << jobs[j].seed << ": "
                      << result.value("status", "?") << " in " << fixed(seconds[j], 0) << " s\n";
        }
    });

    json out = json::object();
    out["setup"] = "biaxial, 50 x 100 mm, 100 kPa, to 25 % axial strain, seeds 1.." +
                   std::to_string(options.seeds);
    json table = json::array();
    for (std::size_t d = 0; d < options.relativeDensities.size(); ++d)
        for (std::size_t p = 0; p < options.points.size(); ++p) {
            const auto& point = options.points[p];
            auto atThisPoint = [&](const Job& job) { return job.point == p && job.density == d; };
            json quantities = json::object();
            std::vector<double> times;
            std::vector<double> porosities;
            for (const auto& column : kColumns) {
                std::vector<double> values;
                for (std::size_t j = 0; j < jobs.size(); ++j)
                    if (atThisPoint(jobs[j])) values.push_back(valueOf(stages[j], column));
                quantities[column.quantity][column.definition] =
                    statistics(values, std::string(column.quantity) == "E_MPa");
            }
            // Why a definition gave nothing, per run: a definition that fails on some packings
            // is not a default whatever its scatter on the others.
            json missing = json::object();
            for (std::size_t j = 0; j < jobs.size(); ++j) {
                if (!atThisPoint(jobs[j])) continue;
                times.push_back(seconds[j]);
                const json& stage = stages[j];
                porosities.push_back(packedPorosity[j]);
                for (const auto& column : kColumns) {
                    if (std::isfinite(valueOf(stage, column))) continue;
                    const std::string definition = column.definition;
                    const bool loop = definition == "unload_reload" || definition == "E_ur";
                    const bool secant50 = definition == "secant50" || definition == "E50";
                    std::string why = "null";
                    if (loop)
                        why = stage.contains("unload_reload")
                                  ? stage["unload_reload"].value("reason_code", "null")
                                  : "no_loop";
                    else if (secant50)
                        why = stage.contains("secant50") && stage["secant50"].is_object()
                                  ? stage["secant50"].value("reason_code", "null")
                                  : "no_deviator_fit";
                    missing[std::string(column.quantity) + " " + definition].push_back(
                        "seed " + std::to_string(jobs[j].seed) + ": " + why);
                }
            }
            table.push_back({{"friction_deg", point.frictionDeg},
                             {"E_MPa", point.modulusMPa},
                             {"relative_density", options.relativeDensities[d]},
                             {"porosity", statistics(porosities, false)},
                             {"quantities", quantities},
                             {"missing", missing},
                             {"wall_seconds", statistics(times, false)}});
        }
    out["points"] = table;
    if (!options.quiet) {
        for (const auto& point : table) {
            std::cout << "phi_mu " << point["friction_deg"] << " deg, E_p " << point["E_MPa"]
                      << " MPa, D_r " << point["relative_density"] << " (n "
                      << fixed(point["porosity"].value("mean", json()), 4) << ", mean run "
                      << fixed(point["wall_seconds"]["mean"], 0) << " s)\n";
            for (const auto& column : kColumns) {
                const auto& s = point["quantities"][column.quantity][column.definition];
                const bool modulus = std::string(column.quantity) == "E_MPa";
                std::cout << "  " << column.quantity << " " << column.definition << ": mean "
                          << fixed(s.value("mean", json()), modulus ? 2 : 3) << "  SD "
                          << fixed(s.value("sd", json()), modulus ? 2 : 3);
                if (modulus) std::cout << " (" << fixed(s.value("sd_percent", json()), 1) << " %)";
                std::cout << "  SE " << fixed(s.value("se", json()), modulus ? 2 : 3) << "  n "
                          << s["n"] << "\n";
            }
            for (const auto& [definition, reasons] : point["missing"].items())
                std::cout << "  missing " << definition << ": " << reasons.dump() << "\n";
        }
    }
    return out;
}

}  // namespace graincal::bench
