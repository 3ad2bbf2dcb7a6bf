// `server_test_main serve|sweep|calibrate ...`: the real commands with test laboratories, so
// that the process tests can kill, signal, restart and run under mpirun a process whose runs they
// control: serve with the test laboratory, sweep and calibrate with the synthetic one. Test-only
// code stays out of the graincal binary. Two variables in the environment shape the runs:
//   GRAINCAL_TEST_RUN_MS   how long each synthetic run lasts (default 0);
//   GRAINCAL_TEST_RUN_LOG  a file each run appends "RANK PID SPEC-HASH" to as it starts,
//                          whichever process runs it (RANK is 0 outside MPI).

#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>

#include "commands.hpp"
#include "graincal/http/serve_command.hpp"
#include "model_run_backend.hpp"
#include "scripted_run_backend.hpp"

namespace {

using graincal::service::RunBackend;

RunBackend loggingRuns(RunBackend laboratory) {
    const char* log = std::getenv("GRAINCAL_TEST_RUN_LOG");
    if (log == nullptr) return laboratory;
    const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
    laboratory.run = [inner = laboratory.run, path = std::string(log),
                      rank = std::string(rank ? rank : "0")](const nlohmann::json& spec,
                                                             const auto& hooks) {
        std::ofstream(path, std::ios::app)
            << rank << " " << getpid() << " " << std::hash<std::string>()(spec.dump()) << "\n";
        return inner(spec, hooks);
    };
    return laboratory;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"graincal serve, sweep and calibrate with test laboratories"};
    app.require_subcommand(1);
    int exitCode = 0;
    auto control = std::make_shared<graincal::service::testing::SyntheticLabControl>();
    if (const char* milliseconds = std::getenv("GRAINCAL_TEST_RUN_MS"))
        control->runMilliseconds = std::atoi(milliseconds);
    const RunBackend synthetic = loggingRuns(graincal::service::testing::modelRunBackend(control));
    graincal::service::addServeCommand(
        app, loggingRuns(graincal::service::testing::scriptedRunBackend()));
    graincal::cli::addSweepCommand(app, exitCode, synthetic);
    graincal::cli::addCalibrateCommand(app, exitCode, synthetic);
    CLI11_PARSE(app, argc, argv);
    return exitCode;
}
