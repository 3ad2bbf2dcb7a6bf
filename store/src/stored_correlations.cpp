// Fitted correlations. A correlation is named within its sweep; putting one again replaces the
// fit (a refit of the same sweep), keeping its id, and a batch is put whole or not at all.

#include "clock.hpp"
#include "store_impl.hpp"

namespace graincal::db {
namespace {

constexpr std::string_view kCorrelationColumns =
    "id, name, form, parameters_json, r_squared, valid_range_json, sweep_id, fitted_at";

CorrelationRecord readCorrelation(const sqlite::Statement& statement) {
    CorrelationRecord record;
    record.id = statement.integer(0);
    record.correlation.name = statement.text(1);
    record.correlation.form = statement.text(2);
    record.correlation.parametersJson = statement.text(3);
    record.correlation.rSquared = statement.real(4);
    record.correlation.validRangeJson = statement.text(5);
    record.correlation.sweepId = statement.integer(6);
    record.fittedAtMs = statement.integer(7);
    return record;
}

}  // namespace

std::vector<CorrelationRecord> Store::putCorrelations(
    const std::vector<Correlation>& correlations) {
    return impl_->pool.write("putting correlations", [&](sqlite::Connection& connection) {
        static const std::string sql =
            "INSERT INTO correlations "
            "(name, form, parameters_json, r_squared, valid_range_json, sweep_id, fitted_at) "
            "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7) "
            "ON CONFLICT (sweep_id, name) DO UPDATE SET form = excluded.form, "
            "parameters_json = excluded.parameters_json, r_squared = excluded.r_squared, "
            "valid_range_json = excluded.valid_range_json, fitted_at = excluded.fitted_at "
            "RETURNING " +
            std::string(kCorrelationColumns);
        sqlite::Statement statement(connection, sql);
        std::vector<CorrelationRecord> records;
        for (const Correlation& correlation : correlations) {
            try {
                statement.bindText(1, correlation.name)
                    .bindText(2, correlation.form)
                    .bindText(3, correlation.parametersJson)
                    .bindReal(4, correlation.rSquared)
                    .bindText(5, correlation.validRangeJson)
                    .bindInteger(6, correlation.sweepId)
                    .bindInteger(7, nowMs());
                if (!statement.step()) connection.fail("upserting");
                records.push_back(readCorrelation(statement));
                statement.run();
                statement.reset();
            } catch (const StoreError& error) {
                throw StoreError("'" + correlation.name + "' of sweep " +
                                     std::to_string(correlation.sweepId) + ": " + error.what(),
                                 error.sqliteCode());
            }
        }
        return records;
    });
}

std::optional<CorrelationRecord> Store::getCorrelation(std::int64_t correlationId) {
    return impl_->pool.read(
        "reading correlation " + std::to_string(correlationId),
        [&](sqlite::Connection& connection) -> std::optional<CorrelationRecord> {
            static const std::string sql =
                "SELECT " + std::string(kCorrelationColumns) + " FROM correlations WHERE id = ?1";
            return selectById(connection, sql, correlationId, readCorrelation);
        });
}

std::vector<CorrelationRecord> Store::listCorrelations(std::optional<std::int64_t> sweepId) {
    return impl_->pool.read("listing correlations", [&](sqlite::Connection& connection) {
        static const std::string sql = "SELECT " + std::string(kCorrelationColumns) +
                                       " FROM correlations WHERE (?1 IS NULL OR sweep_id = ?1) "
                                       "ORDER BY sweep_id, name";
        sqlite::Statement statement(connection, sql);
        statement.bindOptionalInteger(1, sweepId);
        std::vector<CorrelationRecord> records;
        while (statement.step())
            records.push_back(readCorrelation(statement));
        return records;
    });
}

}  // namespace graincal::db
