// Packings: the settled particle assemblies later tests start from, keyed by a hash of what
// made them. The first packing put under a key is kept; a second put of the same spec is a
// no-op (two workers may race to build it), and a different spec under the same key, a hash
// collision or a caller's mistake, is refused rather than overwritten.

#include "clock.hpp"
#include "store_impl.hpp"

namespace graincal::db {

bool Store::putPacking(const Packing& packing) {
    return impl_->pool.write("putting packing " + packing.key, [&](sqlite::Connection& connection) {
        sqlite::Statement insert(
            connection,
            "INSERT INTO packings (key, engine_version, spec_json, data, particle_count, "
            "porosity, coordination_number, created_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8) "
            "ON CONFLICT (key) DO NOTHING");
        insert.bindText(1, packing.key)
            .bindText(2, packing.engineVersion)
            .bindText(3, packing.specJson)
            .bindBlob(4, packing.data)
            .bindInteger(5, packing.particleCount)
            .bindReal(6, packing.porosity)
            .bindReal(7, packing.coordinationNumber)
            .bindInteger(8, nowMs());
        insert.run();
        if (connection.changes() == 1) return true;

        sqlite::Statement existing(connection,
                                   "SELECT 1 FROM packings WHERE key = ?1 AND spec_json = ?2 "
                                   "AND engine_version = ?3");
        existing.bindText(1, packing.key)
            .bindText(2, packing.specJson)
            .bindText(3, packing.engineVersion);
        if (!existing.step()) {
            throw StoreError(
                "the key already names a packing made from a different spec or "
                "engine version");
        }
        return false;
    });
}

std::optional<PackingRecord> Store::getPacking(std::string_view key) {
    return impl_->pool.read(
        "reading packing " + std::string(key),
        [&](sqlite::Connection& connection) -> std::optional<PackingRecord> {
            sqlite::Statement statement(
                connection,
                "SELECT key, engine_version, spec_json, data, particle_count, porosity, "
                "coordination_number, created_at FROM packings WHERE key = ?1");
            statement.bindText(1, key);
            if (!statement.step()) return std::nullopt;
            PackingRecord record;
            record.packing.key = statement.text(0);
            record.packing.engineVersion = statement.text(1);
            record.packing.specJson = statement.text(2);
            record.packing.data = statement.blob(3);
            record.packing.particleCount = statement.integer(4);
            record.packing.porosity = statement.real(5);
            record.packing.coordinationNumber = statement.real(6);
            record.createdAtMs = statement.integer(7);
            return record;
        });
}

void Store::addPackingTrials(const std::vector<PackingTrial>& trials) {
    if (trials.empty()) return;
    impl_->pool.write("adding packing trials", [&](sqlite::Connection& connection) {
        sqlite::Statement insert(
            connection,
            "INSERT INTO packing_trials (relation_key, seed, target_porosity, "
            "generation_friction_deg, porosity, created_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
        const std::int64_t now = nowMs();
        for (const auto& t : trials) {
            insert.reset();
            insert.bindText(1, t.relationKey)
                .bindInteger(2, t.seed)
                .bindReal(3, t.targetPorosity)
                .bindReal(4, t.generationFrictionDeg)
                .bindReal(5, t.porosity)
                .bindInteger(6, now);
            insert.run();
        }
        return true;
    });
}

std::vector<PackingTrial> Store::packingTrials(std::string_view relationKey, std::int64_t limit) {
    return impl_->pool.read("reading packing trials", [&](sqlite::Connection& connection) {
        sqlite::Statement statement(
            connection,
            "SELECT relation_key, seed, target_porosity, generation_friction_deg, porosity "
            "FROM packing_trials WHERE relation_key = ?1 ORDER BY id DESC LIMIT ?2");
        statement.bindText(1, relationKey).bindInteger(2, limit);
        std::vector<PackingTrial> trials;
        while (statement.step())
            trials.push_back({statement.text(0), statement.integer(1), statement.real(2),
                              statement.real(3), statement.real(4)});
        return trials;
    });
}

}  // namespace graincal::db
