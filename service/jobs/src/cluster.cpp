#include "graincal/jobs/cluster.hpp"

#include <cstdlib>
#include <iostream>

#if GRAINCAL_MPI
#include "rank_coordinator.hpp"
#include "rank_worker.hpp"
#endif

namespace graincal::service {
namespace {

// What Open MPI's mpirun, PMIx launchers (srun --mpi=pmix) and PMI-1/2 launchers (MPICH's
// mpiexec, srun --mpi=pmi2) put in their processes' environment.
bool launchedByMpi() {
    for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
        if (std::getenv(variable) != nullptr) return true;
    }
    return false;
}

}  // namespace

#if GRAINCAL_MPI

struct Cluster::Impl {
    mpi::Session session;
    std::unique_ptr<ranks::Coordinator> coordinator;
};

std::unique_ptr<Cluster> Cluster::joinIfLaunched() {
    if (!launchedByMpi()) return nullptr;
    try {
        return std::unique_ptr<Cluster>(new Cluster(std::make_unique<Impl>()));
    } catch (const std::runtime_error& error) {
        throw ClusterError(error.what());
    }
}

int Cluster::rank() const {
    return impl_->session.rank();
}

int Cluster::size() const {
    return impl_->session.size();
}

RemoteWorkers Cluster::remoteWorkers(std::chrono::milliseconds runTimeout, LabRunner local) {
    if (impl_->session.size() < 2) return {};
    impl_->coordinator =
        std::make_unique<ranks::Coordinator>(impl_->session, runTimeout, std::move(local));
    ranks::Coordinator* coordinator = impl_->coordinator.get();
    return {.count = coordinator->slots(),
            .run = [coordinator](const nlohmann::json& spec, const lab::LabHooks& hooks) {
                return coordinator->run(spec, hooks);
            }};
}

void Cluster::serveRuns(const LabRunner& laboratory, int slots) {
    ranks::serveRuns(impl_->session, laboratory, slots);
}

void Cluster::finish(int exitCode) {
    if (!impl_->coordinator) return;
    const int lost = impl_->coordinator->lostRanks();
    impl_->coordinator.reset();
    if (lost > 0) {
        std::cerr << "graincal: " << lost << (lost == 1 ? " rank was" : " ranks were")
                  << " lost; ending the job (its runs were handed out again)" << std::endl;
        impl_->session.abort(exitCode);
    }
}

#else

struct Cluster::Impl {};

std::unique_ptr<Cluster> Cluster::joinIfLaunched() {
    if (!launchedByMpi()) return nullptr;
    throw ClusterError(
        "started by an MPI launcher, but this graincal was built without MPI (GRAINCAL_MPI=OFF): "
        "every rank would run the whole command on the same store");
}

int Cluster::rank() const {
    return 0;
}

int Cluster::size() const {
    return 1;
}

RemoteWorkers Cluster::remoteWorkers(std::chrono::milliseconds, LabRunner) {
    return {};
}

void Cluster::serveRuns(const LabRunner&, int) {}

void Cluster::finish(int) {}

#endif

Cluster::Cluster(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Cluster::~Cluster() = default;

}  // namespace graincal::service
