#include "graincal/http/server.hpp"

#include <httplib.h>

#include <sys/socket.h>

#include <atomic>
#include <thread>

#include "access_control.hpp"
#include "calibrations_api.hpp"
#include "correlations_api.hpp"
#include "graincal/jobs/log.hpp"
#include "graincal/jobs/run_broker.hpp"
#include "graincal/jobs/study_queue.hpp"
#include "graincal/jobs/worker_pool.hpp"
#include "json_response.hpp"
#include "material_api.hpp"
#include "request_gate.hpp"
#include "router.hpp"
#include "run_admission.hpp"
#include "runs_api.hpp"
#include "soil_reports_api.hpp"
#include "static_files.hpp"
#include "sweep_measurements_api.hpp"
#include "sweeps_api.hpp"
#include "system_api.hpp"

namespace graincal::service {
namespace {

// Handler threads read through the store's reader pool; a few more readers than the default
// keep concurrent GETs from queueing on it.
constexpr int kReaderConnections = 8;
// Idle keep-alive connections hold a handler thread; letting them go sooner keeps threads free.
constexpr time_t kKeepAliveSeconds = 2;

void checkOptions(const ServerOptions& options) {
    if (options.token && options.token->empty()) throw ServerError("the token must not be empty");
    if (!isLoopbackHost(options.host) && !options.token) {
        throw ServerError("binding to " + options.host +
                          " opens the API beyond this machine; give a token (--token or "
                          "GRAINCAL_TOKEN) so that only its holders can change anything");
    }
    if (options.port < 0 || options.port > 65535) {
        throw ServerError("the port must be 0 to 65535, got " + std::to_string(options.port));
    }
    if (options.workers < 0) throw ServerError("the number of workers cannot be negative");
    if (options.queueLimit < 1) throw ServerError("the queue limit must be at least 1");
    if (options.httpThreads < 0) throw ServerError("the number of HTTP threads cannot be negative");
}

int hardwareCores() {
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// Debian's cpp-httplib is compiled with a listen backlog of 5: fifty clients connecting at once
// overflow it, and each dropped connection waits a full second for its SYN to be retransmitted.
// Linux lets a listening socket be listened on again with a wider backlog.
class HttpServer : public httplib::Server {
  public:
    void widenBacklog() { ::listen(svr_sock_, SOMAXCONN); }
};

}  // namespace

struct Server::Impl {
    ServerOptions options;
    RunBackend laboratory;
    int workers = 0;
    int port = 0;

    // Declared in dependency order, so that destruction stops the studies before the workers
    // and both before the store.
    std::unique_ptr<db::Store> store;
    std::unique_ptr<WorkerPool> pool;
    std::unique_ptr<RunBroker> broker;
    std::unique_ptr<StudyQueue> studies;
    std::unique_ptr<RunAdmission> admission;
    std::unique_ptr<RunsApi> runs;
    std::unique_ptr<SweepsApi> sweeps;
    std::unique_ptr<CorrelationsApi> correlations;
    std::unique_ptr<CalibrationsApi> calibrations;
    std::unique_ptr<MaterialApi> material;
    std::unique_ptr<SweepMeasurementsApi> sweepMeasurements;
    std::unique_ptr<SoilReportsApi> soilReports;
    std::unique_ptr<SystemApi> system;
    std::unique_ptr<StaticFiles> staticFiles;
    Router router;
    std::unique_ptr<RequestGate> gate;
    HttpServer http;
    std::thread listener;
    std::atomic<bool> listenerDone{false};
    bool started = false;
    bool stopped = false;

    void buildRoutes();
    void configureHttp();
    void bind();
    void listen();
};

void Server::Impl::buildRoutes() {
    admission = std::make_unique<RunAdmission>(*store, options.queueLimit);
    runs = std::make_unique<RunsApi>(*store, *pool, laboratory, *admission);
    sweeps = std::make_unique<SweepsApi>(*store, *broker, *studies, *admission);
    correlations = std::make_unique<CorrelationsApi>(*store);
    calibrations = std::make_unique<CalibrationsApi>(*store, *broker, *studies);
    material = std::make_unique<MaterialApi>(*store);
    sweepMeasurements = std::make_unique<SweepMeasurementsApi>(*store);
    soilReports = std::make_unique<SoilReportsApi>(*store, *broker, *studies, *admission);
    system = std::make_unique<SystemApi>(*store, *pool, laboratory);
    runs->addRoutes(router);
    sweeps->addRoutes(router);
    correlations->addRoutes(router);
    calibrations->addRoutes(router);
    material->addRoutes(router);
    sweepMeasurements->addRoutes(router);
    soilReports->addRoutes(router);
    system->addRoutes(router);
    router.setFallback([this](const httplib::Request& request, httplib::Response& response) {
        staticFiles->serve(request, response);
    });
    gate = std::make_unique<RequestGate>(router, isLoopbackHost(options.host), options.token);
}

void Server::Impl::configureHttp() {
    const int threads =
        options.httpThreads > 0 ? options.httpThreads : std::max(8, 4 * hardwareCores());
    http.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
    http.set_payload_max_length(options.maxBodyBytes);
    http.set_keep_alive_timeout(kKeepAliveSeconds);
    // Headers and body go out in two writes; without this, Nagle's algorithm and delayed ACKs
    // hold the second one back for tens of milliseconds on kept-alive connections.
    http.set_tcp_nodelay(true);
    http.set_pre_routing_handler([](const httplib::Request& request, httplib::Response& response) {
        return refuseUnboundedBody(request, response) ? httplib::Server::HandlerResponse::Handled
                                                      : httplib::Server::HandlerResponse::Unhandled;
    });
    const auto handle = [this](const httplib::Request& request, httplib::Response& response) {
        gate->handle(request, response);
    };
    // Every method reaches the gate, which does its own routing (404 and 405 included).
    const std::string everything = ".*";
    http.Get(everything, handle);
    http.Post(everything, handle);
    http.Put(everything, handle);
    http.Patch(everything, handle);
    http.Delete(everything, handle);
    http.Options(everything, handle);
    const std::size_t maxBodyBytes = options.maxBodyBytes;
    http.set_error_handler(httplib::Server::HandlerWithResponse(
        [maxBodyBytes](const httplib::Request&, httplib::Response& response) {
            if (!response.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
            sendError(response, response.status,
                      transportErrorMessage(response.status, maxBodyBytes));
            return httplib::Server::HandlerResponse::Handled;
        }));
}

void Server::Impl::bind() {
    if (options.port == 0) {
        port = http.bind_to_any_port(options.host);
    } else {
        port = http.bind_to_port(options.host, options.port) ? options.port : -1;
    }
    if (port <= 0) {
        throw ServerError("cannot listen on " + options.host + ":" + std::to_string(options.port) +
                          " (in use, or not an address of this machine)");
    }
    http.widenBacklog();
}

void Server::Impl::listen() {
    listener = std::thread([this] {
        http.listen_after_bind();
        listenerDone = true;
    });
    // stop() only reaches a server that is already in its accept loop.
    while (!http.is_running() && !listenerDone)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

Server::Server(ServerOptions options, RunBackend laboratory) : impl_(std::make_unique<Impl>()) {
    impl_->options = std::move(options);
    impl_->laboratory = std::move(laboratory);
}

Server::~Server() {
    stop();
}

int Server::start() {
    Impl& impl = *impl_;
    if (impl.started) throw ServerError("the server was already started");
    checkOptions(impl.options);
    impl.workers = impl.options.workers > 0 ? impl.options.workers : hardwareCores();
    impl.staticFiles = std::make_unique<StaticFiles>(impl.options.webRoot);
    impl.store = std::make_unique<db::Store>(
        impl.options.databasePath,
        db::StoreOptions{.busyTimeout = impl.options.storeBusyTimeout,
                         .busyRetryBudget = impl.options.storeBusyRetryBudget,
                         .readerConnections = kReaderConnections});
    // Outcomes the last process could not record are committed by the first write, before the
    // re-queueing, so their runs are not run again.
    const std::int64_t keptAtOpen = impl.store->health().unrecordedRuns;
    if (const std::int64_t requeued = impl.store->requeueInterruptedRuns(); requeued > 0) {
        logLine("runs interrupted earlier, back in the queue (each says so in requeue_reason): " +
                std::to_string(requeued));
    }
    if (keptAtOpen > 0) {
        const std::int64_t left = impl.store->health().unrecordedRuns;
        logLine("outcomes the last process kept in " + impl.store->health().spillFile.string() +
                ": " + std::to_string(keptAtOpen - left) + " recorded now, " +
                std::to_string(left) + " still waiting for the store to accept writes");
    }
    impl.pool =
        std::make_unique<WorkerPool>(*impl.store, impl.laboratory, impl.options.progressInterval);
    WorkerPool* pool = impl.pool.get();
    impl.broker =
        std::make_unique<RunBroker>(*impl.store, impl.laboratory, [pool] { pool->wake(); });
    // As many studies at once as workers: each mostly waits for runs, and more would only
    // queue more runs behind one another.
    impl.studies = std::make_unique<StudyQueue>(impl.workers,
                                                static_cast<std::size_t>(impl.options.queueLimit));
    impl.buildRoutes();
    // Studies the last process left unfinished wait in the queue until the threads start.
    impl.calibrations->resumeInterrupted();
    impl.sweeps->resumeUnfinished();
    impl.soilReports->resumeUnfinished();
    impl.configureHttp();
    impl.bind();
    impl.started = true;
    impl.pool->start(impl.workers);
    if (impl.options.remoteWorkers.count > 0) {
        impl.pool->addWorkers(impl.options.remoteWorkers.count, impl.options.remoteWorkers.run);
    }
    impl.studies->start();
    impl.listen();
    return impl.port;
}

void Server::stop() {
    Impl& impl = *impl_;
    if (!impl.started || impl.stopped) return;
    impl.stopped = true;
    // Stops accepting and waits for the requests in progress, so no handler touches the pool
    // or the store past this point.
    impl.http.stop();
    impl.listener.join();
    // Calibrations end cancelled and sweeps stop following before the workers drain: a
    // calibration waits for its cancelled runs to end, and only running workers end them.
    impl.studies->stop();
    impl.pool->drain(impl.options.shutdownGrace);
    try {
        if (const std::int64_t requeued = impl.store->requeueInterruptedRuns(); requeued > 0) {
            logLine("unfinished runs, back in the queue for the next start: " +
                    std::to_string(requeued));
        }
    } catch (const std::exception& error) {
        // The next start re-queues them instead.
        logLine(std::string("re-queueing unfinished runs failed: ") + error.what());
    }
    if (const db::StoreHealth health = impl.store->health(); health.unrecordedRuns > 0) {
        logLine("stopping with " + std::to_string(health.unrecordedRuns) +
                " finished runs not recorded (" + health.message + "); they are in " +
                health.spillFile.string() +
                " where the disk allowed, recorded at the next start, and re-queued otherwise");
    }
}

int Server::port() const {
    return impl_->port;
}

std::string Server::url() const {
    const std::string& host = impl_->options.host;
    const bool ipv6 = host.find(':') != std::string::npos && !host.starts_with('[');
    return "http://" + (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(impl_->port) + "/";
}

int Server::workerCount() const {
    return impl_->workers;
}

const ServerOptions& Server::options() const {
    return impl_->options;
}

}  // namespace graincal::service
