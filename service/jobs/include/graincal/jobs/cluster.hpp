#pragma once
// graincal over MPI: `mpirun -np N graincal sweep|calibrate|serve ...` (or srun). Rank 0 does
// what the command does alone (owns the store and, for serve, the port, consults the cache, runs
// runs on its own `--workers` threads) and also hands runs to the other ranks' slots as they free
// up (`--workers` each); they run them and send back the results, which rank 0 stores exactly as
// it stores its own. A rank that dies or hangs loses only its run, handed out again once the rank
// has been silent for the run timeout. Built without MPI (CMake GRAINCAL_MPI off), every command
// works as before and refuses to start under an MPI launcher rather than run N copies at once.

#include <chrono>
#include <memory>
#include <stdexcept>

#include "graincal/jobs/run_backend.hpp"

namespace graincal::service {

/// Workers beyond a pool's own threads: the other ranks' slots.
struct RemoteWorkers {
    int count = 0;  ///< pool threads to give them, one per slot
    LabRunner run;  ///< runs a spec on a free slot; called from `count` threads at once
};

class ClusterError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class Cluster {
  public:
    /// The MPI job this process belongs to, or null when no MPI launcher started it. Throws
    /// ClusterError when one did but this graincal was built without MPI, or MPI fails to start.
    static std::unique_ptr<Cluster> joinIfLaunched();
    ~Cluster();
    Cluster(const Cluster&) = delete;
    Cluster& operator=(const Cluster&) = delete;

    int rank() const;
    int size() const;

    /// Rank 0: the other ranks' slots, once each has said how many it has. A run with no live
    /// rank left to take it runs on `local`. Call once.
    RemoteWorkers remoteWorkers(std::chrono::milliseconds runTimeout, LabRunner local);
    /// Every other rank: runs what rank 0 hands out, `slots` at a time, until it says stop.
    void serveRuns(const LabRunner& laboratory, int slots);
    /// Rank 0, after its pool has drained: stops the other ranks and returns, or, when a rank
    /// was lost (a hung one would never finish), ends the whole job now with this exit code.
    void finish(int exitCode);

  private:
    struct Impl;
    explicit Cluster(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace graincal::service
