// graincal bench --scatter: how much each quantity a calibration can target scatters between
// packings of one spec, under each definition (SPEC §4: a DEM value is one draw from the
// packings a spec allows). At the study's size (50 × 100 mm, n 0.16, 100 kPa, plane strain, to
// 25 % axial strain) it runs N packings (seeds 1..N) at a few (φ_μ, E_p) and gives, per
// quantity and definition, the mean, the standard deviation over the packings and the standard
// error SD/√N (for E also relative to the mean). `E50 (nu initial)` is E50 as the results gave
// it before the definitions (plane-strain converted with the initial ν), for comparison. The
// defaults of the calibration's definitions are those with the least scatter here (README).
// It asserts nothing.

#include "graincal/bench/scatter_bench.hpp"
#include "graincal/lab/runner.hpp"
#include "graincal/lab/stored_packings.hpp"
#include "graincal/store/store.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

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
        int seed;
    };
    std::vector<Job> jobs;
    // Seed-major within a point: concurrent workers then make different packings.
    for (std::size_t p = 0; p < options.points.size(); ++p)
        for (int seed = 1; seed <= options.seeds; ++seed)
            jobs.push_back({p, seed});
    std::vector<json> stages(jobs.size());
    std::vector<double> seconds(jobs.size(), 0.0);
    std::atomic<std::size_t> next{0};
    std::mutex printing;
    auto work = [&] {
        for (std::size_t j = next++; j < jobs.size(); j = next++) {
            const auto& point = options.points[jobs[j].point];
            const json spec = {
                {"test", "biaxial"},
                {"material", {{"friction_deg", point.frictionDeg}, {"E_MPa", point.modulusMPa}}},
                {"sample",
                 {{"width_mm", 50},
                  {"height_mm", 100},
                  {"porosity", 0.16},
                  {"seed", jobs[j].seed}}},
                {"confining_kPa", {100}}};
            service::LabHooks hooks;
            if (store) service::usePackingStore(hooks, *store);
            const auto start = std::chrono::steady_clock::now();
            const json result = service::runLab(service::canonicalLabSpec(spec), hooks);
            seconds[j] =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            stages[j] = result.contains("stages") && !result["stages"].empty() ? result["stages"][0]
                                                                               : json::object();
            if (!options.quiet) {
                std::lock_guard lock(printing);
                std::cerr << "  phi " << point.frictionDeg << " E " << point.modulusMPa
                          << " MPa seed " << jobs[j].seed << ": " << result.value("status", "?")
                          << " in " << fixed(seconds[j], 0) << " s\n";
            }
        }
    };
    std::vector<std::thread> threads;
    for (int w = 0; w < std::max(1, options.workers); ++w)
        threads.emplace_back(work);
    for (auto& t : threads)
        t.join();

    json out = json::object();
    out["setup"] = "biaxial, 50 x 100 mm, n 0.16, 100 kPa, to 25 % axial strain, seeds 1.." +
                   std::to_string(options.seeds);
    json table = json::array();
    for (std::size_t p = 0; p < options.points.size(); ++p) {
        const auto& point = options.points[p];
        json quantities = json::object();
        std::vector<double> times;
        for (const auto& column : kColumns) {
            std::vector<double> values;
            for (std::size_t j = 0; j < jobs.size(); ++j)
                if (jobs[j].point == p) values.push_back(valueOf(stages[j], column));
            quantities[column.quantity][column.definition] =
                statistics(values, std::string(column.quantity) == "E_MPa");
        }
        for (std::size_t j = 0; j < jobs.size(); ++j)
            if (jobs[j].point == p) times.push_back(seconds[j]);
        table.push_back({{"friction_deg", point.frictionDeg},
                         {"E_MPa", point.modulusMPa},
                         {"quantities", quantities},
                         {"wall_seconds", statistics(times, false)}});
    }
    out["points"] = table;
    if (!options.quiet) {
        for (const auto& point : table) {
            std::cout << "phi_mu " << point["friction_deg"] << " deg, E_p " << point["E_MPa"]
                      << " MPa (mean run " << fixed(point["wall_seconds"]["mean"], 0) << " s)\n";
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
        }
    }
    return out;
}

}  // namespace graincal::bench
