// Status names as stored in the database; the schema's CHECK constraints list the same five.

#include <array>
#include <utility>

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

}  // namespace graincal::db
