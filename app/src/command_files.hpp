#pragma once
// What the commands read and write: a JSON request from a file (or stdin), a JSON answer to a
// file (or stdout), and the text files `graincal schema` rewrites.

#include <nlohmann/json.hpp>

#include <string>

namespace graincal::cli {

/// The whole file, or stdin for "-"; throws std::runtime_error when it cannot be opened.
std::string readTextFile(const std::string& path);

/// Throws std::runtime_error when the file cannot be written.
void writeTextFile(const std::string& path, const std::string& text);

/// Throws std::runtime_error saying which file and where its JSON breaks.
nlohmann::json readJsonFile(const std::string& path);

/// Indented, to `path`, or stdout when it is empty; false when the file cannot be written.
bool writeJsonFile(const std::string& path, const nlohmann::json& value);

}  // namespace graincal::cli
