#pragma once
// What a command says, and the exit code it ends with, when the store refuses to open: the same
// for `graincal serve`, `sweep`, `calibrate` and `store check`, so a script or a service manager
// can tell a damaged file (restore a backup) from a newer one (upgrade graincal) from a file that
// cannot be written now (free the disk, stop the other writer) without reading the sentence.

#include <string>

#include "graincal/store/store.hpp"

namespace graincal::service {

inline constexpr int kExitStoreDamaged = 3;
inline constexpr int kExitStoreNewer = 4;
inline constexpr int kExitStoreUnwritable = 5;

/// kExitStoreNewer, kExitStoreDamaged, kExitStoreUnwritable (full, read-only, busy, I/O error),
/// or 1 for anything else.
int storeRefusalExitCode(const db::StoreError& error);
/// The refusal with what to do about it, for stderr.
std::string storeRefusalMessage(const db::StoreError& error, const std::string& databasePath);

}  // namespace graincal::service
