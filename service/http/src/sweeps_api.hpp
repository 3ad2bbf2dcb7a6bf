#pragma once
// /api/sweeps: a lab spec plus a design of particle parameters becomes one run per design
// point, confining stress and seed, all queued in one transaction and answered from the cache
// where they ran before (createSweep). A study then follows the sweep until its runs have ended
// and fits and stores its micro-macro correlations (completeSweep). A sweep that a stop or a
// crash left unfinished is followed again at the next start, when its runs are back in the
// queue.

#include <cstdint>

#include "graincal/jobs/run_broker.hpp"
#include "graincal/jobs/study_queue.hpp"
#include "graincal/store/store.hpp"
#include "router.hpp"
#include "run_admission.hpp"

namespace graincal::service {

class SweepsApi {
  public:
    SweepsApi(db::Store& store, RunBroker& broker, StudyQueue& studies, RunAdmission& admission);
    void addRoutes(Router& router);
    /// At start: queues a study for every unfinished sweep, oldest first.
    void resumeUnfinished();

  private:
    void submit(const httplib::Request& request, httplib::Response& response);
    void show(httplib::Response& response, std::int64_t sweepId);
    void list(const httplib::Request& request, httplib::Response& response);
    void queueStudy(std::int64_t sweepId);
    void follow(std::int64_t sweepId, const StudySignals& signals);

    db::Store& store_;
    RunBroker& broker_;
    StudyQueue& studies_;
    RunAdmission& admission_;
};

}  // namespace graincal::service
