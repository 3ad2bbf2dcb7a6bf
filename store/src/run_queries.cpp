// Reading runs: the cache lookup, a run by id with or without its curves, and filtered pages.

#include <nlohmann/json.hpp>

#include <map>

#include "curve_encoding.hpp"
#include "run_rows.hpp"
#include "store_impl.hpp"

namespace graincal::db {
namespace {

// One static statement serves every filter combination: a NULL parameter means "any". A run
// whose outcome is kept (finished, the store could not record it yet) is filtered by the status
// it shows, the kept one: ?5 maps "k<id>" to it, and applies while the row is unfinished.
constexpr std::string_view kRunFilter =
    "WHERE (?1 IS NULL OR COALESCE(CASE WHEN status IN ('queued', 'running') THEN "
    "json_extract(?5, '$.k' || id) END, status) = ?1) AND (?2 IS NULL OR kind = ?2) ";

void bindRunFilter(sqlite::Statement& statement, const RunFilter& filter,
                   const std::map<std::int64_t, KeptOutcome>& kept) {
    if (filter.status) {
        statement.bindText(1, statusName(*filter.status));
    } else {
        statement.bindNull(1);
    }
    statement.bindOptionalText(2, filter.kind);
    nlohmann::json shown = nlohmann::json::object();
    for (const auto& [runId, outcome] : kept)
        shown["k" + std::to_string(runId)] = statusName(outcome.outcome.status);
    statement.bindText(5, shown.dump());
}

}  // namespace

std::optional<RunRecord> Store::findCachedRun(const RunRequest& request) {
    if (!request.reusable) return std::nullopt;
    const std::string specHash = impl_->options.specHasher(request.specJson);
    return impl_->pool.read("looking up the cache", [&](sqlite::Connection& connection) {
        return findFinishedRun(connection, request, specHash);
    });
}

std::optional<RunRecord> Store::getRun(std::int64_t runId) {
    const auto kept = impl_->kept.snapshot();
    std::optional<RunRecord> run =
        impl_->pool.read("reading run " + std::to_string(runId),
                         [&](sqlite::Connection& connection) -> std::optional<RunRecord> {
                             static const std::string sql = selectRuns("WHERE id = ?1");
                             return selectById(connection, sql, runId, readRun);
                         });
    if (run) KeptOutcomes::overlay(*run, kept);
    return run;
}

std::vector<Curve> Store::getRunCurves(std::int64_t runId) {
    if (auto kept = impl_->kept.curves(runId)) return std::move(*kept);
    return impl_->pool.read(
        "reading the curves of run " + std::to_string(runId), [&](sqlite::Connection& connection) {
            sqlite::Statement statement(connection,
                                        "SELECT name, columns_json, samples FROM run_curves "
                                        "WHERE run_id = ?1 ORDER BY position");
            statement.bindInteger(1, runId);
            std::vector<Curve> curves;
            while (statement.step()) {
                curves.push_back({statement.text(0), decodeColumns(statement.text(1)),
                                  decodeSamples(statement.blob(2))});
            }
            return curves;
        });
}

Page<RunRecord> Store::listRuns(const RunFilter& filter) {
    checkPaging(filter.paging);
    const auto kept = impl_->kept.snapshot();
    Page<RunRecord> listed = impl_->pool.read("listing runs", [&](sqlite::Connection& connection) {
        static const std::string pageSql =
            selectRuns(std::string(kRunFilter) + "ORDER BY id DESC LIMIT ?3 OFFSET ?4");
        static const std::string countSql = "SELECT COUNT(*) FROM runs " + std::string(kRunFilter);
        sqlite::Statement rows(connection, pageSql);
        bindRunFilter(rows, filter, kept);
        rows.bindInteger(3, filter.paging.limit).bindInteger(4, filter.paging.offset);
        sqlite::Statement count(connection, countSql);
        bindRunFilter(count, filter, kept);
        return readPage(rows, readRun, count);
    });
    for (RunRecord& run : listed.items)
        KeptOutcomes::overlay(run, kept);
    return listed;
}

}  // namespace graincal::db
