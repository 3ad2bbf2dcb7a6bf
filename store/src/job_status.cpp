// Status names as stored in the database (the schema's CHECK constraints list the same five),
// and the names of what a write can meet.

#include <array>
#include <utility>

#include <sqlite3.h>

#include "graincal/store/store.hpp"

namespace graincal::db {
namespace {

constexpr std::array<std::pair<JobStatus, std::string_view>, 5> kNames{{
    {JobStatus::queued, "queued"},
    {JobStatus::running, "running"},
    {JobStatus::ok, "ok"},
    {JobStatus::failed, "failed"},
    {JobStatus::cancelled, "cancelled"},
}};

}  // namespace

std::string_view statusName(JobStatus status) {
    for (const auto& [candidate, name] : kNames) {
        if (candidate == status) return name;
    }
    throw StoreError("unknown job status " + std::to_string(static_cast<int>(status)));
}

std::optional<JobStatus> parseJobStatus(std::string_view name) {
    for (const auto& [status, candidate] : kNames) {
        if (candidate == name) return status;
    }
    return std::nullopt;
}

bool isFinished(JobStatus status) {
    return status == JobStatus::ok || status == JobStatus::failed || status == JobStatus::cancelled;
}

std::string_view conditionName(StoreCondition condition) {
    switch (condition) {
        case StoreCondition::ok:
            return "ok";
        case StoreCondition::full:
            return "full";
        case StoreCondition::readOnly:
            return "read_only";
        case StoreCondition::busy:
            return "busy";
        case StoreCondition::ioError:
            return "io_error";
        case StoreCondition::corrupt:
            return "corrupt";
    }
    throw StoreError("unknown store condition " + std::to_string(static_cast<int>(condition)));
}

StoreCondition conditionOf(int sqliteCode) {
    switch (sqliteCode & 0xff) {  // the primary code under the extended one
        case SQLITE_FULL:
            return StoreCondition::full;
        case SQLITE_READONLY:
        case SQLITE_CANTOPEN:
        case SQLITE_PERM:
            return StoreCondition::readOnly;
        case SQLITE_BUSY:
        case SQLITE_LOCKED:
            return StoreCondition::busy;
        case SQLITE_IOERR:
            return StoreCondition::ioError;
        case SQLITE_CORRUPT:
        case SQLITE_NOTADB:
            return StoreCondition::corrupt;
        default:
            return StoreCondition::ok;
    }
}

}  // namespace graincal::db
