#include "graincal/jobs/run_backend.hpp"

#include <algorithm>

namespace graincal::service {
namespace {

// A run's wall-time limit from its step budget: every stage (the packing, the consolidation,
// each confining stress or oedometer stage) may take its numerics.max_steps_per_stage, at a
// generous 1 ms a step (an assumption, well above what a step of the samples the spec table
// admits should cost on one core, so that only a run that stopped making progress reaches it),
// and never less than ten minutes.
std::optional<std::chrono::milliseconds> stepBudgetLimit(const nlohmann::json& spec) {
    constexpr double kMillisecondsPerStep = 1.0;
    constexpr std::chrono::milliseconds kShortest = std::chrono::minutes(10);
    const nlohmann::json::json_pointer steps("/numerics/max_steps_per_stage");
    if (!spec.contains(steps) || !spec.at(steps).is_number()) return std::nullopt;
    std::size_t stages = 2;
    for (const char* list : {"confining_kPa", "stages_kPa"}) {
        if (spec.contains(list) && spec.at(list).is_array()) {
            stages += spec.at(list).size();
        } else if (spec.contains(list)) {
            stages += 1;
        }
    }
    const double milliseconds =
        static_cast<double>(stages) * spec.at(steps).get<double>() * kMillisecondsPerStep;
    return std::max(kShortest, std::chrono::milliseconds(static_cast<long long>(milliseconds)));
}

}  // namespace

RunBackend withWallTimeLimit(RunBackend laboratory, std::chrono::milliseconds limit) {
    laboratory.wallTimeLimit = [limit](const nlohmann::json&) {
        return std::optional<std::chrono::milliseconds>(limit);
    };
    return laboratory;
}

RunBackend demRunBackend() {
    return {
        .canonicalSpec = lab::canonicalLabSpec,
        .testKind = lab::testKind,
        .engineVersion = lab::engineVersion(),
        .interpretationVersion = lab::interpretationVersion(),
        .run = [](const nlohmann::json& canonicalSpec,
                  const lab::LabHooks& hooks) { return lab::runLab(canonicalSpec, hooks); },
        .wallTimeLimit = stepBudgetLimit,
    };
}

}  // namespace graincal::service
