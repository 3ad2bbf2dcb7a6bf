#include "graincal/service/lab_runner.hpp"

namespace graincal::service {

std::string engineVersion() { return GRAINCAL_ENGINE_VERSION; }

nlohmann::json canonicalLabSpec(const nlohmann::json& spec) {
    if (!spec.is_object()) throw SpecError("", "a lab spec is a JSON object");
    return spec;
}

std::string testKind(const nlohmann::json& canonicalSpec) {
    return canonicalSpec.value("test", "");
}

nlohmann::json runLab(const nlohmann::json&, const LabHooks&) {
    return {{"status", "failed"}, {"reason", "the laboratory is being written"}};
}

}  // namespace graincal::service
