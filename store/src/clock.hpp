#pragma once
// The store's single notion of "now": unix milliseconds, UTC.

#include <chrono>
#include <cstdint>

namespace graincal::db {

inline std::int64_t nowMs() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

}  // namespace graincal::db
