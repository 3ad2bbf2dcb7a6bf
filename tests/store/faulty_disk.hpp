#pragma once
// Fault injection for the store's tests: an SQLite VFS that wraps the default one and, while
// told to, refuses writes the way a failing disk does. It is registered as the default VFS for
// its lifetime, so a Store (or a whole Server) opened meanwhile writes through it unchanged.
//
// Chosen over a real small filesystem because a test may not mount one, and over SQLITE_FCNTL
// hooks because it acts where the disk does, under every file SQLite writes (database, WAL,
// journal), so the store meets its faults at the very calls a full disk would refuse.
//   fill():               a full disk: a write inside a file's current size lands (its blocks
//                          exist), a write that would grow a file fails with SQLITE_FULL.
//   failWrite(n, code):   the n-th write from now fails with `code` (e.g. SQLITE_IOERR_WRITE),
//                          once; the others land.
//   heal():               writes land again.

#include <sqlite3.h>

namespace graincal::db::testing {

class FaultyDisk {
  public:
    FaultyDisk();
    ~FaultyDisk();
    FaultyDisk(const FaultyDisk&) = delete;
    FaultyDisk& operator=(const FaultyDisk&) = delete;

    void fill();
    void failWrite(int nth, int code);
    void heal();
    // Writes refused so far: a test can check the fault was met, not merely set up.
    int refusedWrites() const;
};

}  // namespace graincal::db::testing
