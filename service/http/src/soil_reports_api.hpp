#pragma once
// /api/soil_reports: the Hardening Soil campaign of `graincal soil-report` through the API. A
// request is read as the command reads it (calibration::readSoilReportRequest; a refusal is 422
// with the field's pointer, before anything is stored); its oedometer and single-stress shear
// runs on every packing are queued with the report in one transaction, each answered from the
// cache where it ran before, so a report shares its runs with sweeps and calibrations and the
// same report again runs nothing. A study then waits for the runs and stores the report. The
// report's parameter table is exported as CSV and as PLAXIS's Hardening Soil dialog table
// (GET .../export?format=csv|plaxis). DELETE cancels a report that has not finished, and its
// runs still pending. A report a stop or a crash left unfinished is followed again at the next
// start, when its runs are back in the queue.

#include <cstdint>
#include <mutex>

#include "graincal/jobs/run_broker.hpp"
#include "graincal/jobs/study_queue.hpp"
#include "graincal/store/store.hpp"
#include "router.hpp"
#include "run_admission.hpp"

namespace graincal::calibration {
struct SoilReportPlan;
}

namespace graincal::service {

class SoilReportsApi {
  public:
    SoilReportsApi(db::Store& store, RunBroker& broker, StudyQueue& studies,
                   RunAdmission& admission);
    void addRoutes(Router& router);
    /// At start: queues a study for every unfinished soil report, oldest first.
    void resumeUnfinished();

  private:
    void submit(const httplib::Request& request, httplib::Response& response);
    void show(httplib::Response& response, std::int64_t soilReportId);
    void list(const httplib::Request& request, httplib::Response& response);
    void exportTable(const httplib::Request& request, httplib::Response& response,
                     std::int64_t soilReportId);
    void cancel(httplib::Response& response, std::int64_t soilReportId);
    void queueStudy(std::int64_t soilReportId, const calibration::SoilReportPlan& plan);
    void follow(std::int64_t soilReportId, const calibration::SoilReportPlan& plan,
                const StudySignals& signals);

    db::Store& store_;
    RunBroker& broker_;
    StudyQueue& studies_;
    RunAdmission& admission_;
    std::mutex cancellation_;  // one cancel decides at a time
};

}  // namespace graincal::service
