#pragma once
// /api/runs: submit a lab spec (answered from the cache when it has run before), follow a run,
// list runs, cancel one, run again a stale one (made by an older engine or interpretation) under
// the current versions. Submissions are admitted under the queue limit (run_admission.hpp).

#include <cstdint>

#include "graincal/jobs/run_backend.hpp"
#include "graincal/jobs/worker_pool.hpp"
#include "graincal/store/store.hpp"
#include "router.hpp"
#include "run_admission.hpp"

namespace graincal::service {

class RunsApi {
  public:
    RunsApi(db::Store& store, WorkerPool& workers, const RunBackend& laboratory,
            RunAdmission& admission);
    void addRoutes(Router& router);

  private:
    void submit(const httplib::Request& request, httplib::Response& response);
    void rerun(const httplib::Request& request, httplib::Response& response, std::int64_t runId);
    void answer(httplib::Response& response, const db::RunRequest& runRequest);
    void show(httplib::Response& response, std::int64_t runId);
    void list(const httplib::Request& request, httplib::Response& response);
    void cancel(httplib::Response& response, std::int64_t runId);

    db::Store& store_;
    WorkerPool& workers_;
    const RunBackend& laboratory_;
    RunAdmission& admission_;
};

}  // namespace graincal::service
