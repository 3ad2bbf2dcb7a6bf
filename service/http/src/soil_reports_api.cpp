#include "soil_reports_api.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "graincal/calibration/soil_report.hpp"
#include "graincal/contract/spec_error.hpp"
#include "graincal/jobs/log.hpp"
#include "graincal/jobs/studies.hpp"
#include "graincal/lab/packability.hpp"
#include "json_response.hpp"
#include "request_body.hpp"
#include "request_parameters.hpp"
#include "study_json.hpp"

namespace graincal::service {
namespace {

using nlohmann::json;

// How often a study looks at its report's runs: they take seconds to hours, and each look is
// one read of the report's rows.
constexpr std::chrono::milliseconds kSoilReportLook{100};

// The command's refusals, with the field's pointer (400, as a sweep's or a calibration's): the
// request is well-formed JSON that does not make a soil report.
calibration::SoilReportPlan readPlan(const json& body) {
    try {
        return calibration::readSoilReportRequest(body);
    } catch (const contract::SpecError& error) {
        throw ApiError(400, error.what(), error.field());
    } catch (const json::exception& error) {
        throw ApiError(400,
                       std::string("the soil report does not fit the laboratory: ") + error.what());
    }
}

db::SoilReportDetail existing(db::Store& store, std::int64_t soilReportId) {
    std::optional<db::SoilReportDetail> detail = store.getSoilReport(soilReportId);
    if (!detail) throw ApiError(404, "no soil report " + std::to_string(soilReportId));
    return std::move(*detail);
}

ApiError alreadyFinished(const db::SoilReportRecord& report) {
    return ApiError(409, "soil report " + std::to_string(report.id) + " already finished as " +
                             std::string(db::statusName(report.status)));
}

}  // namespace

SoilReportsApi::SoilReportsApi(db::Store& store, RunBroker& broker, StudyQueue& studies,
                               RunAdmission& admission)
    : store_(store), broker_(broker), studies_(studies), admission_(admission) {}

void SoilReportsApi::addRoutes(Router& router) {
    router.add("POST", "/api/soil_reports", this, &SoilReportsApi::submit);
    router.add("GET", "/api/soil_reports", this, &SoilReportsApi::list);
    router.add("GET", "/api/soil_reports/{id}", "soil report", this, &SoilReportsApi::show);
    router.add("DELETE", "/api/soil_reports/{id}", "soil report", this, &SoilReportsApi::cancel);
    router.add("GET", "/api/soil_reports/{id}/export",
               [this](const auto& request, auto& response, const PathParameters& parameters) {
                   exportTable(request, response, parseId(parameters[0], "soil report"));
               });
}

void SoilReportsApi::submit(const httplib::Request& request, httplib::Response& response) {
    // The body first: a form-encoded one would otherwise reach us as query parameters.
    const json body = parseJsonObjectBody(request);
    checkQueryParameters(request, {});
    const calibration::SoilReportPlan plan = readPlan(body);
    if (const auto refused = lab::knownUnpackable(plan.shearSpec, plan.seeds, store_))
        throw ApiError(422, refused->message, "/sample/porosity");
    if (!studies_.acceptsMore()) {
        throw ApiError(429,
                       "too many sweeps, calibrations and soil reports are waiting; submit again "
                       "later");
    }
    const std::int64_t soilReportId = admission_.admit([&] {
        try {
            return createSoilReport(broker_, plan);
        } catch (const contract::SpecError& error) {
            throw ApiError(400, error.what(), error.field());
        }
    });
    queueStudy(soilReportId, plan);
    response.set_header("Location", "/api/soil_reports/" + std::to_string(soilReportId));
    sendJson(response, 202,
             {{"id", soilReportId}, {"status", "queued"}, {"runs", plan.runs.size()}});
}

void SoilReportsApi::show(httplib::Response& response, std::int64_t soilReportId) {
    sendJson(response, 200, soilReportToJson(existing(store_, soilReportId)));
}

void SoilReportsApi::list(const httplib::Request& request, httplib::Response& response) {
    checkQueryParameters(request, {"limit", "offset"});
    const db::Paging paging = pagingParameters(request);
    sendPage(response, store_.listSoilReports(paging), paging, soilReportSummaryToJson);
}

void SoilReportsApi::exportTable(const httplib::Request& request, httplib::Response& response,
                                 std::int64_t soilReportId) {
    checkQueryParameters(request, {"format"});
    const std::optional<std::string> format = queryParameter(request, "format");
    if (format != "csv" && format != "plaxis") {
        throw ApiError(400,
                       "format must be csv or plaxis" +
                           (format ? ", got '" + *format + "'" : std::string(", and is required")),
                       "format");
    }
    const db::SoilReportDetail detail = existing(store_, soilReportId);
    if (!detail.report.reportJson) {
        throw ApiError(409, "soil report " + std::to_string(soilReportId) + " is " +
                                std::string(db::statusName(detail.report.status)) +
                                " and has no report to export");
    }
    const json report = json::parse(*detail.report.reportJson);
    const std::string stem = "soil-report-" + std::to_string(soilReportId);
    const bool csv = *format == "csv";
    sendJson(response, 200,
             {{"soil_report_id", soilReportId},
              {"format", *format},
              {"filename", csv ? stem + ".csv" : stem + "-plaxis.txt"},
              {"media_type", csv ? "text/csv" : "text/plain"},
              {"text", csv ? calibration::soilReportCsv(report)
                           : calibration::soilReportPlaxisTable(report)}});
}

void SoilReportsApi::cancel(httplib::Response& response, std::int64_t soilReportId) {
    std::lock_guard lock(cancellation_);
    const db::SoilReportDetail detail = existing(store_, soilReportId);
    if (db::isFinished(detail.report.status)) throw alreadyFinished(detail.report);
    switch (studies_.cancel(StudyKind::soilReport, soilReportId)) {
        case StudyQueue::Cancellation::removed:
            // Its study never began: its runs still pending are cancelled here, as the study
            // would have cancelled them.
            for (const db::SoilReportRun& run : detail.runs)
                if (!db::isFinished(run.status)) store_.cancelRun(run.runId);
            store_.finishSoilReport(soilReportId, {db::JobStatus::cancelled, std::nullopt,
                                                   "cancelled before it started"});
            show(response, soilReportId);
            return;
        case StudyQueue::Cancellation::requested:
            sendJson(response, 202,
                     {{"id", soilReportId}, {"status", "running"}, {"cancel_requested", true}});
            return;
        case StudyQueue::Cancellation::unknown:
            break;
    }
    const db::SoilReportDetail now = existing(store_, soilReportId);
    if (db::isFinished(now.report.status)) throw alreadyFinished(now.report);
    throw ApiError(409, "soil report " + std::to_string(soilReportId) +
                            " is not run by this server; cancel it where it runs");
}

void SoilReportsApi::resumeUnfinished() {
    std::vector<db::SoilReportRecord> unfinished;
    db::Paging paging{.limit = kMaxPageSize, .offset = 0};
    for (;;) {
        const db::Page<db::SoilReportRecord> page = store_.listSoilReports(paging);
        for (const db::SoilReportRecord& report : page.items)
            if (!db::isFinished(report.status)) unfinished.push_back(report);
        paging.offset += static_cast<std::int64_t>(page.items.size());
        if (page.items.empty() || paging.offset >= page.total) break;
    }
    std::ranges::reverse(unfinished);
    for (const db::SoilReportRecord& report : unfinished) {
        try {
            queueStudy(report.id,
                       calibration::readSoilReportRequest(json::parse(report.requestJson)));
        } catch (const std::exception& error) {
            store_.finishSoilReport(
                report.id, {db::JobStatus::failed, std::nullopt,
                            std::string("its stored request no longer reads: ") + error.what()});
        }
    }
    if (!unfinished.empty())
        logLine("unfinished soil reports followed again: " + std::to_string(unfinished.size()));
}

void SoilReportsApi::queueStudy(std::int64_t soilReportId,
                                const calibration::SoilReportPlan& plan) {
    auto shared = std::make_shared<const calibration::SoilReportPlan>(plan);
    studies_.submit(StudyKind::soilReport, soilReportId,
                    [this, soilReportId, shared](const StudySignals& signals) {
                        follow(soilReportId, *shared, signals);
                    });
}

void SoilReportsApi::follow(std::int64_t soilReportId, const calibration::SoilReportPlan& plan,
                            const StudySignals& signals) {
    store_.markSoilReportRunning(soilReportId);
    // The study waits here, as a sweep's does: the broker would cancel the runs on a stop, and a
    // stopped server must leave them queued for the next start. A cancel goes to the broker,
    // which cancels the runs still pending.
    while (!signals.cancelRequested) {
        const std::optional<db::SoilReportDetail> detail = store_.getSoilReport(soilReportId);
        if (!detail) return;
        const db::StatusCounts& counts = detail->report.runCounts;
        if (counts.queued + counts.running == 0) break;
        if (signals.stopping || !studies_.pause(kSoilReportLook)) return;
    }
    StudyHooks hooks;
    hooks.cancelled = [&signals] { return signals.cancelRequested.load(); };
    completeSoilReport(broker_, soilReportId, plan, hooks);
}

}  // namespace graincal::service
