#pragma once
// Folder map — service/http/, the HTTP service: router, the API's handlers (*_api.cpp), the page's
// static files and `graincal serve`. It may include service/jobs/, service/export/, contract/ (the
// OpenAPI document) and below; only app/ includes it.
//
// The graincal HTTP service: a JSON API over the store, a bounded pool of workers that run the
// laboratory on queued runs, as many study threads that follow sweeps and calibrations, and the
// web page's static files. One Server owns one database file; it is the only process expected
// to run workers on that file.
//
// Life cycle. start() opens the store, puts runs a crash left `running` back in the queue,
// fails calibrations a crash left running and queues again the studies left unfinished (see
// sweeps_api.hpp, calibrations_api.hpp), starts the workers and the studies and listens.
// stop() drains: it stops accepting requests, cancels running calibrations and stops following
// sweeps, lets running runs finish for up to the grace period, then cancels the rest back to
// `queued`, so the next start runs them again. The destructor stops a started server.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "graincal/jobs/cluster.hpp"
#include "graincal/jobs/run_backend.hpp"
#include "graincal/store/store.hpp"

namespace graincal::service {

/// The server cannot start: it refuses its options or cannot bind.
class ServerError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct ServerOptions {
    std::string host = "127.0.0.1";
    int port = 8080;  ///< 0 picks a free port; port() tells which
    std::filesystem::path databasePath = std::string(db::kDefaultDatabasePath);
    int workers = 0;  ///< runs at a time; 0 means one per hardware core
    /// When set, every POST and DELETE must carry `Authorization: Bearer <token>`. Binding to
    /// anything but loopback requires one.
    std::optional<std::string> token;
    std::int64_t queueLimit = 1000;  ///< POST /api/runs answers 429 while this many are queued
    std::optional<std::filesystem::path> webRoot;     ///< static files of the page, served at /
    std::size_t maxBodyBytes = 1 << 20;               ///< larger request bodies get 413
    std::chrono::milliseconds progressInterval{500};  ///< least time between progress writes
    std::chrono::milliseconds shutdownGrace{30000};   ///< how long stop() lets runs finish
    /// How long a write waits for another connection's lock, in SQLite and then in the store's
    /// retries (db::StoreOptions); past both a POST answers 503 with Retry-After.
    std::chrono::milliseconds storeBusyTimeout{5000};
    std::chrono::milliseconds storeBusyRetryBudget{30000};
    /// Connections served at once; 0 means 4 per hardware core, at least 8. Each kept-alive
    /// connection holds one while it idles (2 s at most); more threads than cores only add
    /// contention to the latency tail.
    int httpThreads = 0;
    /// Under mpirun on rank 0: the other ranks' slots, workers of the pool beside its own.
    RemoteWorkers remoteWorkers;
};

class Server {
  public:
    explicit Server(ServerOptions options, RunBackend laboratory = demRunBackend());
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    /// Opens the database, re-queues interrupted runs, starts the workers and listens. Returns
    /// the port. Throws ServerError (or db::StoreError for an unusable database file).
    int start();
    /// Drains as described above; returns once every worker has stopped. Safe to call twice.
    void stop();

    int port() const;
    std::string url() const;  ///< e.g. "http://127.0.0.1:8080/"
    int workerCount() const;
    const ServerOptions& options() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace graincal::service
