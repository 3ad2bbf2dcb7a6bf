// Sweeps: a design of experiments whose points are runs. Creating one submits every point
// through the run cache and links it, all in one transaction, so a sweep is stored whole or not
// at all. Progress is never stored twice: the counts come from the runs' own statuses.

#include "clock.hpp"
#include "run_rows.hpp"
#include "store_impl.hpp"

namespace graincal::db {
namespace {

// A sweep row with the status counts of its points' runs, for one sweep or a page of them.
constexpr std::string_view kSelectSweeps =
    "SELECT s.id, s.spec_json, s.status, s.created_at, s.finished_at, "
    "COALESCE(SUM(r.status = 'queued'), 0), COALESCE(SUM(r.status = 'running'), 0), "
    "COALESCE(SUM(r.status = 'ok'), 0), COALESCE(SUM(r.status = 'failed'), 0), "
    "COALESCE(SUM(r.status = 'cancelled'), 0) "
    "FROM sweeps s LEFT JOIN sweep_runs sr ON sr.sweep_id = s.id "
    "LEFT JOIN runs r ON r.id = sr.run_id ";

SweepRecord readSweep(const sqlite::Statement& statement) {
    SweepRecord sweep;
    sweep.id = statement.integer(0);
    sweep.specJson = statement.text(1);
    sweep.status = readStatus(statement, 2);
    sweep.createdAtMs = statement.integer(3);
    sweep.finishedAtMs = statement.optionalInteger(4);
    sweep.runCounts = {statement.integer(5), statement.integer(6), statement.integer(7),
                       statement.integer(8), statement.integer(9)};
    return sweep;
}

std::optional<SweepDetail> selectSweep(sqlite::Connection& connection, std::int64_t sweepId) {
    static const std::string sweepSql =
        std::string(kSelectSweeps) + "WHERE s.id = ?1 GROUP BY s.id";
    sqlite::Statement sweepRow(connection, sweepSql);
    sweepRow.bindInteger(1, sweepId);
    if (!sweepRow.step()) return std::nullopt;
    SweepDetail detail{readSweep(sweepRow), {}};

    sqlite::Statement runs(connection,
                           "SELECT sr.position, sr.run_id, sr.design_parameters_json, r.status, "
                           "r.progress FROM sweep_runs sr JOIN runs r ON r.id = sr.run_id "
                           "WHERE sr.sweep_id = ?1 ORDER BY sr.position");
    runs.bindInteger(1, sweepId);
    while (runs.step()) {
        detail.runs.push_back(
            {runs.integer(0), runs.integer(1), runs.text(2), readStatus(runs, 3), runs.real(4)});
    }
    return detail;
}

std::int64_t insertSweep(sqlite::Connection& connection, std::string_view specJson) {
    sqlite::Statement statement(connection,
                                "INSERT INTO sweeps (spec_json, status, created_at) "
                                "VALUES (?1, 'queued', ?2) RETURNING id");
    statement.bindText(1, specJson).bindInteger(2, nowMs());
    if (!statement.step()) connection.fail("inserting a sweep");
    const std::int64_t sweepId = statement.integer(0);
    statement.run();
    return sweepId;
}

}  // namespace

SweepDetail Store::createSweep(const SweepRequest& request) {
    if (request.points.empty()) throw StoreError("creating a sweep: it has no points");
    std::vector<std::string> specHashes;
    specHashes.reserve(request.points.size());
    for (const SweepPoint& point : request.points) {
        specHashes.push_back(impl_->options.specHasher(point.run.specJson));
    }
    return impl_->pool.write("creating a sweep", [&](sqlite::Connection& connection) {
        const std::int64_t sweepId = insertSweep(connection, request.specJson);
        sqlite::Statement link(connection,
                               "INSERT INTO sweep_runs "
                               "(sweep_id, position, run_id, design_parameters_json) "
                               "VALUES (?1, ?2, ?3, ?4)");
        for (std::size_t position = 0; position < request.points.size(); ++position) {
            const SweepPoint& point = request.points[position];
            try {
                const RunSubmission submission =
                    submitRunIn(connection, point.run, specHashes[position]);
                link.bindInteger(1, sweepId)
                    .bindInteger(2, static_cast<std::int64_t>(position))
                    .bindInteger(3, submission.run.id)
                    .bindText(4, point.designParametersJson);
                link.run();
                link.reset();
            } catch (const StoreError& error) {
                throw StoreError("point " + std::to_string(position) + ": " + error.what(),
                                 error.sqliteCode());
            }
        }
        return *selectSweep(connection, sweepId);
    });
}

void Store::updateSweepStatus(std::int64_t sweepId, JobStatus status) {
    impl_->pool.write(
        "updating the status of sweep " + std::to_string(sweepId),
        [&](sqlite::Connection& connection) {
            sqlite::Statement statement(connection,
                                        "UPDATE sweeps SET status = ?1, finished_at = ?2 "
                                        "WHERE id = ?3");
            statement.bindText(1, statusName(status))
                .bindOptionalInteger(2, isFinished(status) ? std::optional(nowMs()) : std::nullopt)
                .bindInteger(3, sweepId);
            statement.run();
            if (connection.changes() != 1) throw StoreError("no such sweep");
        });
}

std::optional<SweepDetail> Store::getSweep(std::int64_t sweepId) {
    return impl_->pool.read(
        "reading sweep " + std::to_string(sweepId),
        [&](sqlite::Connection& connection) { return selectSweep(connection, sweepId); });
}

Page<SweepRecord> Store::listSweeps(const Paging& paging) {
    checkPaging(paging);
    return impl_->pool.read("listing sweeps", [&](sqlite::Connection& connection) {
        static const std::string pageSql =
            std::string(kSelectSweeps) + "GROUP BY s.id ORDER BY s.id DESC LIMIT ?1 OFFSET ?2";
        sqlite::Statement rows(connection, pageSql);
        rows.bindInteger(1, paging.limit).bindInteger(2, paging.offset);
        sqlite::Statement count(connection, "SELECT COUNT(*) FROM sweeps");
        return readPage(rows, readSweep, count);
    });
}

}  // namespace graincal::db
