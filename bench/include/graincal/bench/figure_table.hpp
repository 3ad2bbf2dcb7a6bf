#pragma once
// The benchmarks' figures as a person reads them: each benchmark's name, then one line per
// figure; `graincal bench --json` prints the same object as JSON instead.

#include <nlohmann/json.hpp>

#include <ostream>

namespace graincal::bench {

/// Objects as a name and indented "key value" lines, anything else as "name: value".
void printFigureTable(std::ostream& out, const nlohmann::json& figures);

}  // namespace graincal::bench
