#pragma once
// How a Curve is laid out in run_curves (see schema.cpp for why a blob): the column names as a
// JSON array, the samples as little-endian IEEE-754 doubles, 8 bytes each, row-major. The byte
// order is fixed so a file moves between machines unchanged.

#include <string>
#include <string_view>
#include <vector>

namespace graincal::db {

std::string encodeColumns(const std::vector<std::string>& columns);
std::vector<std::string> decodeColumns(std::string_view columnsJson);

std::string encodeSamples(const std::vector<double>& values);
std::vector<double> decodeSamples(std::string_view bytes);

}  // namespace graincal::db
