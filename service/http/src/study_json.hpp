#pragma once
// Sweeps, correlations and calibrations as the API shows them. The store keeps their specs,
// progress and answers as text; here they become JSON again, and times become ISO 8601 as a
// run's do. Listings leave out what makes an item large: a sweep's runs and correlations, a
// calibration's answer.

#include <nlohmann/json.hpp>

#include <vector>

#include "graincal/store/store.hpp"

namespace graincal::service {

/// id, status, spec, created_at, finished_at and progress: the runs by status, their total and
/// the percentage finished.
nlohmann::json sweepSummaryToJson(const db::SweepRecord& sweep);
/// The summary with every run (its design point, status and progress) and the correlations
/// stored for the sweep.
nlohmann::json sweepToJson(const db::SweepDetail& detail,
                           const std::vector<db::CorrelationRecord>& correlations);

/// The stored fit with its ranges, validity and checks taken out of the stored JSON.
nlohmann::json correlationToJson(const db::CorrelationRecord& record);

/// id, status, request, reason, created_at, finished_at, progress (the runs by status, their
/// total, runs_done and runs_total, the percentage finished) and "outcome": the report's own
/// status ("ok", "partial"), null before it is read.
nlohmann::json soilReportSummaryToJson(const db::SoilReportRecord& report);
/// The summary with every run (its test, seed, stress, status, progress, from_cache) and the
/// report, null until it is read.
nlohmann::json soilReportToJson(const db::SoilReportDetail& detail);

enum class CalibrationView { full, summary };
/// The summary names the answer's own status ("converged", ...) as "outcome"; the full view
/// carries the whole answer.
nlohmann::json calibrationToJson(const db::CalibrationRecord& calibration, CalibrationView view);

}  // namespace graincal::service
