// graincal sweep and graincal calibrate: studies of many DEM runs, on workers of their own over
// the store. Like `graincal serve`, they own the database while they run (at start they put back
// in the queue any run a crash left running), so one of them or a server, not both, at a time.
// Under mpirun, rank 0 does all of that with the other ranks' slots as more workers
// (graincal/server/cluster.hpp), and the other ranks only run what it hands them.
//
// A sweep killed on the way (a node lost, a wall-time limit) resumes when the same command runs
// again: the store's unfinished sweep with the same request is taken up, its finished runs are
// kept and the interrupted ones run again. A calibration run again finds its DEM runs cached.
#include "command_files.hpp"
#include "commands.hpp"
#include "graincal/jobs/cluster.hpp"
#include "graincal/jobs/run_backend.hpp"
#include "graincal/jobs/store_refusal.hpp"
#include "graincal/jobs/studies.hpp"
#include "graincal/lab/runner.hpp"
#include "subcommand.hpp"

#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

namespace graincal::cli {

namespace {

struct StudyOptions {
    std::string request;
    std::string out;
    std::string database = "data/graincal.sqlite";
    int workers = int(std::max(1u, std::thread::hardware_concurrency()));
    double rankSilenceSeconds = 60;
    double runTimeoutSeconds = 0;  // 0: the laboratory's own limit, from the spec's step budget
    // soil-report only: the parameters as CSV and as PLAXIS's dialog names them.
    std::string csv;
    std::string plaxis;
};

void addStudyOptions(CLI::App* command, StudyOptions& options, const std::string& what) {
    command->add_option("request", options.request, what + " (JSON), or - for stdin")->required();
    command->add_option("--out", options.out, "Write the result JSON here (default: stdout)");
    command->add_option("--db", options.database, "SQLite store (runs are cached there)")
        ->capture_default_str();
    command->add_option("--workers", options.workers, "DEM runs at a time (per rank under mpirun)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    command
        ->add_option("--rank-silence", options.rankSilenceSeconds,
                     "Under mpirun: a rank silent this long with a run is given up and its run "
                     "handed out again (seconds)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    command
        ->add_option("--run-timeout", options.runTimeoutSeconds,
                     "Most wall time one run may take before it is stopped and fails with "
                     "reason_code timeout (seconds; default: from the spec's step budget)")
        ->check(CLI::PositiveNumber);
}

// The study's process: alone, or one rank of an MPI job. Only rank 0 goes on with the study
// (run()); the others serve runs until it is done. The broker, whose pool uses the remote
// slots, is gone by the time run() returns, so the ranks can be stopped.
template <class Study>
int runStudy(const StudyOptions& options, const service::RunBackend& laboratory, const char* name,
             Study study) {
    std::unique_ptr<service::Cluster> cluster;
    try {
        cluster = service::Cluster::joinIfLaunched();
    } catch (const service::ClusterError& e) {
        std::cerr << "graincal " << name << ": " << e.what() << "\n";
        return 1;
    }
    if (cluster && cluster->rank() != 0) {
        cluster->serveRuns(laboratory.run, options.workers);
        return 0;
    }
    service::RemoteWorkers remote;
    if (cluster) {
        remote = cluster->remoteWorkers(
            std::chrono::milliseconds(static_cast<long long>(options.rankSilenceSeconds * 1000)),
            laboratory.run);
    }
    const int exitCode = study(std::move(remote));
    if (cluster) cluster->finish(exitCode);
    return exitCode;
}

std::string workersText(const StudyOptions& options, const service::RemoteWorkers& remote) {
    std::string text = std::to_string(options.workers) + " workers";
    if (remote.count > 0) text += " and " + std::to_string(remote.count) + " on other ranks";
    return text;
}

// The newest sweep of this request that did not finish: a killed job's, to take up again.
std::optional<std::int64_t> unfinishedSweep(db::Store& store, const nlohmann::json& canonical) {
    const std::string request = canonical.dump();
    for (const auto& sweep : store.listSweeps({.limit = 100, .offset = 0}).items) {
        if (db::isFinished(sweep.status)) continue;
        if (sweep.specJson == request) return sweep.id;
    }
    return std::nullopt;
}

template <class Read>
auto readRequest(const std::string& path, Read read, const char* command)
    -> std::optional<decltype(read(nlohmann::json()))> {
    try {
        return read(readJsonFile(path));
    } catch (const contract::SpecError& e) {
        std::cerr << "graincal " << command << ": bad request at " << e.field() << ": "
                  << e.message() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "graincal " << command << ": " << e.what() << "\n";
    }
    return std::nullopt;
}

// The store, which the study owns while it runs: runs a crash left running go back in the queue.
// A store refused (damaged, newer, unwritable) is said on stderr, with its exit code in refusal.
std::optional<db::Store> openStudyStore(const StudyOptions& options, const char* command,
                                        int& refusal) {
    try {
        db::Store store(options.database);
        store.requeueInterruptedRuns();
        return store;
    } catch (const db::StoreError& error) {
        std::cerr << "graincal " << command << ": "
                  << service::storeRefusalMessage(error, options.database) << "\n";
        refusal = service::storeRefusalExitCode(error);
        return std::nullopt;
    }
}

// Hooks that say on stderr each time another of the study's runs has finished.
service::StudyHooks runsFinishedOnStderr() {
    service::StudyHooks hooks;
    hooks.progress = [shown = std::make_shared<std::size_t>(0)](const nlohmann::json& p) {
        const std::size_t done = p["runs_done"];
        if (done == *shown) return;
        *shown = done;
        std::cerr << "  " << done << " / " << p["runs_total"] << " runs finished\n";
    };
    return hooks;
}

int sweep(const StudyOptions& options, const calibration::SweepPlan& plan, db::Store& store,
          const service::RunBackend& laboratory, service::RemoteWorkers remote) {
    const std::string workers = workersText(options, remote);
    auto broker =
        service::RunBroker::withOwnWorkers(store, laboratory, options.workers, std::move(remote));
    std::int64_t id = 0;
    if (const auto unfinished = unfinishedSweep(store, plan.canonical)) {
        id = *unfinished;
        std::cerr << "graincal sweep: taking up sweep " << id << " where it stopped, on " << workers
                  << "\n";
        broker->wake();
    } else {
        std::cerr << "graincal sweep: " << plan.requests.size() << " runs on " << workers << "\n";
        id = service::createSweep(*broker, plan);
    }
    const service::StudyHooks hooks = runsFinishedOnStderr();
    const auto result = service::completeSweep(*broker, id, hooks);
    broker.reset();
    if (!writeJsonFile(options.out, result)) {
        std::cerr << "graincal sweep: cannot write " << options.out << "\n";
        return 1;
    }
    std::cerr << "graincal sweep: " << result["status"].get<std::string>() << ", "
              << result["correlations"].size() << " correlations fitted (sweep " << id << ")\n";
    return result["status"] == "ok" ? 0 : 1;
}

int calibrate(const StudyOptions& options, const calibration::CalibrationPlan& plan,
              db::Store& store, const service::RunBackend& laboratory,
              service::RemoteWorkers remote) {
    if (remote.count > 0) {
        std::cerr << "graincal calibrate: on " << workersText(options, remote) << "\n";
    }
    auto broker =
        service::RunBroker::withOwnWorkers(store, laboratory, options.workers, std::move(remote));
    const auto record = store.createCalibration(plan.canonical.dump());
    service::StudyHooks hooks;
    hooks.progress = [](const nlohmann::json& p) {
        std::cerr << "  " << p["phase"].get<std::string>() << ": " << p["runs_done"]
                  << " DEM runs, best verified error "
                  << (p["best_error"].is_number() ? p["best_error"].dump() : std::string("-"))
                  << "\n";
    };
    nlohmann::json answer;
    try {
        answer = service::runCalibration(*broker, record.id, plan, hooks);
        broker.reset();
    } catch (const std::exception& e) {
        std::cerr << "graincal calibrate: failed: " << e.what() << "\n";
        return 1;
    }
    if (!writeJsonFile(options.out, answer)) {
        std::cerr << "graincal calibrate: cannot write " << options.out << "\n";
        return 1;
    }
    std::cerr << "graincal calibrate: " << answer["status"].get<std::string>() << " after "
              << answer["runs_used"] << " DEM runs in " << answer["wall_seconds"] << " s\n"
              << answer["explanation"].get<std::string>() << "\n";
    return answer["status"] == "converged" ? 0 : 1;
}

bool writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
    return bool(out);
}

int soilReport(const StudyOptions& options, const calibration::SoilReportPlan& plan,
               db::Store& store, const service::RunBackend& laboratory,
               service::RemoteWorkers remote) {
    std::cerr << "graincal soil-report: " << plan.runs.size() << " runs (" << plan.seeds.size()
              << " packings: an oedometer and " << plan.confiningKPa.size()
              << " shear tests each) on " << workersText(options, remote) << "\n";
    auto broker =
        service::RunBroker::withOwnWorkers(store, laboratory, options.workers, std::move(remote));
    const service::StudyHooks hooks = runsFinishedOnStderr();
    nlohmann::json report;
    try {
        report = service::runSoilReport(*broker, plan, hooks);
        broker.reset();
    } catch (const contract::SpecError& e) {
        std::cerr << "graincal soil-report: refused at " << e.field() << ": " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "graincal soil-report: failed: " << e.what() << "\n";
        return 1;
    }
    if (!writeJsonFile(options.out, report)) {
        std::cerr << "graincal soil-report: cannot write " << options.out << "\n";
        return 1;
    }
    if (!options.csv.empty() && !writeText(options.csv, calibration::soilReportCsv(report))) {
        std::cerr << "graincal soil-report: cannot write " << options.csv << "\n";
        return 1;
    }
    if (!options.plaxis.empty() &&
        !writeText(options.plaxis, calibration::soilReportPlaxisTable(report))) {
        std::cerr << "graincal soil-report: cannot write " << options.plaxis << "\n";
        return 1;
    }
    std::cerr << "graincal soil-report: " << report["status"].get<std::string>() << " in "
              << report["wall_seconds"] << " s (" << report["runs_from_cache"]
              << " runs from the cache)\n"
              << calibration::soilReportPlaxisTable(report);
    for (const auto& problem : report["problems"])
        std::cerr << "  problem: " << problem.get<std::string>() << "\n";
    return report["status"] == "ok" ? 0 : 1;
}

// sweep and calibrate: the same options and the same process around a different study, which
// rank 0 starts from the request `read` reads and the store: 2 for a bad request, the store's
// refusal code for a store it cannot open.
template <class Read, class Plan>
Subcommand<StudyOptions> addStudyCommand(CLI::App& app, int& exitCode,
                                         const service::RunBackend& laboratory,
                                         const std::string& name, const std::string& description,
                                         const std::string& request, Read read,
                                         int (*study)(const StudyOptions&, const Plan&, db::Store&,
                                                      const service::RunBackend&,
                                                      service::RemoteWorkers)) {
    const auto added = addSubcommand<StudyOptions>(
        app, exitCode, name, description,
        [laboratory, name, read, study](const StudyOptions& options) {
            const service::RunBackend limited =
                options.runTimeoutSeconds > 0
                    ? service::withWallTimeLimit(
                          laboratory, std::chrono::milliseconds(
                                          static_cast<long long>(options.runTimeoutSeconds * 1000)))
                    : laboratory;
            return runStudy(options, limited, name.c_str(), [&](service::RemoteWorkers remote) {
                const std::optional<Plan> plan = readRequest(options.request, read, name.c_str());
                if (!plan) return 2;
                int refusal = 1;
                std::optional<db::Store> store = openStudyStore(options, name.c_str(), refusal);
                if (!store) return refusal;
                return study(options, *plan, *store, limited, std::move(remote));
            });
        });
    addStudyOptions(added.command, *added.options, request);
    return added;
}

}  // namespace

void addSweepCommand(CLI::App& app, int& exitCode, service::RunBackend laboratory) {
    addStudyCommand(app, exitCode, laboratory, "sweep",
                    "Run a lab spec over a design of particle parameters (grid or Latin "
                    "hypercube) and fit the micro-macro correlations",
                    "The sweep: a lab spec plus a \"design\"", calibration::readSweepSpec, sweep);
}

void addCalibrateCommand(CLI::App& app, int& exitCode, service::RunBackend laboratory) {
    addStudyCommand(app, exitCode, laboratory, "calibrate",
                    "Find particle parameters whose DEM tests reproduce target soil properties "
                    "(friction angle, Young's modulus, Poisson's ratio)",
                    "The targets, sample, bounds and budget", calibration::readCalibrationSpec,
                    calibrate);
}

void addSoilReportCommand(CLI::App& app, int& exitCode, service::RunBackend laboratory) {
    const auto added = addStudyCommand(
        app, exitCode, laboratory, "soil-report",
        "Run the Hardening Soil campaign of one sample (shear tests at several confining "
        "stresses and an oedometer, on several packings) and report E50ref, m, Eoedref, Eurref, "
        "nu_ur, phi', c', psi, R_f and K0nc with their standard errors",
        "The shear test (a biaxial or triaxial lab spec), replicates, p_ref_kPa",
        calibration::readSoilReportRequest, soilReport);
    added.command->add_option("--csv", added.options->csv, "Write the parameters as CSV here");
    added.command->add_option("--plaxis", added.options->plaxis,
                              "Write the parameters as PLAXIS's Hardening Soil dialog names "
                              "them (tab-separated) here");
}

}  // namespace graincal::cli
