// Calibrations: the inverse problem from measured targets to DEM parameters. Created queued,
// running from the first progress report, then finished once; each step is an UPDATE guarded
// by the states it may leave.

#include "clock.hpp"
#include "store_impl.hpp"

namespace graincal::db {
namespace {

constexpr std::string_view kCalibrationColumns =
    "id, targets_json, status, progress_json, answer_json, failure_reason, created_at, "
    "started_at, finished_at";

CalibrationRecord readCalibration(const sqlite::Statement& statement) {
    CalibrationRecord record;
    record.id = statement.integer(0);
    record.targetsJson = statement.text(1);
    record.status = readStatus(statement, 2);
    record.progressJson = statement.optionalText(3);
    record.answerJson = statement.optionalText(4);
    record.failureReason = statement.optionalText(5);
    record.createdAtMs = statement.integer(6);
    record.startedAtMs = statement.optionalInteger(7);
    record.finishedAtMs = statement.optionalInteger(8);
    return record;
}

std::string selectCalibrations(std::string_view tail) {
    return "SELECT " + std::string(kCalibrationColumns) + " FROM calibrations " + std::string(tail);
}

void checkOutcome(const CalibrationOutcome& outcome) {
    checkFinishing("calibration", outcome.status, outcome.answerJson.has_value(), "an answer",
                   outcome.failureReason.has_value());
}

std::string describeCalibration(std::string_view doing, std::int64_t calibrationId) {
    return std::string(doing) + " calibration " + std::to_string(calibrationId);
}

}  // namespace

CalibrationRecord Store::createCalibration(std::string_view targetsJson) {
    return impl_->pool.write("creating a calibration", [&](sqlite::Connection& connection) {
        static const std::string sql =
            "INSERT INTO calibrations (targets_json, status, created_at) "
            "VALUES (?1, 'queued', ?2) RETURNING " +
            std::string(kCalibrationColumns);
        sqlite::Statement statement(connection, sql);
        statement.bindText(1, targetsJson).bindInteger(2, nowMs());
        if (!statement.step()) connection.fail("inserting a calibration");
        CalibrationRecord record = readCalibration(statement);
        statement.run();
        return record;
    });
}

void Store::updateCalibrationProgress(std::int64_t calibrationId, std::string_view progressJson) {
    impl_->pool.write(describeCalibration("reporting progress of", calibrationId),
                      [&](sqlite::Connection& connection) {
                          sqlite::Statement statement(
                              connection,
                              "UPDATE calibrations SET progress_json = ?1, status = 'running', "
                              "started_at = COALESCE(started_at, ?2) "
                              "WHERE id = ?3 AND status IN ('queued', 'running')");
                          statement.bindText(1, progressJson)
                              .bindInteger(2, nowMs())
                              .bindInteger(3, calibrationId);
                          statement.run();
                          if (connection.changes() != 1)
                              throw StoreError("it is not queued or running");
                      });
}

void Store::finishCalibration(std::int64_t calibrationId, const CalibrationOutcome& outcome) {
    impl_->pool.write(
        describeCalibration("finishing", calibrationId), [&](sqlite::Connection& connection) {
            checkOutcome(outcome);
            sqlite::Statement statement(connection,
                                        "UPDATE calibrations SET status = ?1, answer_json = ?2, "
                                        "failure_reason = ?3, finished_at = ?4 "
                                        "WHERE id = ?5 AND status IN ('queued', 'running')");
            statement.bindText(1, statusName(outcome.status))
                .bindOptionalText(2, outcome.answerJson)
                .bindOptionalText(3, outcome.failureReason)
                .bindInteger(4, nowMs())
                .bindInteger(5, calibrationId);
            statement.run();
            if (connection.changes() != 1) {
                throw StoreError("it is not queued or running");
            }
        });
}

std::optional<CalibrationRecord> Store::getCalibration(std::int64_t calibrationId) {
    return impl_->pool.read(
        describeCalibration("reading", calibrationId),
        [&](sqlite::Connection& connection) -> std::optional<CalibrationRecord> {
            static const std::string sql = selectCalibrations("WHERE id = ?1");
            return selectById(connection, sql, calibrationId, readCalibration);
        });
}

std::optional<CalibrationRecord> Store::findAnsweredCalibration(std::string_view targetsJson,
                                                                std::int64_t except) {
    return impl_->pool.read(
        "looking up an answered calibration",
        [&](sqlite::Connection& connection) -> std::optional<CalibrationRecord> {
            // The status index narrows the scan to finished calibrations, a few per request.
            static const std::string sql = selectCalibrations(
                "WHERE status = 'ok' AND targets_json = ?1 AND id != ?2 ORDER BY id DESC LIMIT 1");
            sqlite::Statement statement(connection, sql);
            statement.bindText(1, targetsJson).bindInteger(2, except);
            if (!statement.step()) return std::nullopt;
            return readCalibration(statement);
        });
}

Page<CalibrationRecord> Store::listCalibrations(const CalibrationFilter& filter) {
    checkPaging(filter.paging);
    return impl_->pool.read("listing calibrations", [&](sqlite::Connection& connection) {
        static const std::string pageSql = selectCalibrations(
            "WHERE (?1 IS NULL OR status = ?1) ORDER BY id DESC LIMIT ?2 OFFSET ?3");
        const std::optional<std::string> status =
            filter.status ? std::optional<std::string>(statusName(*filter.status)) : std::nullopt;
        sqlite::Statement rows(connection, pageSql);
        rows.bindOptionalText(1, status)
            .bindInteger(2, filter.paging.limit)
            .bindInteger(3, filter.paging.offset);
        sqlite::Statement count(
            connection, "SELECT COUNT(*) FROM calibrations WHERE (?1 IS NULL OR status = ?1)");
        count.bindOptionalText(1, status);
        return readPage(rows, readCalibration, count);
    });
}

}  // namespace graincal::db
