#include "connection_pool.hpp"

#include <utility>

namespace graincal::db {

ConnectionPool::ConnectionPool(sqlite::Connection writer, const std::filesystem::path& path,
                               std::chrono::milliseconds busyTimeout, int readerCount,
                               std::chrono::milliseconds busyRetryBudget)
    : writer_(std::move(writer)), busyRetryBudget_(busyRetryBudget), readerCount_(readerCount) {
    if (readerCount < 1) {
        throw StoreError("the store needs at least one reader connection, got " +
                         std::to_string(readerCount));
    }
    for (int index = 0; index < readerCount; ++index) {
        idleReaders_.push_back(std::make_unique<sqlite::Connection>(
            path, sqlite::Connection::Access::queryOnly, busyTimeout));
    }
}

void ConnectionPool::noteWrite(const StoreError* failure) {
    std::lock_guard lock(healthMutex_);
    if (!failure) {
        lastWrite_.condition = StoreCondition::ok;
        lastWrite_.sqliteCode = 0;
        lastWrite_.message.clear();
        return;
    }
    const StoreCondition condition = conditionOf(failure->sqliteCode());
    if (condition == StoreCondition::ok) return;
    lastWrite_.condition = condition;
    lastWrite_.sqliteCode = failure->sqliteCode();
    lastWrite_.message = failure->what();
}

StoreHealth ConnectionPool::lastWrite() const {
    std::lock_guard lock(healthMutex_);
    return lastWrite_;
}

ConnectionPool::ReaderLease::ReaderLease(ConnectionPool& pool) : pool_(pool) {
    std::unique_lock lock(pool_.readersMutex_);
    pool_.readerReturned_.wait(lock, [this] { return !pool_.idleReaders_.empty(); });
    connection_ = std::move(pool_.idleReaders_.back());
    pool_.idleReaders_.pop_back();
}

ConnectionPool::ReaderLease::~ReaderLease() {
    {
        std::lock_guard lock(pool_.readersMutex_);
        pool_.idleReaders_.push_back(std::move(connection_));
    }
    pool_.readerReturned_.notify_one();
}

}  // namespace graincal::db
