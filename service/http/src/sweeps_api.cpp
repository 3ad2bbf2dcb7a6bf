#include "sweeps_api.hpp"

#include <algorithm>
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

// How often a study looks at its sweep's runs: they take seconds to hours, and each look is
// one read of the sweep's rows.
constexpr std::chrono::milliseconds kSweepLook{100};

template <class Read>
auto refusingBadSpecs(Read read) {
    try {
        return read();
    } catch (const contract::SpecError& error) {
        throw ApiError(400, error.what(), error.field());
    } catch (const json::exception& error) {
        throw ApiError(400, std::string("the sweep does not fit the laboratory: ") + error.what());
    }
}

}  // namespace

SweepsApi::SweepsApi(db::Store& store, RunBroker& broker, StudyQueue& studies,
                     RunAdmission& admission)
    : store_(store), broker_(broker), studies_(studies), admission_(admission) {}

void SweepsApi::addRoutes(Router& router) {
    router.add("POST", "/api/sweeps", this, &SweepsApi::submit);
    router.add("GET", "/api/sweeps", this, &SweepsApi::list);
    router.add("GET", "/api/sweeps/{id}", "sweep", this, &SweepsApi::show);
}

void SweepsApi::submit(const httplib::Request& request, httplib::Response& response) {
    // The body first: a form-encoded one would otherwise reach us as query parameters.
    const json body = parseJsonObjectBody(request);
    checkQueryParameters(request, {});
    const calibration::SweepPlan plan =
        refusingBadSpecs([&] { return calibration::readSweepSpec(body); });
    std::vector<std::uint64_t> seeds;
    for (const auto& r : plan.requests)
        if (std::ranges::find(seeds, r.seed) == seeds.end()) seeds.push_back(r.seed);
    if (const auto refused = lab::knownUnpackable(plan.baseSpec, seeds, store_))
        throw ApiError(422, refused->message, "/sample/porosity");
    if (!studies_.acceptsMore()) {
        throw ApiError(429, "too many sweeps and calibrations are waiting; submit again later");
    }
    const std::int64_t sweepId = admission_.admit(
        [&] { return refusingBadSpecs([&] { return createSweep(broker_, plan); }); });
    queueStudy(sweepId);
    response.set_header("Location", "/api/sweeps/" + std::to_string(sweepId));
    sendJson(response, 202,
             {{"id", sweepId}, {"status", "queued"}, {"runs", plan.requests.size()}});
}

void SweepsApi::show(httplib::Response& response, std::int64_t sweepId) {
    const std::optional<db::SweepDetail> detail = store_.getSweep(sweepId);
    if (!detail) throw ApiError(404, "no sweep " + std::to_string(sweepId));
    sendJson(response, 200, sweepToJson(*detail, store_.listCorrelations(sweepId)));
}

void SweepsApi::list(const httplib::Request& request, httplib::Response& response) {
    checkQueryParameters(request, {"limit", "offset"});
    const db::Paging paging = pagingParameters(request);
    sendPage(response, store_.listSweeps(paging), paging, sweepSummaryToJson);
}

void SweepsApi::resumeUnfinished() {
    std::vector<std::int64_t> unfinished;
    db::Paging paging{.limit = kMaxPageSize, .offset = 0};
    for (;;) {
        const db::Page<db::SweepRecord> page = store_.listSweeps(paging);
        for (const db::SweepRecord& sweep : page.items) {
            if (!db::isFinished(sweep.status)) unfinished.push_back(sweep.id);
        }
        paging.offset += static_cast<std::int64_t>(page.items.size());
        if (page.items.empty() || paging.offset >= page.total) break;
    }
    std::ranges::reverse(unfinished);
    for (const std::int64_t sweepId : unfinished)
        queueStudy(sweepId);
    if (!unfinished.empty()) {
        logLine("unfinished sweeps followed again: " + std::to_string(unfinished.size()));
    }
}

void SweepsApi::queueStudy(std::int64_t sweepId) {
    studies_.submit(StudyKind::sweep, sweepId,
                    [this, sweepId](const StudySignals& signals) { follow(sweepId, signals); });
}

void SweepsApi::follow(std::int64_t sweepId, const StudySignals& signals) {
    store_.updateSweepStatus(sweepId, db::JobStatus::running);
    // The study waits here, not in completeSweep: the broker would cancel the runs on a stop,
    // and a stopped server must leave them queued for the next start instead.
    while (true) {
        const std::optional<db::SweepDetail> detail = store_.getSweep(sweepId);
        if (!detail) return;
        const db::StatusCounts& counts = detail->sweep.runCounts;
        if (counts.queued + counts.running == 0) break;
        if (signals.stopping || !studies_.pause(kSweepLook)) return;
    }
    try {
        completeSweep(broker_, sweepId, {}, false);
    } catch (...) {
        // Left running, the sweep would be taken up again, and fail again, at every start.
        store_.updateSweepStatus(sweepId, db::JobStatus::failed);
        throw;
    }
}

}  // namespace graincal::service
