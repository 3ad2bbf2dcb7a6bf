#include "run_rows.hpp"

#include "clock.hpp"
#include "store_impl.hpp"

namespace graincal::db {
namespace {

// The most recent run with exactly this spec, both versions and kind among those the condition
// admits; the hash only selects the candidates through the index.
std::optional<RunRecord> findMatchingRun(sqlite::Connection& connection, const RunRequest& request,
                                         std::string_view specHash, const std::string& sql) {
    sqlite::Statement statement(connection, sql);
    statement.bindText(1, specHash)
        .bindText(2, request.engineVersion)
        .bindText(3, request.kind)
        .bindText(4, request.specJson)
        .bindText(5, request.interpretationVersion);
    if (!statement.step()) return std::nullopt;
    return readRun(statement);
}

std::optional<RunRecord> findActiveRun(sqlite::Connection& connection, const RunRequest& request,
                                       std::string_view specHash) {
    // A run whose cancellation was requested is about to stop; a new request does not join it.
    static const std::string sql = selectRuns(
        "WHERE spec_hash = ?1 AND engine_version = ?2 AND kind = ?3 AND spec_json = ?4 "
        "AND interpretation_version = ?5 AND status IN ('queued', 'running') AND cancel_requested "
        "= 0 "
        "ORDER BY id DESC LIMIT 1");
    return findMatchingRun(connection, request, specHash, sql);
}

RunRecord insertQueuedRun(sqlite::Connection& connection, const RunRequest& request,
                          std::string_view specHash) {
    static const std::string sql =
        "INSERT INTO runs (spec_json, spec_hash, engine_version, kind, status, created_at, "
        "interpretation_version) VALUES (?1, ?2, ?3, ?4, 'queued', ?5, ?6) RETURNING " +
        std::string(kRunColumns);
    sqlite::Statement statement(connection, sql);
    statement.bindText(1, request.specJson)
        .bindText(2, specHash)
        .bindText(3, request.engineVersion)
        .bindText(4, request.kind)
        .bindInteger(5, nowMs())
        .bindText(6, request.interpretationVersion);
    if (!statement.step()) connection.fail("inserting a run");
    RunRecord run = readRun(statement);
    statement.run();
    return run;
}

}  // namespace

std::string selectRuns(std::string_view tail) {
    return "SELECT " + std::string(kRunColumns) + " FROM runs " + std::string(tail);
}

RunRecord readRun(const sqlite::Statement& statement) {
    RunRecord run;
    run.id = statement.integer(0);
    run.specJson = statement.text(1);
    run.specHash = statement.text(2);
    run.engineVersion = statement.text(3);
    run.kind = statement.text(4);
    run.status = readStatus(statement, 5);
    run.progress = statement.real(6);
    run.phase = statement.text(7);
    run.cancelRequested = statement.integer(8) != 0;
    run.attempts = statement.integer(9);
    run.createdAtMs = statement.integer(10);
    run.startedAtMs = statement.optionalInteger(11);
    run.finishedAtMs = statement.optionalInteger(12);
    run.wallSeconds = statement.optionalReal(13);
    run.resultJson = statement.optionalText(14);
    run.failureReason = statement.optionalText(15);
    run.interpretationVersion = statement.text(16);
    run.requeueReason = statement.optionalText(17);
    return run;
}

std::optional<RunRecord> findFinishedRun(sqlite::Connection& connection, const RunRequest& request,
                                         std::string_view specHash) {
    static const std::string sql = selectRuns(
        "WHERE spec_hash = ?1 AND engine_version = ?2 AND kind = ?3 AND spec_json = ?4 "
        "AND interpretation_version = ?5 AND status = 'ok' ORDER BY id DESC LIMIT 1");
    return findMatchingRun(connection, request, specHash, sql);
}

RunSubmission submitRunIn(sqlite::Connection& connection, const RunRequest& request,
                          std::string_view specHash) {
    if (!request.reusable)
        return {insertQueuedRun(connection, request, specHash), RunOrigin::created};
    if (auto finished = findFinishedRun(connection, request, specHash)) {
        return {std::move(*finished), RunOrigin::cached};
    }
    if (auto active = findActiveRun(connection, request, specHash)) {
        return {std::move(*active), RunOrigin::deduplicated};
    }
    return {insertQueuedRun(connection, request, specHash), RunOrigin::created};
}

}  // namespace graincal::db
