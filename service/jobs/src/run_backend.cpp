#include "graincal/jobs/run_backend.hpp"

namespace graincal::server {

RunBackend demRunBackend() {
    return {
        .canonicalSpec = service::canonicalLabSpec,
        .testKind = service::testKind,
        .engineVersion = service::engineVersion(),
        .interpretationVersion = service::interpretationVersion(),
        .run = [](const nlohmann::json& canonicalSpec,
                  const service::LabHooks& hooks) { return service::runLab(canonicalSpec, hooks); },
    };
}

}  // namespace graincal::server
