#pragma once
// graincal bench --lab (study_lab_bench.cpp): the study-sized biaxial test (φ 30°, 100 kPa, 25 %
// strain, I <= 1e-3) and the oedometer to 32768 kPa, timed, with the friction angle, moduli and
// oedometer indices they give beside the study's.

#include <nlohmann/json.hpp>

namespace graincal::db {
class Store;
}

namespace graincal::bench {

/// {"biaxial": figures, "oedometer": figures}; packings cached in `store` when there is one;
/// `quiet` keeps progress off stderr.
nlohmann::json studyLabBench(db::Store* store, bool quiet);

}  // namespace graincal::bench
