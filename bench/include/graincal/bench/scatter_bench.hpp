#pragma once
// graincal bench --scatter (scatter_bench.cpp): the scatter between packings of each quantity a
// calibration can target, under each of its definitions.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace graincal::db {
class Store;
}

namespace graincal::bench {

struct ScatterPoint {
    double frictionDeg;
    double modulusMPa;
};

struct ScatterBenchOptions {
    int seeds = 4;
    std::vector<ScatterPoint> points{{30, 800}, {45, 800}, {60, 3000}};
    // Each point is run at each density: the study's dense sand and a medium one, because a
    // definition that holds on one may not on the other (a dense sample dilates in its loop).
    std::vector<double> relativeDensities{0.9, 0.5};
    int workers = 1;
    bool quiet = false;
};

/// "30/800,45/800" → the points; throws std::invalid_argument on anything else.
std::vector<ScatterPoint> parseScatterPoints(const std::string& text);
/// The points as parseScatterPoints reads them: "30/800,45/800".
std::string formatScatterPoints(const std::vector<ScatterPoint>& points);

/// Runs every point on seeds 1..N (packings cached in `store` when there is one).
nlohmann::json scatterBench(const ScatterBenchOptions& options, db::Store* store);

}  // namespace graincal::bench
