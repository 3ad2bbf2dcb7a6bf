#pragma once
// Folder map — service/jobs/, the work the service does: the run backends (run_backend.hpp), the
// worker pool and run broker, these studies, and the same over MPI ranks (cluster.hpp). It may
// include calibration/, lab/, store/ and below; service/http/ and the command line drive it.
//
// Sweeps, calibrations and soil reports: studies made of many DEM runs, all going through the
// store's queue (RunBroker), so their runs are cached, visible in /api/runs and shared with every
// later study. The command line (graincal sweep / calibrate / soil-report) and the HTTP API
// (POST /api/sweeps, /api/calibrations, /api/soil_reports) call the same functions (a soil
// report's reading alike; the API queues its runs with its record, the command asks for them);
// they differ only in whose workers run the runs.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>

#include "graincal/calibration/correlations.hpp"
#include "graincal/calibration/request_spec.hpp"
#include "graincal/calibration/soil_report.hpp"
#include "graincal/calibration/sweep_spec.hpp"
#include "graincal/jobs/run_broker.hpp"

namespace graincal::service {

struct StudyHooks {
    std::function<bool()> cancelled;
    /// Progress as the API shows it (e.g. {"phase", "runs_done", "runs_total", "best_error"}).
    std::function<void(const nlohmann::json&)> progress;
};

/// Queues every run of the sweep in one transaction; returns the sweep's id.
std::int64_t createSweep(RunBroker& broker, const calibration::SweepPlan& plan);

/// Waits for the sweep's runs, fits and stores its correlations, marks it finished; returns the
/// result: {"sweep_id", "status", "runs": [{"run_id", "parameters", "status", "result"}],
/// "correlations": [...]}. `withResults` false leaves the run results out.
nlohmann::json completeSweep(RunBroker& broker, std::int64_t sweepId, const StudyHooks& hooks,
                             bool withResults = true);

/// A correlation as the API shows it.
nlohmann::json correlationJson(const calibration::Correlation& correlation);
/// ... and as the store keeps it.
db::Correlation storedCorrelation(const calibration::Correlation& correlation,
                                  std::int64_t sweepId);

/// Runs a calibration recorded as `calibrationId` (queued in the store): progress and the answer
/// go to the store; returns the answer (the "status", "parameters", "predicted",
/// "verified", "scatter", "runs_used", "wall_seconds", "explanation", ...). A failure is stored
/// and rethrown.
nlohmann::json runCalibration(RunBroker& broker, std::int64_t calibrationId,
                              const calibration::CalibrationPlan& plan, const StudyHooks& hooks);

/// Runs a soil report's tests through the broker (each cached, shared with every study), after
/// refusing a sample that cannot pack (contract::SpecError at /sample, with the range measured),
/// and reads the report: calibration::soilReport's fields plus "status" ("ok", or "partial" when
/// a run failed or a reading could not be made: see "problems"), "runs" (id, test, seed, stress,
/// status, from_cache), "runs_from_cache", "request" (canonical) and "wall_seconds".
nlohmann::json runSoilReport(RunBroker& broker, const calibration::SoilReportPlan& plan,
                             const StudyHooks& hooks);

/// Queues every run of the soil report in one transaction (answered from the cache where they
/// ran before, joined where queued) and records it queued; returns its id. The HTTP API's way:
/// the sample's packability is its caller's to check first (lab::knownUnpackable).
std::int64_t createSoilReport(RunBroker& broker, const calibration::SoilReportPlan& plan);

/// Waits for a soil report's runs, reads the report (runSoilReport's fields, "runs_from_cache"
/// counting the runs the cache answered when it was created, "wall_seconds" this wait's) and
/// stores it: ok, failed when every run failed, cancelled (no report) when `hooks.cancelled`
/// turned true. Returns the report.
nlohmann::json completeSoilReport(RunBroker& broker, std::int64_t soilReportId,
                                  const calibration::SoilReportPlan& plan, const StudyHooks& hooks);

}  // namespace graincal::service
