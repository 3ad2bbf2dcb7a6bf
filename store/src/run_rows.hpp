#pragma once
// Run queries shared by the run and sweep code: the column list a RunRecord is read from, and
// submission (cache, then deduplication, then a new queued run), which a sweep repeats for
// each of its points inside its own transaction.

#include <optional>
#include <string>
#include <string_view>

#include "graincal/store/store.hpp"
#include "sqlite.hpp"

namespace graincal::db {

// The columns readRun() reads, in order; for SELECT and RETURNING clauses.
inline constexpr std::string_view kRunColumns =
    "id, spec_json, spec_hash, engine_version, kind, status, progress, phase, cancel_requested, "
    "attempts, created_at, started_at, finished_at, wall_seconds, result_json, failure_reason, "
    "interpretation_version, requeue_reason";

// "SELECT <run columns> FROM runs " followed by tail.
std::string selectRuns(std::string_view tail);
RunRecord readRun(const sqlite::Statement& statement);

std::optional<RunRecord> findFinishedRun(sqlite::Connection& connection, const RunRequest& request,
                                         std::string_view specHash);

// Must run inside a write transaction, which makes the three steps one atomic decision.
RunSubmission submitRunIn(sqlite::Connection& connection, const RunRequest& request,
                          std::string_view specHash);

}  // namespace graincal::db
