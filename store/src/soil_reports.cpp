// Soil reports: a Hardening Soil campaign whose runs are submitted through the run cache and
// linked in the plan's order, all in one transaction, so a report is stored whole or not at all.
// As a sweep's, its progress comes from its runs' own statuses; what it stores of its own is
// the request, its status and, once read, the report.

#include "clock.hpp"
#include "run_rows.hpp"
#include "store_impl.hpp"

namespace graincal::db {
namespace {

// A report row with the status counts of its runs, for one report or a page of them.
constexpr std::string_view kSelectSoilReports =
    "SELECT s.id, s.request_json, s.status, s.report_json, s.failure_reason, s.created_at, "
    "s.finished_at, "
    "COALESCE(SUM(r.status = 'queued'), 0), COALESCE(SUM(r.status = 'running'), 0), "
    "COALESCE(SUM(r.status = 'ok'), 0), COALESCE(SUM(r.status = 'failed'), 0), "
    "COALESCE(SUM(r.status = 'cancelled'), 0) "
    "FROM soil_reports s LEFT JOIN soil_report_runs sr ON sr.soil_report_id = s.id "
    "LEFT JOIN runs r ON r.id = sr.run_id ";

SoilReportRecord readSoilReport(const sqlite::Statement& statement) {
    SoilReportRecord report;
    report.id = statement.integer(0);
    report.requestJson = statement.text(1);
    report.status = readStatus(statement, 2);
    report.reportJson = statement.optionalText(3);
    report.failureReason = statement.optionalText(4);
    report.createdAtMs = statement.integer(5);
    report.finishedAtMs = statement.optionalInteger(6);
    report.runCounts = {statement.integer(7), statement.integer(8), statement.integer(9),
                        statement.integer(10), statement.integer(11)};
    return report;
}

std::optional<SoilReportDetail> selectSoilReport(sqlite::Connection& connection,
                                                 std::int64_t soilReportId) {
    static const std::string reportSql =
        std::string(kSelectSoilReports) + "WHERE s.id = ?1 GROUP BY s.id";
    sqlite::Statement reportRow(connection, reportSql);
    reportRow.bindInteger(1, soilReportId);
    if (!reportRow.step()) return std::nullopt;
    SoilReportDetail detail{readSoilReport(reportRow), {}};

    sqlite::Statement runs(connection,
                           "SELECT sr.position, sr.run_id, sr.role_json, sr.from_cache, r.status, "
                           "r.progress FROM soil_report_runs sr JOIN runs r ON r.id = sr.run_id "
                           "WHERE sr.soil_report_id = ?1 ORDER BY sr.position");
    runs.bindInteger(1, soilReportId);
    while (runs.step()) {
        detail.runs.push_back({runs.integer(0), runs.integer(1), runs.text(2), runs.integer(3) != 0,
                               readStatus(runs, 4), runs.real(5)});
    }
    return detail;
}

std::int64_t insertSoilReport(sqlite::Connection& connection, std::string_view requestJson) {
    sqlite::Statement statement(connection,
                                "INSERT INTO soil_reports (request_json, status, created_at) "
                                "VALUES (?1, 'queued', ?2) RETURNING id");
    statement.bindText(1, requestJson).bindInteger(2, nowMs());
    if (!statement.step()) connection.fail("inserting a soil report");
    const std::int64_t soilReportId = statement.integer(0);
    statement.run();
    return soilReportId;
}

std::string describeSoilReport(std::string_view doing, std::int64_t soilReportId) {
    return std::string(doing) + " soil report " + std::to_string(soilReportId);
}

}  // namespace

SoilReportDetail Store::createSoilReport(std::string_view requestJson,
                                         const std::vector<SoilReportRunRequest>& runs) {
    if (runs.empty()) throw StoreError("creating a soil report: it has no runs");
    std::vector<std::string> specHashes;
    specHashes.reserve(runs.size());
    for (const SoilReportRunRequest& run : runs)
        specHashes.push_back(impl_->options.specHasher(run.run.specJson));
    return impl_->pool.write("creating a soil report", [&](sqlite::Connection& connection) {
        const std::int64_t soilReportId = insertSoilReport(connection, requestJson);
        sqlite::Statement link(connection,
                               "INSERT INTO soil_report_runs "
                               "(soil_report_id, position, run_id, role_json, from_cache) "
                               "VALUES (?1, ?2, ?3, ?4, ?5)");
        for (std::size_t position = 0; position < runs.size(); ++position) {
            const SoilReportRunRequest& run = runs[position];
            try {
                const RunSubmission submission =
                    submitRunIn(connection, run.run, specHashes[position]);
                link.bindInteger(1, soilReportId)
                    .bindInteger(2, static_cast<std::int64_t>(position))
                    .bindInteger(3, submission.run.id)
                    .bindText(4, run.roleJson)
                    .bindInteger(5, submission.origin == RunOrigin::cached ? 1 : 0);
                link.run();
                link.reset();
            } catch (const StoreError& error) {
                throw StoreError("run " + std::to_string(position) + ": " + error.what(),
                                 error.sqliteCode());
            }
        }
        return *selectSoilReport(connection, soilReportId);
    });
}

void Store::markSoilReportRunning(std::int64_t soilReportId) {
    impl_->pool.write(
        describeSoilReport("starting", soilReportId), [&](sqlite::Connection& connection) {
            sqlite::Statement statement(connection,
                                        "UPDATE soil_reports SET status = 'running' "
                                        "WHERE id = ?1 AND status IN ('queued', 'running')");
            statement.bindInteger(1, soilReportId);
            statement.run();
            if (connection.changes() != 1) throw StoreError("it is not queued or running");
        });
}

void Store::finishSoilReport(std::int64_t soilReportId, const SoilReportOutcome& outcome) {
    impl_->pool.write(
        describeSoilReport("finishing", soilReportId), [&](sqlite::Connection& connection) {
            checkFinishing("soil report", outcome.status, outcome.reportJson.has_value(),
                           "a report", outcome.failureReason.has_value());
            sqlite::Statement statement(connection,
                                        "UPDATE soil_reports SET status = ?1, report_json = ?2, "
                                        "failure_reason = ?3, finished_at = ?4 "
                                        "WHERE id = ?5 AND status IN ('queued', 'running')");
            statement.bindText(1, statusName(outcome.status))
                .bindOptionalText(2, outcome.reportJson)
                .bindOptionalText(3, outcome.failureReason)
                .bindInteger(4, nowMs())
                .bindInteger(5, soilReportId);
            statement.run();
            if (connection.changes() != 1) throw StoreError("it is not queued or running");
        });
}

std::optional<SoilReportDetail> Store::getSoilReport(std::int64_t soilReportId) {
    return impl_->pool.read(
        describeSoilReport("reading", soilReportId),
        [&](sqlite::Connection& connection) { return selectSoilReport(connection, soilReportId); });
}

Page<SoilReportRecord> Store::listSoilReports(const Paging& paging) {
    checkPaging(paging);
    return impl_->pool.read("listing soil reports", [&](sqlite::Connection& connection) {
        static const std::string pageSql =
            std::string(kSelectSoilReports) + "GROUP BY s.id ORDER BY s.id DESC LIMIT ?1 OFFSET ?2";
        sqlite::Statement rows(connection, pageSql);
        rows.bindInteger(1, paging.limit).bindInteger(2, paging.offset);
        sqlite::Statement count(connection, "SELECT COUNT(*) FROM soil_reports");
        return readPage(rows, readSoilReport, count);
    });
}

}  // namespace graincal::db
