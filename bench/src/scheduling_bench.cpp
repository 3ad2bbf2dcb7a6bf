// Every run goes the whole way a DEM run goes — submitted to the store, claimed by a worker,
// handed to a slot (a thread here, or another rank's under mpirun), its result stored — but the
// laboratory returns at once, so the time per run is the scheduling's alone. Each slot does one
// run at a time, so wall time × slots / runs is what each run costs a slot beyond its DEM time.
#include "graincal/bench/scheduling_bench.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>

#include "graincal/jobs/cluster.hpp"
#include "graincal/jobs/run_broker.hpp"
#include "graincal/store/store.hpp"

namespace graincal::bench {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

service::RunBackend instantRunBackend() {
    return {
        .canonicalSpec = [](const json& spec) { return spec; },
        .testKind = [](const json&) { return std::string("packing"); },
        .engineVersion = "scheduling-bench",
        .interpretationVersion = "scheduling-bench",
        .run = [](const json& spec, const lab::LabHooks&) -> json {
            return {{"status", "ok"}, {"index", spec.at("index")}};
        },
    };
}

}  // namespace

std::optional<json> schedulingBench(const SchedulingBenchOptions& options) {
    const int runs = options.runs, workers = options.workers;
    const service::RunBackend laboratory = instantRunBackend();
    const auto cluster = service::Cluster::joinIfLaunched();
    if (cluster && cluster->rank() != 0) {
        cluster->serveRuns(laboratory.run, workers);
        return std::nullopt;
    }
    const auto folder = std::filesystem::temp_directory_path() /
                        ("graincal-scheduling-" + std::to_string(std::random_device()()));
    std::filesystem::create_directories(folder);
    json out;
    {
        db::Store store(folder / "bench.sqlite");
        service::RemoteWorkers remote;
        if (cluster) remote = cluster->remoteWorkers(std::chrono::seconds(60), laboratory.run);
        const int slots = workers + remote.count;
        auto broker = service::RunBroker::withOwnWorkers(store, laboratory, workers, remote);
        std::vector<json> specs;
        for (int index = 0; index < runs; ++index)
            specs.push_back({{"index", index}});
        const Clock::time_point started = Clock::now();
        const auto finished = broker->runAll(specs);
        const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
        broker.reset();
        int ok = 0;
        for (const auto& run : finished)
            ok += run.run.status == db::JobStatus::ok ? 1 : 0;
        out = {{"runs", runs},
               {"runs_ok", ok},
               {"ranks", cluster ? cluster->size() : 1},
               {"slots", slots},
               {"wall_seconds", seconds},
               {"runs_per_second", runs / seconds},
               {"overhead_ms_per_run_per_slot", 1000.0 * seconds * slots / runs}};
        if (cluster) cluster->finish(0);
    }
    std::filesystem::remove_all(folder);
    return out;
}

}  // namespace graincal::bench
