#pragma once
// graincal bench --quasi-static (quasi_static_bench.cpp): is the default shear quasi-static at
// any friction? Its peak against a run four times slower, per φ_μ, over packings, and its steps
// against the fixed ceiling's.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace graincal::db {
class Store;
}

namespace graincal::bench {

struct QuasiStaticBenchOptions {
    std::vector<double> frictionsDeg{30, 60, 89};
    int packings = 3;  ///< seeds 1..packings
    double widthMm = 50, heightMm = 100;
    double relativeDensity = 0.9;
    double porosity = 0;  ///< > 0: the sample's porosity instead of relativeDensity
    /// The calibrations' default: the dense samples' peaks come before it.
    double axialStrainMax = 0.1;
    /// Which of default, slow, fixed, adaptive (the kinetic-energy control) to run; slow is
    /// always run, as the yardstick.
    std::vector<std::string> variants{"default", "slow", "fixed"};
    /// The adaptive runs' limits (kinetic_elastic_max, stress_drop_max; 0: not watched).
    double kineticElasticMax = 0.002, stressDropMax = 0.05;
    int workers = 1;  ///< runs at a time
    bool quiet = false;
};

nlohmann::json quasiStaticBench(const QuasiStaticBenchOptions& options, db::Store* store);

}  // namespace graincal::bench
