#include "graincal/lab/stored_packings.hpp"

#include <iostream>

namespace graincal::lab {

void usePackingStore(LabHooks& hooks, db::Store& store, const std::string& version,
                     std::function<void(const std::string&)> log) {
    if (!log) log = [](const std::string& line) { std::cerr << line << "\n"; };
    hooks.loadPacking = [&store, log](const std::string& key) {
        try {
            const auto found = store.getPacking(key);
            return found ? found->packing.data : std::string();
        } catch (const std::exception& error) {
            log("packing " + key + " not read: " + error.what());
            return std::string();
        }
    };
    hooks.storePacking = [&store, version, log](const StoredPacking& p) {
        try {
            store.putPacking({p.key, version, p.specJson, p.text, std::int64_t(p.particles),
                              p.porosity, p.coordinationNumber});
        } catch (const std::exception& error) {
            log("packing " + p.key + " not kept: " + error.what());
        }
    };
    hooks.loadGenerationTrials = [&store, log](const std::string& relation) {
        std::vector<lab::GenerationTrial> learned;
        try {
            for (const auto& t : store.packingTrials(relation))
                learned.push_back({radians(t.generationFrictionDeg), t.porosity});
        } catch (const std::exception& error) {
            log("packing trials " + relation + " not read: " + error.what());
        }
        return learned;
    };
    hooks.storeGenerationTrials = [&store, log](const std::string& relation, std::uint64_t seed,
                                                double target,
                                                const std::vector<lab::GenerationTrial>& trials) {
        std::vector<db::PackingTrial> rows;
        for (const auto& t : trials)
            rows.push_back({relation, std::int64_t(seed), target, degrees(t.friction), t.porosity});
        try {
            store.addPackingTrials(rows);
        } catch (const std::exception& error) {
            log("packing trials " + relation + " not kept: " + error.what());
        }
    };
}

}  // namespace graincal::lab
