#pragma once
// Packings kept in the SQLite store: the hooks that make runLab read a packing the store already
// holds and keep the ones it generates. Neither direction may fail a run: a packing that cannot
// be read is generated again, one that cannot be kept is only reported to `log`.

#include "graincal/lab/runner.hpp"
#include "graincal/store/store.hpp"

#include <functional>
#include <string>

namespace graincal::lab {

/// Points the packing hooks at `store` (which must outlive them).
void usePackingStore(LabHooks& hooks, db::Store& store,
                     const std::string& version = engineVersion(),
                     std::function<void(const std::string&)> log = {});

}  // namespace graincal::lab
