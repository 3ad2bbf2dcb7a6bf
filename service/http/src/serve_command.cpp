#include "graincal/http/serve_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "graincal/http/server.hpp"
#include "graincal/jobs/cluster.hpp"
#include "graincal/jobs/log.hpp"
#include "graincal/jobs/store_refusal.hpp"

namespace graincal::service {
namespace {

// SIGINT and SIGTERM are blocked in every thread and taken synchronously with sigwait, so the
// drain runs as ordinary code on the main thread instead of inside a signal handler.
class ShutdownSignals {
  public:
    ShutdownSignals() {
        sigemptyset(&signals_);
        sigaddset(&signals_, SIGINT);
        sigaddset(&signals_, SIGTERM);
        pthread_sigmask(SIG_BLOCK, &signals_, &previous_);
    }
    ~ShutdownSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
    ShutdownSignals(const ShutdownSignals&) = delete;
    ShutdownSignals& operator=(const ShutdownSignals&) = delete;

    int wait() const {
        int received = 0;
        sigwait(&signals_, &received);
        return received;
    }

    // A second signal during the drain means "now": the store is consistent at every commit,
    // and whatever was running is re-queued at the next start.
    void exitOnSecondSignal() const {
        std::thread([signals = signals_] {
            int received = 0;
            sigwait(&signals, &received);
            logLine("second signal: exiting without waiting for runs");
            std::_Exit(1);
        }).detach();
    }

  private:
    sigset_t signals_{};
    sigset_t previous_{};
};

// Under mpirun every rank but 0 only runs what rank 0 hands out; rank 0 serves, with the other
// ranks' slots in its pool. The signals are blocked first, so that MPI's own threads inherit the
// mask and a SIGTERM reaches the drain instead of ending the process.
void serve(ServerOptions options, const RunBackend& laboratory,
           std::chrono::milliseconds rankSilence) {
    const ShutdownSignals signals;
    std::unique_ptr<Cluster> cluster;
    try {
        cluster = Cluster::joinIfLaunched();
    } catch (const ClusterError& error) {
        std::cerr << "graincal serve: " << error.what() << "\n";
        throw CLI::RuntimeError(1);
    }
    if (cluster && cluster->rank() != 0) {
        cluster->serveRuns(laboratory.run,
                           options.workers > 0
                               ? options.workers
                               : int(std::max(1u, std::thread::hardware_concurrency())));
        return;
    }
    if (cluster) options.remoteWorkers = cluster->remoteWorkers(rankSilence, laboratory.run);
    const int remoteSlots = options.remoteWorkers.count;
    const std::string databasePath = options.databasePath.string();
    Server server(std::move(options), laboratory);
    try {
        server.start();
    } catch (const db::StoreError& error) {
        std::cerr << "graincal serve: " << storeRefusalMessage(error, databasePath) << "\n";
        if (cluster) cluster->finish(storeRefusalExitCode(error));
        throw CLI::RuntimeError(storeRefusalExitCode(error));
    } catch (const std::exception& error) {
        std::cerr << "graincal serve: " << error.what() << "\n";
        throw CLI::RuntimeError(1);
    }
    std::cout << "graincal serving on " << server.url() << " (database "
              << server.options().databasePath.string() << ", " << server.workerCount()
              << (server.workerCount() == 1 ? " worker" : " workers");
    if (cluster) {
        std::cout << " and " << remoteSlots << " on " << cluster->size() - 1
                  << (cluster->size() == 2 ? " other rank" : " other ranks");
    }
    std::cout << ")" << std::endl;
    const int received = signals.wait();
    logLine(std::string(received == SIGINT ? "SIGINT" : "SIGTERM") +
            ": finishing running runs (a second signal exits at once)");
    signals.exitOnSecondSignal();
    server.stop();
    if (cluster) cluster->finish(0);
    logLine("stopped");
}

}  // namespace

void addServeCommand(CLI::App& app, RunBackend laboratory) {
    CLI::App* command =
        app.add_subcommand("serve", "Serve the HTTP API, the job queue and the page");
    auto options = std::make_shared<ServerOptions>();
    auto token = std::make_shared<std::string>();
    auto graceSeconds = std::make_shared<double>(30.0);
    auto rankSilenceSeconds = std::make_shared<double>(60.0);
    auto runTimeoutSeconds = std::make_shared<double>(0.0);
    auto webRoot = std::make_shared<std::string>();
    options->databasePath = "./" + std::string(db::kDefaultDatabasePath);

    command->add_option("--host", options->host, "Address to listen on")->capture_default_str();
    command->add_option("--port", options->port, "Port to listen on (0 picks a free one)")
        ->capture_default_str()
        ->check(CLI::Range(0, 65535));
    command->add_option("--db", options->databasePath, "SQLite database file")
        ->capture_default_str();
    command->add_option("--workers", options->workers, "Runs at a time (default: hardware cores)")
        ->check(CLI::PositiveNumber);
    command
        ->add_option("--token", *token,
                     "Bearer token every POST and DELETE must carry; required off loopback")
        ->envname("GRAINCAL_TOKEN");
    command->add_option("--queue-limit", options->queueLimit, "Most runs waiting in the queue")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command->add_option("--web", *webRoot, "Static files of the page (default ./web/dist if any)");
    command
        ->add_option("--grace-seconds", *graceSeconds,
                     "On SIGTERM, how long running runs may finish before going back to the queue")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    command
        ->add_option("--rank-silence", *rankSilenceSeconds,
                     "Under mpirun: a rank silent this long with a run is given up and its run "
                     "handed out again (seconds)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command
        ->add_option("--run-timeout", *runTimeoutSeconds,
                     "Most wall time one run may take before it is stopped and fails with "
                     "reason_code timeout (seconds; default: from the spec's step budget)")
        ->check(CLI::PositiveNumber);

    command->callback([options, token, graceSeconds, rankSilenceSeconds, runTimeoutSeconds, webRoot,
                       laboratory = std::move(laboratory)] {
        ServerOptions chosen = *options;
        if (!token->empty()) chosen.token = *token;
        chosen.shutdownGrace =
            std::chrono::milliseconds(static_cast<long long>(*graceSeconds * 1000));
        if (!webRoot->empty()) {
            chosen.webRoot = *webRoot;
        } else if (std::filesystem::is_directory("./web/dist")) {
            chosen.webRoot = "./web/dist";
        }
        serve(std::move(chosen),
              *runTimeoutSeconds > 0
                  ? withWallTimeLimit(laboratory, std::chrono::milliseconds(static_cast<long long>(
                                                      *runTimeoutSeconds * 1000)))
                  : laboratory,
              std::chrono::milliseconds(static_cast<long long>(*rankSilenceSeconds * 1000)));
    });
}

}  // namespace graincal::service
