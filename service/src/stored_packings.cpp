#include "graincal/service/stored_packings.hpp"

namespace graincal::service {

void usePackingStore(LabHooks& hooks, db::Store& store) {
    hooks.loadPacking = [&store](const std::string& key) {
        const auto found = store.getPacking(key);
        return found ? found->packing.data : std::string();
    };
    hooks.storePacking = [&store](const StoredPacking& p) {
        store.putPacking({p.key, engineVersion(), p.specJson, p.text, std::int64_t(p.particles),
                          p.porosity, p.coordinationNumber});
    };
}

}  // namespace graincal::service
