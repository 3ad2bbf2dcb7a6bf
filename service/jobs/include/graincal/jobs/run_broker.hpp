#pragma once
// "Get me these runs": what sweeps and calibrations ask for. Each spec goes through the store's
// queue like a POST /api/runs — a finished identical run is answered from the cache, an identical
// queued or running one is joined — and the broker waits until every one has finished. The runs
// themselves are done by workers: the server's pool, or the broker's own on the command line. So
// every DEM run a calibration causes is stored, cached and visible in /api/runs.

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "graincal/jobs/cluster.hpp"
#include "graincal/jobs/run_backend.hpp"
#include "graincal/store/store.hpp"

namespace graincal::service {

struct BrokeredRun {
    db::RunRecord run;       ///< finished (ok, failed or cancelled), with its result
    bool fromCache = false;  ///< answered by a run that had already finished
};

class RunBroker {
  public:
    /// Sharing a server's workers: `wake` tells them a run was queued.
    RunBroker(db::Store& store, const RunBackend& laboratory, std::function<void()> wake);
    /// With workers of its own (the command line): `workers` threads, and one more per remote
    /// slot; they drain when the broker goes.
    static std::unique_ptr<RunBroker> withOwnWorkers(db::Store& store, const RunBackend& laboratory,
                                                     int workers, RemoteWorkers remote = {});
    ~RunBroker();
    RunBroker(const RunBroker&) = delete;
    RunBroker& operator=(const RunBroker&) = delete;

    /// Canonicalises and submits every spec, then waits for all of them. When `cancelled` turns
    /// true the runs still pending are cancelled and returned as they end. `progress` hears how
    /// many have finished. Throws contract::SpecError for a spec the laboratory refuses.
    std::vector<BrokeredRun> runAll(
        const std::vector<nlohmann::json>& specs, const std::function<bool()>& cancelled = {},
        const std::function<void(std::size_t, std::size_t)>& progress = {});

    /// Waits for runs already submitted (a sweep's, created in one transaction).
    std::vector<BrokeredRun> waitFor(
        const std::vector<std::int64_t>& runIds, const std::function<bool()>& cancelled = {},
        const std::function<void(std::size_t, std::size_t)>& progress = {});

    db::Store& store() { return store_; }
    const RunBackend& laboratory() const { return laboratory_; }
    void wake() const { wake_(); }

  private:
    struct OwnWorkers;
    db::Store& store_;
    const RunBackend& laboratory_;
    std::function<void()> wake_;
    std::unique_ptr<OwnWorkers> own_;
};

}  // namespace graincal::service
