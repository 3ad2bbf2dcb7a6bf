#include "graincal/jobs/run_broker.hpp"

#include <algorithm>
#include <thread>

#include "graincal/jobs/worker_pool.hpp"

namespace graincal::service {

struct RunBroker::OwnWorkers {
    std::unique_ptr<WorkerPool> pool;
};

RunBroker::RunBroker(db::Store& store, const RunBackend& laboratory, std::function<void()> wake)
    : store_(store), laboratory_(laboratory), wake_(std::move(wake)) {}

std::unique_ptr<RunBroker> RunBroker::withOwnWorkers(db::Store& store, const RunBackend& laboratory,
                                                     int workers, RemoteWorkers remote) {
    auto own = std::make_unique<OwnWorkers>();
    own->pool = std::make_unique<WorkerPool>(store, laboratory, std::chrono::milliseconds(500));
    own->pool->start(std::max(1, workers));
    if (remote.count > 0) own->pool->addWorkers(remote.count, std::move(remote.run));
    auto* pool = own->pool.get();
    auto broker = std::make_unique<RunBroker>(store, laboratory, [pool] { pool->wake(); });
    broker->own_ = std::move(own);
    return broker;
}

RunBroker::~RunBroker() {
    if (own_) own_->pool->drain(std::chrono::seconds(0));
}

std::vector<BrokeredRun> RunBroker::runAll(
    const std::vector<nlohmann::json>& specs, const std::function<bool()>& cancelled,
    const std::function<void(std::size_t, std::size_t)>& progress) {
    std::vector<std::int64_t> ids;
    std::vector<bool> cached;
    for (const auto& spec : specs) {
        const auto canonical = laboratory_.canonicalSpec(spec);
        const auto submission =
            store_.submitRun({canonical.dump(), laboratory_.engineVersion,
                              laboratory_.testKind(canonical), laboratory_.interpretationVersion});
        ids.push_back(submission.run.id);
        cached.push_back(submission.origin == db::RunOrigin::cached);
        if (submission.origin == db::RunOrigin::created) wake_();
    }
    auto runs = waitFor(ids, cancelled, progress);
    for (std::size_t k = 0; k < runs.size(); ++k)
        runs[k].fromCache = cached[k];
    return runs;
}

std::vector<BrokeredRun> RunBroker::waitFor(
    const std::vector<std::int64_t>& runIds, const std::function<bool()>& cancelled,
    const std::function<void(std::size_t, std::size_t)>& progress) {
    std::vector<BrokeredRun> runs(runIds.size());
    std::vector<bool> done(runIds.size(), false);
    std::size_t finished = 0;
    bool cancelling = false;
    // The store is the queue and the record: polling it works whatever process runs the runs.
    for (;;) {
        for (std::size_t k = 0; k < runIds.size(); ++k) {
            if (done[k]) continue;
            auto record = store_.getRun(runIds[k]);
            if (!record) {
                done[k] = true;
                ++finished;
                continue;
            }
            if (db::isFinished(record->status)) {
                runs[k].run = std::move(*record);
                done[k] = true;
                ++finished;
            }
        }
        if (progress) progress(finished, runIds.size());
        if (finished == runIds.size()) return runs;
        if (!cancelling && cancelled && cancelled()) {
            cancelling = true;
            for (std::size_t k = 0; k < runIds.size(); ++k)
                if (!done[k]) store_.cancelRun(runIds[k]);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
}

}  // namespace graincal::service
