// graincal: the command line.
#include "commands/commands.hpp"

#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
    CLI::App app{"graincal - calibrates DEM models of granular soils against laboratory tests"};
    app.require_subcommand(1);
    int exitCode = 0;
    graincal::cli::addRunCommand(app, exitCode);
    graincal::cli::addBenchCommand(app, exitCode);
    CLI11_PARSE(app, argc, argv);
    return exitCode;
}
