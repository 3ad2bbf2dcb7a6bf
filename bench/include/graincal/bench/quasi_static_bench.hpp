#pragma once
// graincal bench --quasi-static (quasi_static_bench.cpp): is the adaptive shear rate
// quasi-static at any friction? Its peak against a run four times slower, per φ_μ, over packings.

#include <nlohmann/json.hpp>

#include <vector>

namespace graincal::db {
class Store;
}

namespace graincal::bench {

struct QuasiStaticBenchOptions {
    std::vector<double> frictionsDeg{30, 60, 89};
    int packings = 3;  ///< seeds 1..packings
    double widthMm = 50, heightMm = 100, porosity = 0.16;
    double axialStrainMax = 0.1;
    /// The adaptive runs' limits (kinetic_elastic_max, stress_drop_max; 0: not watched).
    double kineticElasticMax = 0.002, stressDropMax = 0.05;
    bool quiet = false;
};

nlohmann::json quasiStaticBench(const QuasiStaticBenchOptions& options, db::Store* store);

}  // namespace graincal::bench
