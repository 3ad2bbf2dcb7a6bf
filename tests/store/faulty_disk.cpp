#include "faulty_disk.hpp"

#include <atomic>
#include <stdexcept>

namespace graincal::db::testing {
namespace {

struct FaultState {
    std::atomic<bool> full{false};
    std::atomic<int> writesUntilFailure{0};  // 0: none planned
    std::atomic<int> failureCode{SQLITE_IOERR_WRITE};
    std::atomic<int> refused{0};
};

FaultState state;
sqlite3_vfs* real = nullptr;
sqlite3_vfs faulty{};

// The wrapped file sits right after ours in the memory SQLite allocates (szOsFile covers both).
struct FaultyFile {
    sqlite3_file base;
    sqlite3_file* real;
};

sqlite3_file* inner(sqlite3_file* file) {
    return reinterpret_cast<FaultyFile*>(file)->real;
}

int refuse(int code) {
    ++state.refused;
    return code;
}

int faultyWrite(sqlite3_file* file, const void* data, int amount, sqlite3_int64 offset) {
    if (const int planned = state.writesUntilFailure.load(); planned > 0) {
        if (state.writesUntilFailure.fetch_sub(1) == 1) return refuse(state.failureCode);
    }
    if (state.full) {
        sqlite3_int64 size = 0;
        if (const int code = inner(file)->pMethods->xFileSize(inner(file), &size);
            code != SQLITE_OK) {
            return code;
        }
        if (offset + amount > size) return refuse(SQLITE_FULL);
    }
    return inner(file)->pMethods->xWrite(inner(file), data, amount, offset);
}

int faultyClose(sqlite3_file* file) {
    return inner(file)->pMethods->xClose(inner(file));
}
int faultyRead(sqlite3_file* file, void* data, int amount, sqlite3_int64 offset) {
    return inner(file)->pMethods->xRead(inner(file), data, amount, offset);
}
int faultyTruncate(sqlite3_file* file, sqlite3_int64 size) {
    return inner(file)->pMethods->xTruncate(inner(file), size);
}
int faultySync(sqlite3_file* file, int flags) {
    return inner(file)->pMethods->xSync(inner(file), flags);
}
int faultyFileSize(sqlite3_file* file, sqlite3_int64* size) {
    return inner(file)->pMethods->xFileSize(inner(file), size);
}
int faultyLock(sqlite3_file* file, int lock) {
    return inner(file)->pMethods->xLock(inner(file), lock);
}
int faultyUnlock(sqlite3_file* file, int lock) {
    return inner(file)->pMethods->xUnlock(inner(file), lock);
}
int faultyCheckReservedLock(sqlite3_file* file, int* out) {
    return inner(file)->pMethods->xCheckReservedLock(inner(file), out);
}
int faultyFileControl(sqlite3_file* file, int op, void* argument) {
    return inner(file)->pMethods->xFileControl(inner(file), op, argument);
}
int faultySectorSize(sqlite3_file* file) {
    return inner(file)->pMethods->xSectorSize(inner(file));
}
int faultyDeviceCharacteristics(sqlite3_file* file) {
    return inner(file)->pMethods->xDeviceCharacteristics(inner(file));
}
int faultyShmMap(sqlite3_file* file, int region, int size, int extend, void volatile** out) {
    return inner(file)->pMethods->xShmMap(inner(file), region, size, extend, out);
}
int faultyShmLock(sqlite3_file* file, int offset, int n, int flags) {
    return inner(file)->pMethods->xShmLock(inner(file), offset, n, flags);
}
void faultyShmBarrier(sqlite3_file* file) {
    inner(file)->pMethods->xShmBarrier(inner(file));
}
int faultyShmUnmap(sqlite3_file* file, int deleteFlag) {
    return inner(file)->pMethods->xShmUnmap(inner(file), deleteFlag);
}
// No memory-mapped reads: every page then comes through xRead and every write through xWrite.
int faultyFetch(sqlite3_file*, sqlite3_int64, int, void** out) {
    *out = nullptr;
    return SQLITE_OK;
}
int faultyUnfetch(sqlite3_file*, sqlite3_int64, void*) {
    return SQLITE_OK;
}

const sqlite3_io_methods kMethods = {
    3,
    faultyClose,
    faultyRead,
    faultyWrite,
    faultyTruncate,
    faultySync,
    faultyFileSize,
    faultyLock,
    faultyUnlock,
    faultyCheckReservedLock,
    faultyFileControl,
    faultySectorSize,
    faultyDeviceCharacteristics,
    faultyShmMap,
    faultyShmLock,
    faultyShmBarrier,
    faultyShmUnmap,
    faultyFetch,
    faultyUnfetch,
};

int faultyOpen(sqlite3_vfs*, sqlite3_filename name, sqlite3_file* file, int flags, int* outFlags) {
    auto* ours = reinterpret_cast<FaultyFile*>(file);
    ours->real = reinterpret_cast<sqlite3_file*>(ours + 1);
    const int code = real->xOpen(real, name, ours->real, flags, outFlags);
    ours->base.pMethods = ours->real->pMethods ? &kMethods : nullptr;
    return code;
}

int faultyDelete(sqlite3_vfs*, const char* name, int syncDir) {
    return real->xDelete(real, name, syncDir);
}
int faultyAccess(sqlite3_vfs*, const char* name, int flags, int* out) {
    return real->xAccess(real, name, flags, out);
}
int faultyFullPathname(sqlite3_vfs*, const char* name, int size, char* out) {
    return real->xFullPathname(real, name, size, out);
}
void* faultyDlOpen(sqlite3_vfs*, const char* name) {
    return real->xDlOpen(real, name);
}
void faultyDlError(sqlite3_vfs*, int size, char* out) {
    real->xDlError(real, size, out);
}
void (*faultyDlSym(sqlite3_vfs*, void* library, const char* symbol))(void) {
    return real->xDlSym(real, library, symbol);
}
void faultyDlClose(sqlite3_vfs*, void* library) {
    real->xDlClose(real, library);
}
int faultyRandomness(sqlite3_vfs*, int size, char* out) {
    return real->xRandomness(real, size, out);
}
int faultySleep(sqlite3_vfs*, int microseconds) {
    return real->xSleep(real, microseconds);
}
int faultyCurrentTime(sqlite3_vfs*, double* out) {
    return real->xCurrentTime(real, out);
}
int faultyGetLastError(sqlite3_vfs*, int size, char* out) {
    return real->xGetLastError(real, size, out);
}
int faultyCurrentTimeInt64(sqlite3_vfs*, sqlite3_int64* out) {
    return real->xCurrentTimeInt64(real, out);
}

}  // namespace

FaultyDisk::FaultyDisk() {
    if (real) throw std::logic_error("one FaultyDisk at a time");
    sqlite3_initialize();
    real = sqlite3_vfs_find(nullptr);
    faulty = sqlite3_vfs{};
    faulty.iVersion = 2;
    faulty.szOsFile = static_cast<int>(sizeof(FaultyFile)) + real->szOsFile;
    faulty.mxPathname = real->mxPathname;
    faulty.zName = "graincal-faulty-disk";
    faulty.xOpen = faultyOpen;
    faulty.xDelete = faultyDelete;
    faulty.xAccess = faultyAccess;
    faulty.xFullPathname = faultyFullPathname;
    faulty.xDlOpen = faultyDlOpen;
    faulty.xDlError = faultyDlError;
    faulty.xDlSym = faultyDlSym;
    faulty.xDlClose = faultyDlClose;
    faulty.xRandomness = faultyRandomness;
    faulty.xSleep = faultySleep;
    faulty.xCurrentTime = faultyCurrentTime;
    faulty.xGetLastError = faultyGetLastError;
    faulty.xCurrentTimeInt64 = faultyCurrentTimeInt64;
    heal();
    state.refused = 0;
    sqlite3_vfs_register(&faulty, 1);
}

FaultyDisk::~FaultyDisk() {
    sqlite3_vfs_unregister(&faulty);
    sqlite3_vfs_register(real, 1);
    real = nullptr;
}

void FaultyDisk::fill() {
    state.full = true;
}

void FaultyDisk::failWrite(int nth, int code) {
    state.failureCode = code;
    state.writesUntilFailure = nth;
}

void FaultyDisk::heal() {
    state.full = false;
    state.writesUntilFailure = 0;
}

int FaultyDisk::refusedWrites() const {
    return state.refused;
}

}  // namespace graincal::db::testing
