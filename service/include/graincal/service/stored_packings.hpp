#pragma once
// Packings kept in the SQLite store: the hooks that make runLab read a packing the store already
// holds and keep the ones it generates.

#include "graincal/db/store.hpp"
#include "graincal/service/lab_runner.hpp"

namespace graincal::service {

/// Points the packing hooks at `store` (which must outlive them).
void usePackingStore(LabHooks& hooks, db::Store& store);

}  // namespace graincal::service
