#include "calibrations_api.hpp"

#include <algorithm>
#include <iterator>
#include <vector>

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

constexpr const char* kInterrupted = "interrupted by a server restart";

calibration::CalibrationPlan readPlan(const json& body) {
    try {
        return calibration::readCalibrationSpec(body);
    } catch (const contract::SpecError& error) {
        throw ApiError(400, error.what(), error.field());
    } catch (const json::exception& error) {
        throw ApiError(400,
                       std::string("the calibration does not fit the laboratory: ") + error.what());
    }
}

// Every calibration in one state, oldest first.
std::vector<db::CalibrationRecord> calibrationsWith(db::Store& store, db::JobStatus status) {
    db::CalibrationFilter filter;
    filter.status = status;
    filter.paging.limit = kMaxPageSize;
    std::vector<db::CalibrationRecord> all;
    for (;;) {
        db::Page<db::CalibrationRecord> page = store.listCalibrations(filter);
        filter.paging.offset += static_cast<std::int64_t>(page.items.size());
        std::ranges::move(page.items, std::back_inserter(all));
        if (page.items.empty() || filter.paging.offset >= page.total) break;
    }
    std::ranges::reverse(all);
    return all;
}

ApiError alreadyFinished(const db::CalibrationRecord& calibration) {
    return ApiError(409, "calibration " + std::to_string(calibration.id) + " already finished as " +
                             std::string(db::statusName(calibration.status)));
}

}  // namespace

CalibrationsApi::CalibrationsApi(db::Store& store, RunBroker& broker, StudyQueue& studies)
    : store_(store), broker_(broker), studies_(studies) {}

void CalibrationsApi::addRoutes(Router& router) {
    router.add("POST", "/api/calibrations", this, &CalibrationsApi::submit);
    router.add("GET", "/api/calibrations", this, &CalibrationsApi::list);
    router.add("GET", "/api/calibrations/{id}", "calibration", this, &CalibrationsApi::show);
    router.add("DELETE", "/api/calibrations/{id}", "calibration", this, &CalibrationsApi::cancel);
}

void CalibrationsApi::submit(const httplib::Request& request, httplib::Response& response) {
    // The body first: a form-encoded one would otherwise reach us as query parameters.
    const json body = parseJsonObjectBody(request);
    checkQueryParameters(request, {});
    auto plan = std::make_shared<const calibration::CalibrationPlan>(readPlan(body));
    // A sample the store has seen refuse this porosity is refused before any design run.
    std::vector<std::uint64_t> seeds;
    for (int seed = 1; seed <= plan->request.budget.replicates; ++seed)
        seeds.push_back(std::uint64_t(seed));
    if (const auto refused = lab::knownUnpackable(plan->baseSpec, seeds, store_))
        throw ApiError(422, refused->message, "/sample/porosity");
    std::lock_guard lock(submission_);
    if (!studies_.acceptsMore()) {
        throw ApiError(429, "too many sweeps and calibrations are waiting; submit again later");
    }
    const db::CalibrationRecord calibration = store_.createCalibration(plan->canonical.dump());
    queueStudy(calibration.id, std::move(plan));
    response.set_header("Location", "/api/calibrations/" + std::to_string(calibration.id));
    sendJson(response, 202, {{"id", calibration.id}, {"status", "queued"}});
}

void CalibrationsApi::show(httplib::Response& response, std::int64_t calibrationId) {
    const std::optional<db::CalibrationRecord> calibration = store_.getCalibration(calibrationId);
    if (!calibration) throw ApiError(404, "no calibration " + std::to_string(calibrationId));
    sendJson(response, 200, calibrationToJson(*calibration, CalibrationView::full));
}

void CalibrationsApi::list(const httplib::Request& request, httplib::Response& response) {
    checkQueryParameters(request, {"status", "limit", "offset"});
    db::CalibrationFilter filter;
    filter.paging = pagingParameters(request);
    filter.status = statusParameter(request);
    sendPage(response, store_.listCalibrations(filter), filter.paging,
             [](const db::CalibrationRecord& calibration) {
                 return calibrationToJson(calibration, CalibrationView::summary);
             });
}

void CalibrationsApi::cancel(httplib::Response& response, std::int64_t calibrationId) {
    std::lock_guard lock(submission_);
    const std::optional<db::CalibrationRecord> calibration = store_.getCalibration(calibrationId);
    if (!calibration) throw ApiError(404, "no calibration " + std::to_string(calibrationId));
    if (db::isFinished(calibration->status)) throw alreadyFinished(*calibration);
    switch (studies_.cancel(StudyKind::calibration, calibrationId)) {
        case StudyQueue::Cancellation::removed:
            store_.finishCalibration(calibrationId,
                                     {.status = db::JobStatus::cancelled,
                                      .answerJson = std::nullopt,
                                      .failureReason = "cancelled before it started"});
            show(response, calibrationId);
            return;
        case StudyQueue::Cancellation::requested:
            sendJson(response, 202,
                     {{"id", calibrationId}, {"status", "running"}, {"cancel_requested", true}});
            return;
        case StudyQueue::Cancellation::unknown:
            break;
    }
    // It finished between the two looks, or it is not this server's to cancel.
    const std::optional<db::CalibrationRecord> now = store_.getCalibration(calibrationId);
    if (now && db::isFinished(now->status)) throw alreadyFinished(*now);
    throw ApiError(409, "calibration " + std::to_string(calibrationId) +
                            " is not run by this server; cancel it where it runs");
}

void CalibrationsApi::resumeInterrupted() {
    const std::vector<db::CalibrationRecord> interrupted =
        calibrationsWith(store_, db::JobStatus::running);
    for (const db::CalibrationRecord& calibration : interrupted) {
        store_.finishCalibration(calibration.id, {.status = db::JobStatus::failed,
                                                  .answerJson = std::nullopt,
                                                  .failureReason = kInterrupted});
    }
    const std::vector<db::CalibrationRecord> queued =
        calibrationsWith(store_, db::JobStatus::queued);
    for (const db::CalibrationRecord& calibration : queued) {
        try {
            queueStudy(calibration.id,
                       std::make_shared<const calibration::CalibrationPlan>(
                           calibration::readCalibrationSpec(json::parse(calibration.targetsJson))));
        } catch (const std::exception& error) {
            store_.finishCalibration(
                calibration.id,
                {.status = db::JobStatus::failed,
                 .answerJson = std::nullopt,
                 .failureReason =
                     std::string("its stored request no longer reads: ") + error.what()});
        }
    }
    if (!interrupted.empty() || !queued.empty()) {
        logLine(
            "calibrations the last process left unfinished: " + std::to_string(interrupted.size()) +
            " failed as interrupted, " + std::to_string(queued.size()) + " queued again");
    }
}

void CalibrationsApi::queueStudy(std::int64_t calibrationId,
                                 std::shared_ptr<const calibration::CalibrationPlan> plan) {
    studies_.submit(StudyKind::calibration, calibrationId,
                    [this, calibrationId, plan](const StudySignals& signals) {
                        calibrate(calibrationId, *plan, signals);
                    });
}

void CalibrationsApi::calibrate(std::int64_t calibrationId,
                                const calibration::CalibrationPlan& plan,
                                const StudySignals& signals) {
    // Running from here on, so that a crash from now on reads as an interruption at the next
    // start, not as a calibration that never began.
    const json starting = {
        {"phase", "starting"}, {"runs_done", 0}, {"iteration", 0}, {"best_error", nullptr}};
    store_.updateCalibrationProgress(calibrationId, starting.dump());
    StudyHooks hooks;
    hooks.cancelled = [&signals] { return signals.cancelledOrStopping(); };
    runCalibration(broker_, calibrationId, plan, hooks);
}

}  // namespace graincal::service
