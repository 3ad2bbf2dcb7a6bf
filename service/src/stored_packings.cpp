#include "graincal/service/stored_packings.hpp"

#include <iostream>

namespace graincal::service {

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
}

}  // namespace graincal::service
