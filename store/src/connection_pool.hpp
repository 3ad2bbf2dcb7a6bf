#pragma once
// The store's connections (the design is in store.hpp): one writer behind a mutex, every write
// in a BEGIN IMMEDIATE transaction; a fixed pool of query-only readers, each lent to one thread
// at a time for a read transaction (a consistent snapshot across the queries of one call).
// A failure anywhere in the work rolls its transaction back and is reported as
// "<action>: <cause>".
//
// Faults. A write that finds the file locked by another connection past the busy timeout is
// tried again, whole, with growing pauses until the retry budget is spent: the work is a pure
// function of the connection, so running it twice after a rollback is safe. Each write's verdict
// (ok, or the condition SQLite's code means) is kept for health(). Before each write the pool
// runs the store's pending work (kept run outcomes), so what waits goes in as soon as writes do.

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <type_traits>
#include <vector>

#include "graincal/store/store.hpp"
#include "sqlite.hpp"

namespace graincal::db {

class ConnectionPool {
  public:
    // Takes the writer (already migrated) and opens readerCount readers on the same file.
    ConnectionPool(sqlite::Connection writer, const std::filesystem::path& path,
                   std::chrono::milliseconds busyTimeout, int readerCount,
                   std::chrono::milliseconds busyRetryBudget);

    template <class Work>
    auto write(std::string_view action, Work&& work) {
        std::lock_guard lock(writerMutex_);
        if (beforeWrite_) beforeWrite_(writer_);
        return withBusyRetries(
            [&] { return inTransaction(writer_, sqlite::Transaction::Mode::write, action, work); });
    }

    // Runs under the writer lock before every write, on the writer; it opens its own
    // transactions and must not throw.
    void setBeforeWrite(std::function<void(sqlite::Connection&)> work) {
        beforeWrite_ = std::move(work);
    }
    // What the last write met; a StoreError without an SQLite code changes nothing.
    void noteWrite(const StoreError* failure);
    StoreHealth lastWrite() const;

    template <class Work>
    auto read(std::string_view action, Work&& work) {
        ReaderLease lease(*this);
        return inTransaction(lease.connection(), sqlite::Transaction::Mode::read, action, work);
    }

    int readerCount() const { return readerCount_; }

  private:
    class ReaderLease {
      public:
        explicit ReaderLease(ConnectionPool& pool);
        ~ReaderLease();
        ReaderLease(const ReaderLease&) = delete;
        ReaderLease& operator=(const ReaderLease&) = delete;
        sqlite::Connection& connection() { return *connection_; }

      private:
        ConnectionPool& pool_;
        std::unique_ptr<sqlite::Connection> connection_;
    };

    template <class Work>
    static auto inTransaction(sqlite::Connection& connection, sqlite::Transaction::Mode mode,
                              std::string_view action, Work& work) {
        try {
            sqlite::Transaction transaction(connection, mode);
            if constexpr (std::is_void_v<std::invoke_result_t<Work&, sqlite::Connection&>>) {
                work(connection);
                transaction.commit();
            } else {
                auto result = work(connection);
                transaction.commit();
                return result;
            }
        } catch (const StoreError& error) {
            throw StoreError(std::string(action) + ": " + error.what(), error.sqliteCode());
        }
    }

    template <class Attempt>
    auto withBusyRetries(Attempt&& attempt) {
        using Clock = std::chrono::steady_clock;
        const Clock::time_point deadline = Clock::now() + busyRetryBudget_;
        std::chrono::milliseconds pause{25};
        // Only a write that changed rows shows the file takes writes: a claim that finds no
        // queued run commits nothing and would pass on a full disk.
        const auto noteIfWritten = [this, before = sqlite3_total_changes64(writer_.handle())] {
            if (sqlite3_total_changes64(writer_.handle()) != before) noteWrite(nullptr);
        };
        while (true) {
            try {
                if constexpr (std::is_void_v<std::invoke_result_t<Attempt&>>) {
                    attempt();
                    noteIfWritten();
                    return;
                } else {
                    auto result = attempt();
                    noteIfWritten();
                    return result;
                }
            } catch (const StoreError& error) {
                if (conditionOf(error.sqliteCode()) != StoreCondition::busy ||
                    Clock::now() + pause > deadline) {
                    noteWrite(&error);
                    throw;
                }
            }
            std::this_thread::sleep_for(pause);
            pause = std::min(pause * 2, std::chrono::milliseconds(1000));
        }
    }

    std::mutex writerMutex_;
    sqlite::Connection writer_;
    std::chrono::milliseconds busyRetryBudget_;
    std::function<void(sqlite::Connection&)> beforeWrite_;

    mutable std::mutex healthMutex_;
    StoreHealth lastWrite_;

    int readerCount_;
    std::mutex readersMutex_;
    std::condition_variable readerReturned_;
    std::vector<std::unique_ptr<sqlite::Connection>> idleReaders_;
};

}  // namespace graincal::db
