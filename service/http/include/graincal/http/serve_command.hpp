#pragma once
// `graincal serve`: runs the HTTP service in the foreground until SIGINT or SIGTERM, then
// drains (running runs finish or go back to the queue) and returns, so the command exits 0.
// A second signal during the drain exits at once; the database stays consistent either way.

#include "graincal/jobs/run_backend.hpp"

namespace CLI {
class App;
}

namespace graincal::service {

/// Registers the `serve` subcommand on app. Test executables pass a laboratory of their own;
/// the graincal command uses the service's.
void addServeCommand(CLI::App& app, RunBackend laboratory = demRunBackend());

}  // namespace graincal::service
