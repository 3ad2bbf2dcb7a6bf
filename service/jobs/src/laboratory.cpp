#include "graincal/jobs/laboratory.hpp"

namespace graincal::server {

Laboratory serviceLaboratory() {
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
