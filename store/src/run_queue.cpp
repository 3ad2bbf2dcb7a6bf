// The run life cycle: queued -> running -> ok | failed | cancelled, plus cancellation of a
// queued run and the crash recovery running -> queued. Each transition is a single UPDATE
// guarded by the status it leaves, so a transition from the wrong state changes nothing and is
// reported instead of silently applied.

#include "clock.hpp"
#include "curve_encoding.hpp"
#include "kept_outcomes.hpp"
#include "run_rows.hpp"
#include "store_impl.hpp"

namespace graincal::db {
namespace {

void checkOutcome(const RunOutcome& outcome) {
    checkFinishing("run", outcome.status, outcome.resultJson.has_value(), "a result",
                   outcome.failureReason.has_value());
    for (const Curve& curve : outcome.curves) {
        if (curve.columns.empty() || curve.values.size() % curve.columns.size() != 0) {
            throw StoreError("curve '" + curve.name + "' has " +
                             std::to_string(curve.values.size()) + " values for " +
                             std::to_string(curve.columns.size()) + " columns");
        }
    }
}

void insertCurves(sqlite::Connection& connection, std::int64_t runId,
                  const std::vector<Curve>& curves) {
    sqlite::Statement statement(connection,
                                "INSERT INTO run_curves "
                                "(run_id, position, name, columns_json, point_count, samples) "
                                "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    for (std::size_t position = 0; position < curves.size(); ++position) {
        const Curve& curve = curves[position];
        statement.bindInteger(1, runId)
            .bindInteger(2, static_cast<std::int64_t>(position))
            .bindText(3, curve.name)
            .bindText(4, encodeColumns(curve.columns))
            .bindInteger(5, static_cast<std::int64_t>(curve.values.size() / curve.columns.size()))
            .bindBlob(6, encodeSamples(curve.values));
        statement.run();
        statement.reset();
    }
}

std::string describeRun(std::string_view doing, std::int64_t runId) {
    return std::string(doing) + " run " + std::to_string(runId);
}

// Says why a guarded UPDATE matched no row: the run is missing or in another state.
[[noreturn]] void refuseTransition(sqlite::Connection& connection, std::int64_t runId) {
    sqlite::Statement current(connection, "SELECT status FROM runs WHERE id = ?1");
    current.bindInteger(1, runId);
    if (!current.step()) throw StoreError("no such run");
    throw StoreError("it is " + current.text(0) + ", not running");
}

}  // namespace

void finishRunIn(sqlite::Connection& connection, std::int64_t runId, const RunOutcome& outcome,
                 std::int64_t finishedAtMs, bool alsoFromQueued) {
    sqlite::Statement statement(
        connection,
        "UPDATE runs SET status = ?1, result_json = ?2, failure_reason = ?3, "
        "wall_seconds = ?4, finished_at = ?5, "
        "progress = CASE WHEN ?1 = 'ok' THEN 100 ELSE progress END "
        "WHERE id = ?6 AND (status = 'running' OR (?7 AND status = 'queued'))");
    statement.bindText(1, statusName(outcome.status))
        .bindOptionalText(2, outcome.resultJson)
        .bindOptionalText(3, outcome.failureReason)
        .bindOptionalReal(4, outcome.wallSeconds)
        .bindInteger(5, finishedAtMs)
        .bindInteger(6, runId)
        .bindInteger(7, alsoFromQueued ? 1 : 0);
    statement.run();
    if (connection.changes() != 1) refuseTransition(connection, runId);
    insertCurves(connection, runId, outcome.curves);
}

RunSubmission Store::submitRun(const RunRequest& request) {
    const std::string specHash = impl_->options.specHasher(request.specJson);
    return impl_->pool.write(
        "submitting a " + request.kind + " run",
        [&](sqlite::Connection& connection) { return submitRunIn(connection, request, specHash); });
}

std::optional<RunRecord> Store::claimNextRun() {
    return impl_->pool.write("claiming a run", [](sqlite::Connection& connection) {
        static const std::string sql =
            "UPDATE runs SET status = 'running', started_at = ?1, attempts = attempts + 1 "
            "WHERE id = (SELECT id FROM runs WHERE status = 'queued' ORDER BY id LIMIT 1) "
            "RETURNING " +
            std::string(kRunColumns);
        sqlite::Statement statement(connection, sql);
        statement.bindInteger(1, nowMs());
        std::optional<RunRecord> claimed;
        if (statement.step()) claimed = readRun(statement);
        statement.run();
        return claimed;
    });
}

bool Store::updateRunProgress(std::int64_t runId, double percent, std::string_view phase) {
    return impl_->pool.write(
        describeRun("reporting progress of", runId), [&](sqlite::Connection& connection) {
            if (!(percent >= 0 && percent <= 100)) {
                throw StoreError("progress must be 0-100, got " + std::to_string(percent));
            }
            sqlite::Statement statement(
                connection,
                "UPDATE runs SET progress = ?1, phase = ?2 WHERE id = ?3 AND status = 'running' "
                "RETURNING cancel_requested");
            statement.bindReal(1, percent).bindText(2, phase).bindInteger(3, runId);
            if (!statement.step()) refuseTransition(connection, runId);
            const bool cancelRequested = statement.integer(0) != 0;
            statement.run();
            return cancelRequested;
        });
}

RunRecording Store::finishRun(std::int64_t runId, const RunOutcome& outcome) {
    const std::string action = describeRun("finishing", runId);
    try {
        checkOutcome(outcome);
    } catch (const StoreError& error) {
        throw StoreError(action + ": " + error.what());
    }
    const std::int64_t finishedAtMs = nowMs();
    try {
        impl_->pool.write(action, [&](sqlite::Connection& connection) {
            finishRunIn(connection, runId, outcome, finishedAtMs, false);
        });
        return {};
    } catch (const StoreError& error) {
        const StoreCondition condition = conditionOf(error.sqliteCode());
        // A refused transition (the run is not running) is the caller's mistake: nothing to keep.
        if (condition == StoreCondition::ok) throw;
        RunRecording kept{.recorded = false,
                          .spilled = impl_->kept.keep(runId, {outcome, finishedAtMs}),
                          .condition = condition,
                          .sqliteCode = error.sqliteCode(),
                          .cause = error.what()};
        return kept;
    }
}

std::int64_t Store::recordKeptOutcomes() {
    // An empty write: the pool commits what is kept before it, and notes whether it could.
    impl_->pool.write("recording kept outcomes", [](sqlite::Connection&) {});
    return impl_->kept.size();
}

CancelOutcome Store::cancelRun(std::int64_t runId) {
    return impl_->pool.write(describeRun("cancelling", runId), [&](sqlite::Connection& connection) {
        sqlite::Statement current(connection, "SELECT status FROM runs WHERE id = ?1");
        current.bindInteger(1, runId);
        if (!current.step()) return CancelOutcome::notFound;
        const JobStatus status = readStatus(current, 0);
        if (isFinished(status)) return CancelOutcome::alreadyFinished;
        // A queued run has no worker to tell: it is cancelled here. A running one is flagged,
        // and its worker finishes it as cancelled when it next reports progress.
        sqlite::Statement update(
            connection, status == JobStatus::queued
                            ? "UPDATE runs SET status = 'cancelled', cancel_requested = 1, "
                              "finished_at = ?2 WHERE id = ?1"
                            : "UPDATE runs SET cancel_requested = 1 WHERE id = ?1");
        update.bindInteger(1, runId);
        if (status == JobStatus::queued) update.bindInteger(2, nowMs());
        update.run();
        return status == JobStatus::queued ? CancelOutcome::cancelled : CancelOutcome::requested;
    });
}

std::int64_t Store::requeueInterruptedRuns() {
    return impl_->pool.write("re-queueing interrupted runs", [](sqlite::Connection& connection) {
        sqlite::Statement cancel(connection,
                                 "UPDATE runs SET status = 'cancelled', finished_at = ?1 "
                                 "WHERE status = 'running' AND cancel_requested = 1");
        cancel.bindInteger(1, nowMs());
        cancel.run();
        sqlite::Statement requeue(
            connection,
            "UPDATE runs SET status = 'queued', started_at = NULL, progress = 0, phase = '', "
            "requeue_reason = 'the process running attempt ' || attempts || "
            "' stopped before the run ended; re-queued at ' || "
            "strftime('%Y-%m-%dT%H:%M:%fZ', ?1 / 1000.0, 'unixepoch') "
            "WHERE status = 'running'");
        requeue.bindInteger(1, nowMs());
        requeue.run();
        return connection.changes();
    });
}

}  // namespace graincal::db
