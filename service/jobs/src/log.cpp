#include "graincal/jobs/log.hpp"

#include <iostream>
#include <mutex>
#include <string>

namespace graincal::service {

void logLine(std::string_view message) {
    static std::mutex mutex;
    const std::string line = "graincal serve: " + std::string(message) + "\n";
    std::lock_guard lock(mutex);
    std::cerr << line << std::flush;
}

}  // namespace graincal::service
