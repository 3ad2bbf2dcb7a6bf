#pragma once
// The side of the MPI backend on every rank but 0: it owns no store and serves no port; it runs
// the specs rank 0 hands it, up to `slots` at once on threads of its own, and sends back their
// progress, their packing requests and their results (rank_messages.hpp). It also says it is
// alive every second, which is how rank 0 tells a slow run from a dead or hung rank.

#include "graincal/jobs/run_backend.hpp"
#include "mpi_session.hpp"

namespace graincal::service::ranks {

/// Serves runs until rank 0 says stop; the runs still going are then cancelled.
void serveRuns(mpi::Session& session, const LabRunner& laboratory, int slots);

}  // namespace graincal::service::ranks
