#include "command_files.hpp"

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace graincal::cli {

std::string readTextFile(const std::string& path) {
    std::ostringstream all;
    if (path == "-") {
        all << std::cin.rdbuf();
    } else {
        std::ifstream in(path);
        if (!in) throw std::runtime_error("cannot open " + path);
        all << in.rdbuf();
    }
    return all.str();
}

void writeTextFile(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    if (!out || !(out << text)) throw std::runtime_error("cannot write " + path);
}

nlohmann::json readJsonFile(const std::string& path) {
    const std::string text = readTextFile(path);
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw std::runtime_error(path + ": not valid JSON (byte " + std::to_string(e.byte) +
                                 "): " + e.what());
    }
}

bool writeJsonFile(const std::string& path, const nlohmann::json& value) {
    const std::string text = value.dump(2) + "\n";
    if (path.empty()) {
        std::cout << text;
        return true;
    }
    std::ofstream out(path);
    return out && (out << text);
}

}  // namespace graincal::cli
