#pragma once
// The store's connections (the design is in store.hpp): one writer behind a mutex, every write
// in a BEGIN IMMEDIATE transaction; a fixed pool of query-only readers, each lent to one thread
// at a time for a read transaction (a consistent snapshot across the queries of one call).
// A failure anywhere in the work rolls its transaction back and is reported as
// "<action>: <cause>".

#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "graincal/store/store.hpp"
#include "sqlite.hpp"

namespace graincal::db {

class ConnectionPool {
  public:
    // Takes the writer (already migrated) and opens readerCount readers on the same file.
    ConnectionPool(sqlite::Connection writer, const std::filesystem::path& path,
                   std::chrono::milliseconds busyTimeout, int readerCount);

    template <class Work>
    auto write(std::string_view action, Work&& work) {
        std::lock_guard lock(writerMutex_);
        return inTransaction(writer_, sqlite::Transaction::Mode::write, action, work);
    }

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
            throw StoreError(std::string(action) + ": " + error.what());
        }
    }

    std::mutex writerMutex_;
    sqlite::Connection writer_;

    int readerCount_;
    std::mutex readersMutex_;
    std::condition_variable readerReturned_;
    std::vector<std::unique_ptr<sqlite::Connection>> idleReaders_;
};

}  // namespace graincal::db
