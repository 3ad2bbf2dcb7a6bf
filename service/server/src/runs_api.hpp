#pragma once
// /api/runs: submit a lab spec (answered from the cache when it has run before), follow a run,
// list runs, cancel one. A submission is admitted under one lock, so the queue limit holds
// exactly for this process however many requests arrive at once.

#include <cstdint>
#include <mutex>

#include "graincal/db/store.hpp"
#include "graincal/server/laboratory.hpp"
#include "router.hpp"
#include "worker_pool.hpp"

namespace graincal::server {

class RunsApi {
  public:
    RunsApi(db::Store& store, WorkerPool& workers, const Laboratory& laboratory,
            std::int64_t queueLimit);
    void addRoutes(Router& router);

  private:
    void submit(const httplib::Request& request, httplib::Response& response);
    void show(httplib::Response& response, std::int64_t runId);
    void list(const httplib::Request& request, httplib::Response& response);
    void cancel(httplib::Response& response, std::int64_t runId);
    db::RunSubmission admit(const db::RunRequest& request);

    db::Store& store_;
    WorkerPool& workers_;
    const Laboratory& laboratory_;
    std::int64_t queueLimit_;
    std::mutex admission_;
};

}  // namespace graincal::server
