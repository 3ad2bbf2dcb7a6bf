#include "system_api.hpp"

#include "graincal/contract/openapi_document.hpp"
#include "json_response.hpp"
#include "request_parameters.hpp"
#include "run_counts.hpp"

#include "graincal/contract/schema.hpp"

namespace graincal::service {
namespace {

constexpr std::chrono::seconds kIntegrityVerdictLifetime{30};

}  // namespace

SystemApi::SystemApi(db::Store& store, const WorkerPool& workers, const RunBackend& laboratory)
    : store_(store), workers_(workers), laboratory_(laboratory) {}

void SystemApi::addRoutes(Router& router) {
    router.add("GET", "/api/health",
               [this](const httplib::Request& request, httplib::Response& response,
                      const PathParameters&) {
                   checkQueryParameters(request, {});
                   health(response);
               });
    router.add(
        "GET", "/api/openapi.json",
        [](const httplib::Request& request, httplib::Response& response, const PathParameters&) {
            checkQueryParameters(request, {});
            response.set_content(std::string(contract::openApiDocument()), "application/json");
        });
    // The contracts' fields with their defaults and bounds, from the tables the server
    // validates with: enough for a client to build a valid spec.
    router.add(
        "GET", "/api/schema",
        [](const httplib::Request& request, httplib::Response& response, const PathParameters&) {
            checkQueryParameters(request, {});
            static const std::string document = contract::specSchemaDocument().dump();
            response.set_content(document, "application/json");
        });
}

bool SystemApi::databaseIntact() {
    std::lock_guard lock(integrityMutex_);
    const auto now = std::chrono::steady_clock::now();
    if (!integrityCheckedAt_ || now - *integrityCheckedAt_ > kIntegrityVerdictLifetime) {
        integrityOk_ = store_.integrityCheck();
        integrityCheckedAt_ = now;
    }
    return integrityOk_;
}

// The database's word is the last write's verdict (full, busy, ...) unless the integrity check
// failed, which outranks it. Only a damaged file answers 503: a full or locked store still
// serves every read and keeps what finishes, and a monitor that restarted the server for it
// would only make the runs in progress start over.
void SystemApi::health(httplib::Response& response) {
    const bool intact = databaseIntact();
    const db::StoreHealth store = store_.health();
    const db::StoreCondition condition = intact ? store.condition : db::StoreCondition::corrupt;
    const bool ok = condition == db::StoreCondition::ok && store.unrecordedRuns == 0;
    nlohmann::json reason = nullptr;
    if (!intact) {
        reason = "PRAGMA integrity_check or foreign_key_check found problems";
    } else if (!store.message.empty()) {
        reason = store.message;
    }
    sendJson(response, intact ? 200 : 503,
             {{"status", ok ? "ok" : "degraded"},
              {"database", std::string(db::conditionName(condition))},
              {"database_code",
               store.sqliteCode != 0 ? nlohmann::json(store.sqliteCode) : nlohmann::json(nullptr)},
              {"database_reason", reason},
              {"unrecorded_runs", store.unrecordedRuns},
              {"queue_length", countRuns(store_, db::JobStatus::queued)},
              {"running", countRuns(store_, db::JobStatus::running)},
              {"workers", workers_.size()},
              {"engine_version", laboratory_.engineVersion},
              {"interpretation_version", laboratory_.interpretationVersion}});
}

}  // namespace graincal::service
