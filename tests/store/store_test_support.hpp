#pragma once
// What the store's tests share: a temporary directory that is removed afterwards, direct
// access to the SQLite file (to tamper with it or to look past the store), and small builders
// for requests and outcomes.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "graincal/store/store.hpp"

namespace graincal::db::testing {

class TemporaryDirectory {
  public:
    TemporaryDirectory() {
        std::string pattern = (std::filesystem::temp_directory_path() / "graincal-db-XXXXXX");
        if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~TemporaryDirectory() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

// A test with a fresh database file of its own.
class StoreTest : public ::testing::Test {
  protected:
    std::filesystem::path databasePath() const { return directory_.path() / "graincal.sqlite"; }
    Store openStore(StoreOptions options = {}) const { return Store(databasePath(), options); }

  private:
    TemporaryDirectory directory_;
};

// Runs one statement on its own connection and returns the first column of the first row
// ("" when there is none).
inline std::string querySqlite(const std::filesystem::path& path, const std::string& sql) {
    sqlite3* handle = nullptr;
    if (sqlite3_open(path.c_str(), &handle) != SQLITE_OK) {
        sqlite3_close(handle);
        throw std::runtime_error("cannot open " + path.string());
    }
    sqlite3_stmt* statement = nullptr;
    std::string value;
    int resultCode = sqlite3_prepare_v2(handle, sql.c_str(), -1, &statement, nullptr);
    if (resultCode == SQLITE_OK) resultCode = sqlite3_step(statement);
    if (resultCode == SQLITE_ROW) {
        const auto* text = sqlite3_column_text(statement, 0);
        if (text) value = reinterpret_cast<const char*>(text);
    }
    const std::string message = sqlite3_errmsg(handle);
    sqlite3_finalize(statement);
    sqlite3_close(handle);
    if (resultCode != SQLITE_ROW && resultCode != SQLITE_DONE) {
        throw std::runtime_error(sql + ": " + message);
    }
    return value;
}

inline RunRequest triaxialRun(int confiningPressureKpa, std::string engineVersion = "1.0.0",
                              std::string interpretationVersion = "1") {
    return {R"({"confining_pressure_kPa":)" + std::to_string(confiningPressureKpa) +
                R"(,"test":"triaxial"})",
            std::move(engineVersion), "triaxial", std::move(interpretationVersion)};
}

inline RunOutcome okOutcome(std::string resultJson = R"({"peak_friction_angle_deg":34.5})") {
    RunOutcome outcome;
    outcome.status = JobStatus::ok;
    outcome.resultJson = std::move(resultJson);
    outcome.wallSeconds = 12.5;
    return outcome;
}

// Submits, claims and finishes a run ok; returns its id.
inline std::int64_t completeRun(Store& store, const RunRequest& request) {
    const RunSubmission submission = store.submitRun(request);
    const auto claimed = store.claimNextRun();
    if (!claimed || claimed->id != submission.run.id) {
        throw std::runtime_error("completeRun expects an otherwise empty queue");
    }
    store.finishRun(claimed->id, okOutcome());
    return claimed->id;
}

}  // namespace graincal::db::testing
