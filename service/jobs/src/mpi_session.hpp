#pragma once
// A thin layer over MPI's C API, as much as the ranks' exchange needs: the session (init and
// finalize, or abort), non-blocking sends whose buffers it keeps until they complete, and the
// receipt of whatever message has arrived. Messages are bytes with a tag; what they mean is
// rank_messages.hpp's business.
//
// Only one thread of a process calls into it (each process has one communication thread), so
// MPI_THREAD_SERIALIZED is all it asks of the library. Sends never block: two ranks sending each
// other a large message (a result one way, a packing the other) would otherwise wait on each
// other forever, since a large message is only delivered once the receiver asks for it.
// Errors are returned, not fatal (MPI_ERRORS_RETURN): a rank that died leaves its sends failing
// instead of taking the job down with it.

#include <list>
#include <memory>
#include <optional>
#include <string>

namespace graincal::service::mpi {

struct Message {
    int source = 0;
    int tag = 0;
    std::string bytes;
};

class Session {
  public:
    /// MPI_Init_thread; throws std::runtime_error when MPI cannot start.
    Session();
    /// MPI_Finalize, unless abort() ended the job.
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }

    /// Queues a send; the bytes are kept until it completes.
    void send(int destination, int tag, std::string bytes);
    /// Moves pending sends on; returns how many are still pending. Sends to a rank that has died
    /// fail and are dropped.
    std::size_t progressSends();
    /// A message that has arrived from any rank, if one has.
    std::optional<Message> receive();
    /// Ends every process of the job with this exit code (MPI_Abort): the way out when a rank is
    /// hung and would never reach MPI_Finalize.
    [[noreturn]] void abort(int exitCode);

  private:
    struct PendingSend;
    int rank_ = 0;
    int size_ = 1;
    std::list<std::unique_ptr<PendingSend>> pending_;
};

}  // namespace graincal::service::mpi
