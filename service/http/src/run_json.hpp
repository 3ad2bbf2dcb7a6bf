#pragma once
// A run as the API shows it. The store keeps spec and result as text; here they become JSON
// again, times become ISO 8601 (UTC, milliseconds), and the listing leaves the result out
// because a finished run's curves make it the one large field. A run made by another engine or
// interpretation than the laboratory's is shown as stale: kept, never served from the cache.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "graincal/jobs/run_backend.hpp"
#include "graincal/store/store.hpp"

namespace graincal::service {

enum class RunView { full, summary };

nlohmann::json runToJson(const db::RunRecord& run, RunView view, const RunBackend& current);

/// "2024-05-01T12:00:00.123Z" for unix milliseconds.
std::string formatTimestamp(std::int64_t unixMilliseconds);

}  // namespace graincal::service
