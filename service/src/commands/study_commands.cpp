// graincal sweep and graincal calibrate: studies of many DEM runs, on workers of their own over
// the store. Like `graincal serve`, they own the database while they run (at start they put back
// in the queue any run a crash left running), so one of them or a server, not both, at a time.
#include "commands.hpp"
#include "graincal/server/laboratory.hpp"
#include "graincal/server/studies.hpp"
#include "graincal/service/lab_runner.hpp"
#include "json_file.hpp"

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
};

void addStudyOptions(CLI::App* command, StudyOptions& options, const std::string& what) {
    command->add_option("request", options.request, what + " (JSON), or - for stdin")->required();
    command->add_option("--out", options.out, "Write the result JSON here (default: stdout)");
    command->add_option("--db", options.database, "SQLite store (runs are cached there)")
        ->capture_default_str();
    command->add_option("--workers", options.workers, "DEM runs at a time")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
}

template <class Read>
auto readRequest(const std::string& path, Read read, const char* command)
    -> std::optional<decltype(read(nlohmann::json()))> {
    try {
        return read(readJsonFile(path));
    } catch (const service::SpecError& e) {
        std::cerr << "graincal " << command << ": bad request at " << e.field() << ": " << e.what()
                  << "\n";
    } catch (const std::exception& e) {
        std::cerr << "graincal " << command << ": " << e.what() << "\n";
    }
    return std::nullopt;
}

int sweep(const StudyOptions& options) {
    const auto plan = readRequest(options.request, service::readSweepSpec, "sweep");
    if (!plan) return 2;
    db::Store store(options.database);
    store.requeueInterruptedRuns();
    const auto laboratory = server::serviceLaboratory();
    auto broker = server::RunBroker::withOwnWorkers(store, laboratory, options.workers);
    std::cerr << "graincal sweep: " << plan->requests.size() << " runs on " << options.workers
              << " workers\n";
    const auto id = server::createSweep(*broker, *plan);
    server::StudyHooks hooks;
    std::size_t shown = 0;
    hooks.progress = [&](const nlohmann::json& p) {
        const std::size_t done = p["runs_done"];
        if (done == shown) return;
        shown = done;
        std::cerr << "  " << done << " / " << p["runs_total"] << " runs finished\n";
    };
    const auto result = server::completeSweep(*broker, id, hooks);
    if (!writeJsonFile(options.out, result)) {
        std::cerr << "graincal sweep: cannot write " << options.out << "\n";
        return 1;
    }
    std::cerr << "graincal sweep: " << result["status"].get<std::string>() << ", "
              << result["correlations"].size() << " correlations fitted (sweep " << id << ")\n";
    return result["status"] == "ok" ? 0 : 1;
}

int calibrate(const StudyOptions& options) {
    const auto plan = readRequest(options.request, service::readCalibrationSpec, "calibrate");
    if (!plan) return 2;
    db::Store store(options.database);
    store.requeueInterruptedRuns();
    const auto laboratory = server::serviceLaboratory();
    auto broker = server::RunBroker::withOwnWorkers(store, laboratory, options.workers);
    const auto record = store.createCalibration(plan->canonical.dump());
    server::StudyHooks hooks;
    hooks.progress = [](const nlohmann::json& p) {
        std::cerr << "  " << p["phase"].get<std::string>() << ": " << p["runs_done"]
                  << " DEM runs, best verified error "
                  << (p["best_error"].is_number() ? p["best_error"].dump() : std::string("-"))
                  << "\n";
    };
    nlohmann::json answer;
    try {
        answer = server::runCalibration(*broker, record.id, *plan, hooks);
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

}  // namespace

void addSweepCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<StudyOptions>();
    auto* command = app.add_subcommand(
        "sweep",
        "Run a lab spec over a design of particle parameters (grid or Latin hypercube) "
        "and fit the micro-macro correlations");
    addStudyOptions(command, *options, "The sweep: a lab spec plus a \"design\"");
    command->callback([options, &exitCode] { exitCode = sweep(*options); });
}

void addCalibrateCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<StudyOptions>();
    auto* command = app.add_subcommand(
        "calibrate",
        "Find particle parameters whose DEM tests reproduce target soil properties "
        "(friction angle, Young's modulus, Poisson's ratio)");
    addStudyOptions(command, *options, "The targets, sample, bounds and budget");
    command->callback([options, &exitCode] { exitCode = calibrate(*options); });
}

}  // namespace graincal::cli
