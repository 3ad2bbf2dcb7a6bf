#include "mpi_session.hpp"

#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

namespace graincal::service::mpi {

struct Session::PendingSend {
    std::string bytes;
    MPI_Request request = MPI_REQUEST_NULL;
};

Session::Session() {
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) {
        throw std::runtime_error("MPI could not start");
    }
    if (provided < MPI_THREAD_SERIALIZED) {
        MPI_Finalize();
        throw std::runtime_error("this MPI library cannot be called from a thread of its own");
    }
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
    // What is still pending goes to ranks that are gone or stopping; waiting for it could hang.
    for (auto& pending : pending_) {
        if (pending->request != MPI_REQUEST_NULL) MPI_Request_free(&pending->request);
    }
    pending_.clear();
    MPI_Finalize();
}

void Session::send(int destination, int tag, std::string bytes) {
    auto pending = std::make_unique<PendingSend>();
    pending->bytes = std::move(bytes);
    const int started = MPI_Isend(pending->bytes.data(), static_cast<int>(pending->bytes.size()),
                                  MPI_BYTE, destination, tag, MPI_COMM_WORLD, &pending->request);
    if (started == MPI_SUCCESS) pending_.push_back(std::move(pending));
}

std::size_t Session::progressSends() {
    for (auto it = pending_.begin(); it != pending_.end();) {
        int done = 0;
        const int tested = MPI_Test(&(*it)->request, &done, MPI_STATUS_IGNORE);
        if (tested != MPI_SUCCESS || done) {
            it = pending_.erase(it);
        } else {
            ++it;
        }
    }
    return pending_.size();
}

std::optional<Message> Session::receive() {
    int arrived = 0;
    MPI_Status status;
    if (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status) != MPI_SUCCESS ||
        !arrived) {
        return std::nullopt;
    }
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    Message message{.source = status.MPI_SOURCE, .tag = status.MPI_TAG, .bytes = {}};
    message.bytes.resize(static_cast<std::size_t>(count));
    if (MPI_Recv(message.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG,
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE) != MPI_SUCCESS) {
        return std::nullopt;
    }
    return message;
}

void Session::abort(int exitCode) {
    MPI_Abort(MPI_COMM_WORLD, exitCode);
    std::_Exit(exitCode);
}

}  // namespace graincal::service::mpi
