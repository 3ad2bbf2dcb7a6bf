// A second process for the lock tests: opens the database, takes SQLite's write lock with
// BEGIN EXCLUSIVE, says "locked" on stdout, holds it for the given seconds and commits, as an
// operator's `sqlite3` shell or a CLI sweep on the same file would.
//   hold_write_lock <database> <seconds>

#include <sqlite3.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: hold_write_lock <database> <seconds>\n");
        return 2;
    }
    sqlite3* handle = nullptr;
    if (sqlite3_open(argv[1], &handle) != SQLITE_OK ||
        sqlite3_exec(handle, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr) != SQLITE_OK) {
        std::fprintf(stderr, "hold_write_lock: %s\n", sqlite3_errmsg(handle));
        return 1;
    }
    std::printf("locked\n");
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::duration<double>(std::stod(argv[2])));
    const int code = sqlite3_exec(handle, "COMMIT", nullptr, nullptr, nullptr);
    sqlite3_close(handle);
    return code == SQLITE_OK ? 0 : 1;
}
