#include "json_file.hpp"

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace graincal::cli {

nlohmann::json readJsonFile(const std::string& path) {
    std::ostringstream all;
    if (path == "-") {
        all << std::cin.rdbuf();
    } else {
        std::ifstream in(path);
        if (!in) throw std::runtime_error("cannot open " + path);
        all << in.rdbuf();
    }
    try {
        return nlohmann::json::parse(all.str());
    } catch (const nlohmann::json::parse_error& e) {
        throw std::runtime_error(path + ": not valid JSON (byte " + std::to_string(e.byte) +
                                 "): " + e.what());
    }
}

bool writeJsonFile(const std::string& path, const nlohmann::json& value) {
    if (path.empty()) {
        std::cout << value.dump(2) << "\n";
        return true;
    }
    std::ofstream out(path);
    if (!out) return false;
    out << value.dump(2) << "\n";
    return bool(out);
}

}  // namespace graincal::cli
