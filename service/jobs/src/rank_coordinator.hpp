#pragma once
// Rank 0's side of the MPI backend: the other ranks' run slots, offered to the worker pool as
// a laboratory runner. A pool thread that claimed a run from the store calls run(); it hands the
// spec to a free slot of a live rank and, on that thread, does for the remote run what it does
// for a local one: it passes progress on, answers the packing hooks from the store, forwards a
// cancellation, and returns the result for the pool to store. So the store, the cache and every
// outcome stay rank 0's, decided by the same code as a run on its own threads.
//
// Scheduling is dynamic: the pool has one thread per remote slot and each claims the next run as
// soon as its own finished, so a rank gets a new run the moment it frees a slot.
//
// Faults: each rank says it is alive every second. A rank with a run that has not been heard
// from for `runTimeout` is given up: its runs are handed to other ranks (or, with none left, run
// on this process's own laboratory), and it is given nothing more. A late word from it is
// dropped, so no run is stored twice. A hung rank never reaches MPI_Finalize: lostRanks() tells
// the caller to end the job with an abort instead.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "graincal/jobs/run_backend.hpp"
#include "mpi_session.hpp"

namespace graincal::service::ranks {

class Coordinator {
  public:
    /// Waits (up to a minute) for every other rank to say how many slots it has. `local` runs a
    /// run when no rank is left to take it.
    Coordinator(mpi::Session& session, std::chrono::milliseconds runTimeout, LabRunner local);
    /// Tells every live rank to stop, and stops talking.
    ~Coordinator();
    Coordinator(const Coordinator&) = delete;
    Coordinator& operator=(const Coordinator&) = delete;

    /// The remote slots, all ranks together.
    int slots() const { return slots_; }
    /// A LabRunner: runs the spec on a remote slot; callable from many threads at once.
    nlohmann::json run(const nlohmann::json& spec, const lab::LabHooks& hooks);
    /// Ranks given up (dead or hung).
    int lostRanks() const;

  private:
    struct Ticket;
    struct Rank {
        int slots = 0;
        int busy = 0;
        bool lost = false;
        std::chrono::steady_clock::time_point lastHeard;
    };

    void communicate();
    void route(mpi::Message message);
    void giveUpSilentRanks();
    int acquireSlot(std::unique_lock<std::mutex>& lock);
    void post(int destination, int tag, const nlohmann::json& message);

    mpi::Session& session_;
    std::chrono::milliseconds runTimeout_;
    LabRunner local_;
    int slots_ = 0;

    mutable std::mutex mutex_;
    std::condition_variable changed_;  // a slot freed, a message for a ticket, a rank lost
    std::vector<Rank> ranks_;          // indexed by rank; rank 0 unused
    std::map<std::int64_t, Ticket*> tickets_;
    std::int64_t nextTicket_ = 1;
    struct Outgoing {
        int destination;
        int tag;
        std::string bytes;
    };
    std::deque<Outgoing> outgoing_;
    bool stopping_ = false;
    std::thread communication_;
};

}  // namespace graincal::service::ranks
