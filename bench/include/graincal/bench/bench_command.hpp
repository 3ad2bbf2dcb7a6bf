#pragma once
// graincal bench: every benchmark of the product (engine throughput, the study-sized lab tests,
// the quasi-static rate, calibration recovery, scatter between packings, scheduling), built apart
// from the product's libraries and reaching them through their public headers only.

#include <CLI/CLI.hpp>

namespace graincal::cli {

/// graincal bench [--json] [--lab] [--quasi-static] ...
void addBenchCommand(CLI::App& app, int& exitCode);

}  // namespace graincal::cli
