#pragma once
// The second process of the store's lock tests: hold_write_lock (tests/store), started through
// popen with the database and how many seconds to hold its write lock. The constructor returns
// once it holds the lock; finish() waits for it to end and gives its exit status.

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace graincal::db::testing {

class LockHolder {
  public:
    LockHolder(const std::filesystem::path& database, double seconds) {
        const std::string command = std::string(GRAINCAL_HOLD_WRITE_LOCK) + " '" +
                                    database.string() + "' " + std::to_string(seconds);
        pipe_ = popen(command.c_str(), "r");
        if (!pipe_) throw std::runtime_error("cannot start hold_write_lock");
        char line[16] = {};
        if (!std::fgets(line, sizeof line, pipe_) || std::string(line) != "locked\n") {
            throw std::runtime_error("hold_write_lock did not take the lock");
        }
    }
    ~LockHolder() { finish(); }
    LockHolder(const LockHolder&) = delete;
    LockHolder& operator=(const LockHolder&) = delete;

    int finish() {
        if (!pipe_) return status_;
        status_ = pclose(pipe_);
        pipe_ = nullptr;
        return status_;
    }

  private:
    FILE* pipe_ = nullptr;
    int status_ = 0;
};

}  // namespace graincal::db::testing
