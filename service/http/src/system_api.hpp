#pragma once
// /api/health, /api/openapi.json and /api/schema: what a monitor, a client generator and a
// form builder need. The database
// integrity check reads the whole file, so its verdict is kept for a while instead of being
// recomputed for every health probe.

#include <chrono>
#include <mutex>
#include <optional>

#include "graincal/jobs/run_backend.hpp"
#include "graincal/jobs/worker_pool.hpp"
#include "graincal/store/store.hpp"
#include "router.hpp"

namespace graincal::service {

class SystemApi {
  public:
    SystemApi(db::Store& store, const WorkerPool& workers, const RunBackend& laboratory);
    void addRoutes(Router& router);

  private:
    void health(httplib::Response& response);
    bool databaseIntact();

    db::Store& store_;
    const WorkerPool& workers_;
    const RunBackend& laboratory_;
    std::mutex integrityMutex_;
    std::optional<std::chrono::steady_clock::time_point> integrityCheckedAt_;
    bool integrityOk_ = false;
};

}  // namespace graincal::service
