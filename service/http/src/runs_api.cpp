#include "runs_api.hpp"

#include <algorithm>

#include "json_response.hpp"
#include "request_body.hpp"
#include "request_parameters.hpp"
#include "run_json.hpp"

namespace graincal::service {
namespace {

// Kinds are short identifiers ("triaxial"); a filter that could not be one is a mistake.
bool looksLikeKind(const std::string& kind) {
    return !kind.empty() && kind.size() <= 64 && std::ranges::all_of(kind, [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    });
}

db::RunRequest toRunRequest(const RunBackend& laboratory, const nlohmann::json& spec) {
    try {
        const nlohmann::json canonical = laboratory.canonicalSpec(spec);
        const nlohmann::json::json_pointer packingFile("/sample/packing_file");
        return {.specJson = canonical.dump(),
                .engineVersion = laboratory.engineVersion,
                .kind = laboratory.testKind(canonical),
                .interpretationVersion = laboratory.interpretationVersion,
                .reusable =
                    !(canonical.contains(packingFile) && canonical.at(packingFile).is_string())};
    } catch (const contract::SpecError& error) {
        throw ApiError(400, error.what(), error.field());
    } catch (const nlohmann::json::exception& error) {
        throw ApiError(400, std::string("the spec does not fit the laboratory: ") + error.what());
    }
}

nlohmann::json acceptance(const db::RunSubmission& submission) {
    return {{"id", submission.run.id},
            {"status", std::string(db::statusName(submission.run.status))},
            {"deduplicated", submission.origin == db::RunOrigin::deduplicated}};
}

}  // namespace

RunsApi::RunsApi(db::Store& store, WorkerPool& workers, const RunBackend& laboratory,
                 RunAdmission& admission)
    : store_(store), workers_(workers), laboratory_(laboratory), admission_(admission) {}

void RunsApi::addRoutes(Router& router) {
    router.add("POST", "/api/runs", this, &RunsApi::submit);
    router.add("GET", "/api/runs", this, &RunsApi::list);
    router.add("GET", "/api/runs/{id}", "run", this, &RunsApi::show);
    router.add("POST", "/api/runs/{id}/rerun",
               [this](const auto& request, auto& response, const PathParameters& parameters) {
                   rerun(request, response, parseId(parameters[0], "run"));
               });
    router.add("DELETE", "/api/runs/{id}", "run", this, &RunsApi::cancel);
}

void RunsApi::submit(const httplib::Request& request, httplib::Response& response) {
    // The body first: a form-encoded one would otherwise reach us as query parameters.
    const nlohmann::json spec = parseJsonObjectBody(request);
    checkQueryParameters(request, {});
    answer(response, toRunRequest(laboratory_, spec));
}

// The stored spec, made canonical again by the current laboratory: what it would run today.
void RunsApi::rerun(const httplib::Request& request, httplib::Response& response,
                    std::int64_t runId) {
    checkQueryParameters(request, {});
    const std::optional<db::RunRecord> run = store_.getRun(runId);
    if (!run) throw ApiError(404, "no run " + std::to_string(runId));
    answer(response, toRunRequest(laboratory_, nlohmann::json::parse(run->specJson)));
}

void RunsApi::answer(httplib::Response& response, const db::RunRequest& runRequest) {
    // A cached run is answered even when the queue is full: it costs nothing to run.
    if (std::optional<db::RunRecord> cached = store_.findCachedRun(runRequest)) {
        sendJson(response, 200, runToJson(*cached, RunView::full, laboratory_));
        return;
    }
    const db::RunSubmission submission =
        admission_.admit([&] { return store_.submitRun(runRequest); });
    if (submission.origin == db::RunOrigin::cached) {
        sendJson(response, 200, runToJson(submission.run, RunView::full, laboratory_));
        return;
    }
    if (submission.origin == db::RunOrigin::created) workers_.wake();
    response.set_header("Location", "/api/runs/" + std::to_string(submission.run.id));
    sendJson(response, 202, acceptance(submission));
}

void RunsApi::show(httplib::Response& response, std::int64_t runId) {
    const std::optional<db::RunRecord> run = store_.getRun(runId);
    if (!run) throw ApiError(404, "no run " + std::to_string(runId));
    sendJson(response, 200, runToJson(*run, RunView::full, laboratory_));
}

void RunsApi::list(const httplib::Request& request, httplib::Response& response) {
    checkQueryParameters(request, {"status", "kind", "limit", "offset"});
    db::RunFilter filter;
    filter.paging = pagingParameters(request);
    filter.status = statusParameter(request);
    if (std::optional<std::string> kind = queryParameter(request, "kind")) {
        if (!looksLikeKind(*kind)) {
            throw ApiError(400, "kind is a lowercase name such as triaxial, got '" + *kind + "'");
        }
        filter.kind = std::move(kind);
    }
    sendPage(response, store_.listRuns(filter), filter.paging, [this](const db::RunRecord& run) {
        return runToJson(run, RunView::summary, laboratory_);
    });
}

void RunsApi::cancel(httplib::Response& response, std::int64_t runId) {
    switch (store_.cancelRun(runId)) {
        case db::CancelOutcome::cancelled:
            show(response, runId);
            return;
        case db::CancelOutcome::requested:
            workers_.cancel(runId);
            sendJson(response, 202,
                     {{"id", runId}, {"status", "running"}, {"cancel_requested", true}});
            return;
        case db::CancelOutcome::alreadyFinished:
            throw ApiError(409,
                           "run " + std::to_string(runId) + " already finished as " +
                               std::string(db::statusName(store_.getRun(runId).value().status)));
        case db::CancelOutcome::notFound:
            throw ApiError(404, "no run " + std::to_string(runId));
    }
}

}  // namespace graincal::service
