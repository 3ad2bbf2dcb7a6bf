#include "server_test_support.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <thread>

namespace graincal::service::testing {

std::vector<char*> argumentVector(std::vector<std::string>& arguments) {
    std::vector<char*> argv;
    for (std::string& argument : arguments)
        argv.push_back(argument.data());
    argv.push_back(nullptr);
    return argv;
}

int waitForExit(pid_t pid, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        int status = 0;
        if (waitpid(pid, &status, WNOHANG) == pid) {
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
}

std::filesystem::path makeWebRoot(const std::filesystem::path& directory) {
    const std::filesystem::path root = directory / "web";
    std::filesystem::create_directories(root / "sub");
    const auto write = [](const std::filesystem::path& file, const std::string& text) {
        std::ofstream(file, std::ios::binary) << text;
    };
    write(root / "index.html", "<!doctype html><title>graincal</title>");
    write(root / "app.js", "console.log('graincal');");
    write(root / "style.css", "body { margin: 0; }");
    write(root / "logo.svg", "<svg xmlns='http://www.w3.org/2000/svg'/>");
    write(root / "sub" / "index.html", "<p>sub</p>");
    write(root / ".secret", "token=hunter2");
    write(directory / "outside.txt", "outside the web root");
    std::filesystem::create_symlink(directory / "outside.txt", root / "escape.txt");
    std::filesystem::create_directory_symlink(directory, root / "outside");
    return root;
}

void RunHold::release() const {
    std::ofstream file(path_);
    if (!file) throw std::runtime_error("cannot create " + path_.string());
}

nlohmann::json waitForRunStatus(int port, std::int64_t runId, const std::set<std::string>& statuses,
                                std::chrono::milliseconds timeout) {
    const RunStatusPoll poll = pollRunStatus(port, runId, statuses, timeout);
    if (!poll.reached)
        ADD_FAILURE() << "run " << runId
                      << " did not reach the expected status; last: " << poll.run;
    return poll.run;
}

std::vector<std::string> queryRows(const std::filesystem::path& database, const std::string& sql) {
    sqlite3* handle = nullptr;
    if (sqlite3_open_v2(database.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        sqlite3_close(handle);
        throw std::runtime_error("cannot open " + database.string());
    }
    sqlite3_busy_timeout(handle, 5000);
    std::vector<std::string> rows;
    char* error = nullptr;
    const auto collect = [](void* context, int columns, char** values, char**) {
        std::string row;
        // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + string.
        for (int column = 0; column < columns; ++column) {
            if (column) row += '|';
            row += values[column] ? values[column] : "NULL";
        }
        static_cast<std::vector<std::string>*>(context)->push_back(row);
        return 0;
    };
    const int resultCode = sqlite3_exec(handle, sql.c_str(), collect, &rows, &error);
    const std::string message = error ? error : "";
    sqlite3_free(error);
    sqlite3_close(handle);
    if (resultCode != SQLITE_OK) throw std::runtime_error(sql + ": " + message);
    return rows;
}

std::vector<std::string> databaseSnapshot(const std::filesystem::path& database) {
    static constexpr const char* kContents[] = {
        "SELECT * FROM runs ORDER BY id",
        "SELECT run_id, position, name FROM run_curves ORDER BY run_id",
        "SELECT * FROM sweeps ORDER BY id",
        "SELECT * FROM sweep_runs ORDER BY sweep_id, position",
        "SELECT * FROM correlations ORDER BY id",
        "SELECT * FROM calibrations ORDER BY id",
        "SELECT * FROM soil_reports ORDER BY id",
        "SELECT * FROM soil_report_runs ORDER BY soil_report_id, position",
    };
    std::vector<std::string> snapshot = queryRows(database, "SELECT sql FROM sqlite_master");
    for (const char* sql : kContents) {
        const std::vector<std::string> rows = queryRows(database, sql);
        snapshot.insert(snapshot.end(), rows.begin(), rows.end());
    }
    return snapshot;
}

}  // namespace graincal::service::testing
