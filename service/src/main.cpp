// graincal: the command line.
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
    CLI::App app{"graincal - calibrates DEM models of granular soils against laboratory tests"};
    app.require_subcommand(1);
    CLI11_PARSE(app, argc, argv);
    return 0;
}
