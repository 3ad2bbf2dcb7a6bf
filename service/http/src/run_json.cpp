#include "run_json.hpp"

#include <cstdio>
#include <ctime>

namespace graincal::service {
namespace {

template <class Value, class Convert>
nlohmann::json optionalJson(const std::optional<Value>& value, Convert convert) {
    return value ? nlohmann::json(convert(*value)) : nlohmann::json(nullptr);
}

nlohmann::json optionalTimestamp(const std::optional<std::int64_t>& unixMilliseconds) {
    return optionalJson(unixMilliseconds, formatTimestamp);
}

}  // namespace

std::string formatTimestamp(std::int64_t unixMilliseconds) {
    const std::time_t seconds = static_cast<std::time_t>(unixMilliseconds / 1000);
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char text[80];
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                  utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                  static_cast<int>(unixMilliseconds % 1000));
    return text;
}

nlohmann::json runToJson(const db::RunRecord& run, RunView view, const RunBackend& current) {
    nlohmann::json json = {
        {"id", run.id},
        {"kind", run.kind},
        {"status", std::string(db::statusName(run.status))},
        {"progress_percent", run.progress},
        {"phase", run.phase},
        {"cancel_requested", run.cancelRequested},
        {"attempts", run.attempts},
        {"engine_version", run.engineVersion},
        {"interpretation_version", run.interpretationVersion},
        {"stale", run.engineVersion != current.engineVersion ||
                      run.interpretationVersion != current.interpretationVersion},
        {"created_at", formatTimestamp(run.createdAtMs)},
        {"started_at", optionalTimestamp(run.startedAtMs)},
        {"finished_at", optionalTimestamp(run.finishedAtMs)},
        {"wall_seconds", optionalJson(run.wallSeconds, [](double value) { return value; })},
        {"reason", optionalJson(run.failureReason, [](const std::string& text) { return text; })},
        {"outcome_recorded", run.outcomeRecorded},
        {"requeue_reason",
         optionalJson(run.requeueReason, [](const std::string& text) { return text; })},
        {"spec", nlohmann::json::parse(run.specJson)},
    };
    if (view == RunView::full) {
        json["result"] = optionalJson(
            run.resultJson, [](const std::string& text) { return nlohmann::json::parse(text); });
    }
    return json;
}

}  // namespace graincal::service
