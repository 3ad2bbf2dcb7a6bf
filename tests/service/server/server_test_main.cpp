// `server_test_main serve ...`: the real serve command with the test laboratory, so that the
// process tests can kill, signal and restart a server whose runs they control. Test-only code
// stays out of the graincal binary.

#include <CLI/CLI.hpp>

#include "graincal/server/serve_command.hpp"
#include "test_laboratory.hpp"

int main(int argc, char** argv) {
    CLI::App app{"graincal serve with the test laboratory"};
    app.require_subcommand(1);
    graincal::server::addServeCommand(app, graincal::server::testing::testLaboratory());
    CLI11_PARSE(app, argc, argv);
    return 0;
}
