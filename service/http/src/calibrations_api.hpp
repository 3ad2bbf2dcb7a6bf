#pragma once
// /api/calibrations: targets, sample, bounds and budget become a calibration, recorded queued
// and run by a study (runCalibration) whose DEM runs go through the workers' queue and cache.
// Its status is the store's life cycle (queued, running, ok, failed, cancelled); what the
// calibration found (converged, infeasible, budget_exhausted, cancelled) is in its answer.
//
// Cancelling: a calibration still waiting for a study thread ends cancelled at once, without an
// answer; a running one is told to stop, returns its best answer so far as cancelled, and the
// broker cancels its DEM runs that have not ended. A server stop does the same to running ones
// and leaves waiting ones queued. At the next start, queued calibrations are run, in order, and
// one a crash left running fails with "interrupted by a server restart": its optimizer state
// died with the process.

#include <cstdint>
#include <memory>
#include <mutex>

#include "graincal/calibration/request_spec.hpp"
#include "graincal/jobs/run_broker.hpp"
#include "graincal/jobs/study_queue.hpp"
#include "graincal/store/store.hpp"
#include "router.hpp"

namespace graincal::service {

class CalibrationsApi {
  public:
    CalibrationsApi(db::Store& store, RunBroker& broker, StudyQueue& studies);
    void addRoutes(Router& router);
    /// At start, as described above.
    void resumeInterrupted();

  private:
    void submit(const httplib::Request& request, httplib::Response& response);
    void show(httplib::Response& response, std::int64_t calibrationId);
    void list(const httplib::Request& request, httplib::Response& response);
    void cancel(httplib::Response& response, std::int64_t calibrationId);
    void queueStudy(std::int64_t calibrationId,
                    std::shared_ptr<const calibration::CalibrationPlan> plan);
    void calibrate(std::int64_t calibrationId, const calibration::CalibrationPlan& plan,
                   const StudySignals& signals);

    db::Store& store_;
    RunBroker& broker_;
    StudyQueue& studies_;
    // Held from a calibration's creation to its queueing, and by a cancel: a DELETE never
    // finds a calibration that is recorded but not yet in the study queue.
    std::mutex submission_;
};

}  // namespace graincal::service
