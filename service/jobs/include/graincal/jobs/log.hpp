#pragma once
// The server's diagnostics go to stderr, one whole line at a time, so lines written by worker
// and handler threads at once do not interleave.

#include <string_view>

namespace graincal::service {

void logLine(std::string_view message);

}  // namespace graincal::service
