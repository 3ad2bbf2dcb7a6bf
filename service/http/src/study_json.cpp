#include "study_json.hpp"

#include <optional>
#include <string>

#include "run_json.hpp"

namespace graincal::service {
namespace {

using nlohmann::json;

json optionalTimestamp(const std::optional<std::int64_t>& unixMilliseconds) {
    return unixMilliseconds ? json(formatTimestamp(*unixMilliseconds)) : json(nullptr);
}

json optionalStored(const std::optional<std::string>& text) {
    return text ? json::parse(*text) : json(nullptr);
}

json progressToJson(const db::StatusCounts& counts) {
    const std::int64_t total = counts.total();
    const std::int64_t finished = counts.ok + counts.failed + counts.cancelled;
    return {{"queued", counts.queued},
            {"running", counts.running},
            {"ok", counts.ok},
            {"failed", counts.failed},
            {"cancelled", counts.cancelled},
            {"total", total},
            {"percent", total > 0 ? 100.0 * static_cast<double>(finished) / total : 0.0}};
}

}  // namespace

json sweepSummaryToJson(const db::SweepRecord& sweep) {
    return {{"id", sweep.id},
            {"status", std::string(db::statusName(sweep.status))},
            {"spec", json::parse(sweep.specJson)},
            {"created_at", formatTimestamp(sweep.createdAtMs)},
            {"finished_at", optionalTimestamp(sweep.finishedAtMs)},
            {"progress", progressToJson(sweep.runCounts)}};
}

json sweepToJson(const db::SweepDetail& detail,
                 const std::vector<db::CorrelationRecord>& correlations) {
    json sweep = sweepSummaryToJson(detail.sweep);
    json runs = json::array();
    for (const db::SweepRun& run : detail.runs) {
        runs.push_back({{"run_id", run.runId},
                        {"parameters", json::parse(run.designParametersJson)},
                        {"status", std::string(db::statusName(run.status))},
                        {"progress_percent", run.progress}});
    }
    sweep["runs"] = std::move(runs);
    json fitted = json::array();
    for (const db::CorrelationRecord& correlation : correlations)
        fitted.push_back(correlationToJson(correlation));
    sweep["correlations"] = std::move(fitted);
    return sweep;
}

json correlationToJson(const db::CorrelationRecord& record) {
    const db::Correlation& correlation = record.correlation;
    // What studies.cpp stores beside the fit (storedCorrelation); an older row may lack a part.
    const json stored = json::parse(correlation.validRangeJson);
    const auto part = [&stored](const char* key, json fallback) {
        return stored.is_object() && stored.contains(key) ? stored[key] : fallback;
    };
    return {{"id", record.id},
            {"sweep_id", correlation.sweepId},
            {"name", correlation.name},
            {"equation", correlation.form},
            {"parameters", json::parse(correlation.parametersJson)},
            {"r2", correlation.rSquared},
            {"points", part("points", nullptr)},
            {"ranges", part("ranges", json::array())},
            {"validity", part("validity", "")},
            {"checks", part("checks", json::array())},
            {"fitted_at", formatTimestamp(record.fittedAtMs)}};
}

json soilReportSummaryToJson(const db::SoilReportRecord& report) {
    const json stored = optionalStored(report.reportJson);
    json progress = progressToJson(report.runCounts);
    progress["runs_total"] = report.runCounts.total();
    progress["runs_done"] =
        report.runCounts.ok + report.runCounts.failed + report.runCounts.cancelled;
    return {{"id", report.id},
            {"status", std::string(db::statusName(report.status))},
            {"request", json::parse(report.requestJson)},
            {"reason", report.failureReason ? json(*report.failureReason) : json(nullptr)},
            {"created_at", formatTimestamp(report.createdAtMs)},
            {"finished_at", optionalTimestamp(report.finishedAtMs)},
            {"progress", std::move(progress)},
            {"outcome",
             stored.is_object() && stored.contains("status") ? stored["status"] : json(nullptr)}};
}

json soilReportToJson(const db::SoilReportDetail& detail) {
    json out = soilReportSummaryToJson(detail.report);
    json runs = json::array();
    for (const db::SoilReportRun& run : detail.runs) {
        json entry = json::parse(run.roleJson);
        entry["run_id"] = run.runId;
        entry["status"] = std::string(db::statusName(run.status));
        entry["progress_percent"] = run.progress;
        entry["from_cache"] = run.fromCache;
        runs.push_back(std::move(entry));
    }
    out["runs"] = std::move(runs);
    out["report"] = optionalStored(detail.report.reportJson);
    return out;
}

json calibrationToJson(const db::CalibrationRecord& calibration, CalibrationView view) {
    const json answer = optionalStored(calibration.answerJson);
    json out = {
        {"id", calibration.id},
        {"status", std::string(db::statusName(calibration.status))},
        {"request", json::parse(calibration.targetsJson)},
        {"progress", optionalStored(calibration.progressJson)},
        {"reason", calibration.failureReason ? json(*calibration.failureReason) : json(nullptr)},
        {"created_at", formatTimestamp(calibration.createdAtMs)},
        {"started_at", optionalTimestamp(calibration.startedAtMs)},
        {"finished_at", optionalTimestamp(calibration.finishedAtMs)}};
    if (view == CalibrationView::full) {
        out["answer"] = answer;
    } else {
        out["outcome"] =
            answer.is_object() && answer.contains("status") ? answer["status"] : json(nullptr);
    }
    return out;
}

}  // namespace graincal::service
