#pragma once
// Reading a JSON request from a file (or stdin) and writing a JSON answer, for the commands.

#include <nlohmann/json.hpp>

#include <string>

namespace graincal::cli {

/// Throws std::runtime_error saying which file and where its JSON breaks.
nlohmann::json readJsonFile(const std::string& path);

/// To `path`, or stdout when it is empty; false when the file cannot be written.
bool writeJsonFile(const std::string& path, const nlohmann::json& value);

}  // namespace graincal::cli
