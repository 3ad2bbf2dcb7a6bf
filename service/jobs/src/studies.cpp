#include "graincal/jobs/studies.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "calibration_candidates_json.hpp"
#include "graincal/calibration/correlations.hpp"
#include "graincal/calibration/report_measurements.hpp"
#include "graincal/contract/spec_error.hpp"
#include "graincal/jobs/dem_measurements.hpp"
#include "graincal/lab/packability.hpp"

namespace graincal::service {

using nlohmann::json;

std::int64_t createSweep(RunBroker& broker, const calibration::SweepPlan& plan) {
    const auto& laboratory = broker.laboratory();
    db::SweepRequest request;
    request.specJson = plan.canonical.dump();
    for (const auto& r : plan.requests) {
        const auto spec = calibration::sweepRunSpec(plan, r);
        request.points.push_back({{spec.dump(), laboratory.engineVersion, laboratory.testKind(spec),
                                   laboratory.interpretationVersion},
                                  calibration::requestParameters(r).dump()});
    }
    const auto detail = broker.store().createSweep(request);
    broker.wake();
    return detail.sweep.id;
}

json correlationJson(const calibration::Correlation& c) {
    json parameters = json::object();
    for (const auto& [name, value] : c.parameters)
        parameters[name] = value;
    json ranges = json::array();
    for (const auto& r : c.ranges)
        ranges.push_back({{"name", r.name}, {"unit", r.unit}, {"min", r.min}, {"max", r.max}});
    json checks = json::array();
    for (const auto& k : c.checks)
        checks.push_back({{"description", k.description},
                          {"predicted", k.predicted},
                          {"measured", k.measured},
                          {"relative_error", k.relativeError}});
    return {{"name", c.name},
            {"equation", c.equation},
            {"parameters", parameters},
            {"r2", std::isfinite(c.quality.rSquared) ? json(c.quality.rSquared) : json()},
            {"points", c.quality.pointCount},
            {"ranges", ranges},
            {"validity", c.validity},
            {"checks", checks}};
}

db::Correlation storedCorrelation(const calibration::Correlation& c, std::int64_t sweepId) {
    const json j = correlationJson(c);
    json range = {{"ranges", j["ranges"]},
                  {"validity", c.validity},
                  {"checks", j["checks"]},
                  {"points", c.quality.pointCount}};
    return {c.name,
            c.equation,
            j["parameters"].dump(),
            std::isfinite(c.quality.rSquared) ? c.quality.rSquared : 0.0,
            range.dump(),
            sweepId};
}

json completeSweep(RunBroker& broker, std::int64_t sweepId, const StudyHooks& hooks,
                   bool withResults) {
    auto& store = broker.store();
    const auto detail = store.getSweep(sweepId);
    if (!detail) throw std::runtime_error("no sweep " + std::to_string(sweepId));
    std::vector<std::int64_t> ids;
    for (const auto& run : detail->runs)
        ids.push_back(run.runId);
    const auto runs = broker.waitFor(ids, hooks.cancelled, [&](std::size_t done, std::size_t all) {
        if (hooks.progress)
            hooks.progress({{"phase", "running"}, {"runs_done", done}, {"runs_total", all}});
    });
    std::vector<calibration::Measurement> measurements;
    json list = json::array();
    std::size_t failed = 0;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const auto& run = runs[k].run;
        json entry = {{"run_id", run.id},
                      {"parameters", json::parse(detail->runs[k].designParametersJson)},
                      {"status", db::statusName(run.status)}};
        if (run.status != db::JobStatus::ok) {
            ++failed;
            entry["reason"] = run.failureReason.value_or("");
        }
        if (run.resultJson) {
            const json result = json::parse(*run.resultJson);
            for (auto& m : calibration::measurementsOf(result))
                measurements.push_back(m);
            if (withResults) entry["result"] = result;
        }
        list.push_back(entry);
    }
    const bool cancelled = hooks.cancelled && hooks.cancelled();
    json correlations = json::array();
    std::vector<db::Correlation> stored;
    for (const auto& c : calibration::fitCorrelations(measurements)) {
        correlations.push_back(correlationJson(c));
        stored.push_back(storedCorrelation(c, sweepId));
    }
    if (!stored.empty()) store.putCorrelations(stored);
    const auto status = cancelled                                ? db::JobStatus::cancelled
                        : failed == runs.size() && !runs.empty() ? db::JobStatus::failed
                                                                 : db::JobStatus::ok;
    store.updateSweepStatus(sweepId, status);
    return {{"sweep_id", sweepId},
            {"status", db::statusName(status)},
            {"runs_failed", failed},
            {"runs", list},
            {"correlations", correlations}};
}

namespace {

// An identical request (the canonical one: targets, tolerances, sample, bounds, budget) that
// an earlier calibration of this engine and interpretation answered as converged or infeasible gets
// that answer again without a run: the DEM behind it is what this request would run. One that ran
// out of budget, or could not settle a target with it (unsettled), is calibrated again: with the
// earlier runs in the store it starts where that one stopped, with a budget of its own for
// more replicates.
std::optional<json> earlierAnswer(db::Store& store, const RunBackend& laboratory,
                                  std::int64_t calibrationId,
                                  const calibration::CalibrationPlan& plan) {
    const auto earlier = store.findAnsweredCalibration(plan.canonical.dump(), calibrationId);
    if (!earlier || !earlier->answerJson) return std::nullopt;
    json answer = json::parse(*earlier->answerJson, nullptr, false);
    if (!answer.is_object() || answer.value("engine_version", "") != laboratory.engineVersion ||
        answer.value("interpretation_version", "") != laboratory.interpretationVersion ||
        answer.value("calibration_version", "") != calibration::kCalibrationMethodVersion)
        return std::nullopt;
    const std::string status = answer.value("status", "");
    if (status != "converged" && status != "infeasible") return std::nullopt;
    answer["cached_from"] = {{"calibration_id", earlier->id},
                             {"runs_used", answer["runs_used"]},
                             {"wall_seconds", answer["wall_seconds"]},
                             {"best_error", answer.value("best_error", json())}};
    answer["explanation"] = "Answered from calibration " + std::to_string(earlier->id) +
                            ", an identical request, without new runs. " +
                            answer.value("explanation", std::string());
    answer["calibration_id"] = calibrationId;
    answer["runs_from_cache"] = answer.value("runs_used", 0) + answer.value("runs_from_cache", 0);
    answer["runs_used"] = 0;
    return answer;
}

// The candidates of the calibration whose answer is reused, from its last progress.
json earlierCandidates(db::Store& store, const json& answer) {
    const auto earlier =
        store.getCalibration(answer["cached_from"]["calibration_id"].get<std::int64_t>());
    if (!earlier || !earlier->progressJson) return json::array();
    const json progress = json::parse(*earlier->progressJson, nullptr, false);
    return progress.is_object() && progress.contains("candidates") ? progress["candidates"]
                                                                   : json::array();
}

// A sample asked as a porosity that no packing of its size reached yet is packed once (seed 1,
// the seed the design's runs take first) before the design: a porosity its grains cannot pack
// to then fails the calibration at once with the range measured, instead of failing every
// design run, and the next request for it is refused at POST (422). The packing is stored, so
// the design's runs take it from the cache.
std::optional<std::string> unpackableSample(RunBroker& broker, const json& baseSpec,
                                            const std::vector<std::uint64_t>& seeds,
                                            const std::function<bool()>& cancelled) {
    if (!lab::asksPorosity(baseSpec)) return std::nullopt;
    if (const auto known = lab::knownUnpackable(baseSpec, seeds, broker.store()))
        return known->message;
    const auto packed = broker.runAll({lab::packingTestOf(baseSpec, seeds.front())}, cancelled);
    if (const auto known = lab::knownUnpackable(baseSpec, seeds, broker.store()))
        return known->message;
    const db::RunRecord& run = packed.front().run;
    if (run.status == db::JobStatus::failed && run.failureReason &&
        run.failureReason->find("porosity_out_of_range") != std::string::npos)
        return *run.failureReason;
    return std::nullopt;
}

std::vector<std::uint64_t> replicateSeeds(const calibration::CalibrationPlan& plan) {
    std::vector<std::uint64_t> seeds;
    for (int seed = 1; seed <= plan.request.budget.replicates; ++seed)
        seeds.push_back(std::uint64_t(seed));
    return seeds;
}

}  // namespace

json runCalibration(RunBroker& broker, std::int64_t calibrationId,
                    const calibration::CalibrationPlan& plan, const StudyHooks& hooks) {
    auto& store = broker.store();
    const auto start = std::chrono::steady_clock::now();
    try {
        if (auto answer = earlierAnswer(store, broker.laboratory(), calibrationId, plan)) {
            (*answer)["wall_seconds"] =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            json progress = {{"phase", "done"},
                             {"runs_done", 0},
                             {"iteration", 0},
                             {"best_error", (*answer)["cached_from"]["best_error"]},
                             {"candidates", earlierCandidates(store, *answer)}};
            store.updateCalibrationProgress(calibrationId, progress.dump());
            if (hooks.progress) hooks.progress(progress);
            store.finishCalibration(calibrationId,
                                    {db::JobStatus::ok, answer->dump(), std::nullopt});
            return *answer;
        }
        if (const auto refused =
                unpackableSample(broker, plan.baseSpec, replicateSeeds(plan), hooks.cancelled))
            throw std::runtime_error("the sample cannot be packed, so nothing was calibrated: " +
                                     *refused);
        // The optimizer reports between its steps; within one, the laboratory tells how many of
        // the step's runs have ended, so that a reader sees the runs advance.
        json progress;
        // An E_oed^ref target's oedometer twins: the request's stages, read at p_ref.
        std::optional<DemMeasurements::Oedometer> oedometer;
        if (const auto& targets = plan.request.targets; targets.oedometerModulusPa) {
            oedometer.emplace();
            for (const double pa : calibration::oedometerStagesPaOf(targets))
                oedometer->stagesKPa.push_back(pa / 1e3);
            oedometer->referenceKPa = targets.referenceConfiningPa / 1e3;
        }
        DemMeasurements laboratory(
            broker, plan.baseSpec, hooks.cancelled,
            [&](std::size_t finished, std::size_t total) {
                progress["step_runs"] = {{"finished", finished}, {"total", total}};
                store.updateCalibrationProgress(calibrationId, progress.dump());
            },
            oedometer);
        const auto result = calibration::calibrate(
            plan.request, laboratory,
            [&](const calibration::CalibrationProgress& p) {
                progress = {{"phase", p.phase},
                            {"runs_done", p.runsDone},
                            {"iteration", p.iteration},
                            {"best_error", p.bestError >= 0 ? json(p.bestError) : json()},
                            {"candidates", candidatesJson(plan.request, laboratory.measurements(),
                                                          laboratory.runIds())}};
                store.updateCalibrationProgress(calibrationId, progress.dump());
                if (hooks.progress) hooks.progress(progress);
            },
            hooks.cancelled);
        json answer = calibration::calibrationAnswer(result, plan);
        answer["calibration_id"] = calibrationId;
        answer["run_ids"] = laboratory.runIds();
        // What would settle an unsettled target in grains per sample (SD ∝ 1/√grains).
        const double grains = laboratory.meanParticles();
        answer["grains_per_sample"] = grains > 0 ? json(grains) : json();
        for (auto& [name, verdict] : answer["verdicts"].items()) {
            const json factor = verdict["grains_factor_to_settle"];
            verdict["grains_to_settle"] =
                factor.is_number() && grains > 0 && verdict["settled"] == "unsettled"
                    ? json(std::ceil(factor.get<double>() * grains))
                    : json();
        }
        answer["engine_version"] = broker.laboratory().engineVersion;
        answer["interpretation_version"] = broker.laboratory().interpretationVersion;
        answer["calibration_version"] = calibration::kCalibrationMethodVersion;
        answer["best_error"] =
            std::isfinite(result.weightedError) ? json(result.weightedError) : json();
        const auto status = result.status == calibration::CalibrationStatus::Cancelled
                                ? db::JobStatus::cancelled
                                : db::JobStatus::ok;
        store.finishCalibration(calibrationId, {status, answer.dump(), std::nullopt});
        return answer;
    } catch (const std::exception& e) {
        store.finishCalibration(calibrationId,
                                {db::JobStatus::failed, std::nullopt, std::string(e.what())});
        throw;
    }
}

namespace {

std::string soilRunTest(const calibration::SoilReportRun& run) {
    return run.kind == calibration::SoilReportRun::Kind::oedometer ? "oedometer" : "shear";
}

// What a run is in the report: its test, packing and stress.
json soilRunRole(const calibration::SoilReportRun& run) {
    return {{"test", soilRunTest(run)},
            {"seed", run.seed},
            {"confining_kPa", run.kind == calibration::SoilReportRun::Kind::shear
                                  ? json(run.confiningKPa)
                                  : json(nullptr)}};
}

// The report read from the plan's runs (finished, in the plan's order) and whether the cache
// answered each: calibration::soilReport's fields plus the request, the runs and the status.
json soilReportOfRuns(const calibration::SoilReportPlan& plan, const std::vector<BrokeredRun>& runs,
                      const std::vector<bool>& fromCache) {
    std::vector<json> results;
    json runList = json::array();
    std::size_t cached = 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const auto& record = runs[i].run;
        json result =
            record.resultJson ? json::parse(*record.resultJson, nullptr, false) : json(nullptr);
        if (!result.is_object())
            result = {{"status", "failed"}, {"reason", record.failureReason.value_or("no result")}};
        results.push_back(result);
        cached += fromCache[i] ? 1 : 0;
        json entry = soilRunRole(plan.runs[i]);
        entry["run_id"] = record.id;
        entry["status"] = std::string(db::statusName(record.status));
        entry["from_cache"] = bool(fromCache[i]);
        entry["wall_seconds"] = record.wallSeconds ? json(*record.wallSeconds) : json(nullptr);
        runList.push_back(entry);
    }
    json report = calibration::soilReport(plan, results);
    report["request"] = plan.canonical;
    report["runs"] = runList;
    report["runs_from_cache"] = cached;
    report["status"] = report["problems"].empty() ? "ok" : "partial";
    return report;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

json runSoilReport(RunBroker& broker, const calibration::SoilReportPlan& plan,
                   const StudyHooks& hooks) {
    const auto start = std::chrono::steady_clock::now();
    if (const auto refused = unpackableSample(broker, plan.shearSpec, plan.seeds, hooks.cancelled))
        throw contract::SpecError("/sample", *refused);
    std::vector<json> specs;
    for (const auto& run : plan.runs)
        specs.push_back(run.spec);
    const auto progress = [&](std::size_t done, std::size_t total) {
        if (hooks.progress)
            hooks.progress({{"phase", "running"}, {"runs_done", done}, {"runs_total", total}});
    };
    const auto runs = broker.runAll(specs, hooks.cancelled, progress);
    std::vector<bool> fromCache;
    for (const auto& run : runs)
        fromCache.push_back(run.fromCache);
    json report = soilReportOfRuns(plan, runs, fromCache);
    report["wall_seconds"] = secondsSince(start);
    return report;
}

std::int64_t createSoilReport(RunBroker& broker, const calibration::SoilReportPlan& plan) {
    const auto& laboratory = broker.laboratory();
    std::vector<db::SoilReportRunRequest> runs;
    for (const auto& run : plan.runs) {
        const json spec = laboratory.canonicalSpec(run.spec);
        runs.push_back({{spec.dump(), laboratory.engineVersion, laboratory.testKind(spec),
                         laboratory.interpretationVersion},
                        soilRunRole(run).dump()});
    }
    const auto detail = broker.store().createSoilReport(plan.canonical.dump(), runs);
    broker.wake();
    return detail.report.id;
}

json completeSoilReport(RunBroker& broker, std::int64_t soilReportId,
                        const calibration::SoilReportPlan& plan, const StudyHooks& hooks) {
    auto& store = broker.store();
    const auto start = std::chrono::steady_clock::now();
    const auto detail = store.getSoilReport(soilReportId);
    if (!detail) throw std::runtime_error("no soil report " + std::to_string(soilReportId));
    if (detail->runs.size() != plan.runs.size())
        throw std::runtime_error("soil report " + std::to_string(soilReportId) + " has " +
                                 std::to_string(detail->runs.size()) + " runs, its plan " +
                                 std::to_string(plan.runs.size()));
    store.markSoilReportRunning(soilReportId);
    std::vector<std::int64_t> ids;
    std::vector<bool> fromCache;
    for (const auto& run : detail->runs) {
        ids.push_back(run.runId);
        fromCache.push_back(run.fromCache);
    }
    try {
        const auto runs =
            broker.waitFor(ids, hooks.cancelled, [&](std::size_t done, std::size_t all) {
                if (hooks.progress)
                    hooks.progress(
                        {{"phase", "running"}, {"runs_done", done}, {"runs_total", all}});
            });
        if (hooks.cancelled && hooks.cancelled()) {
            store.finishSoilReport(soilReportId,
                                   {db::JobStatus::cancelled, std::nullopt, "cancelled"});
            return {{"soil_report_id", soilReportId}, {"status", "cancelled"}};
        }
        json report = soilReportOfRuns(plan, runs, fromCache);
        report["soil_report_id"] = soilReportId;
        report["wall_seconds"] = secondsSince(start);
        const bool everyRunFailed = std::ranges::none_of(
            runs, [](const BrokeredRun& run) { return run.run.status == db::JobStatus::ok; });
        store.finishSoilReport(
            soilReportId,
            {everyRunFailed ? db::JobStatus::failed : db::JobStatus::ok, report.dump(),
             everyRunFailed
                 ? std::optional<std::string>("every run failed; the first: " +
                                              runs.front().run.failureReason.value_or("no reason"))
                 : std::nullopt});
        return report;
    } catch (const std::exception& e) {
        store.finishSoilReport(soilReportId,
                               {db::JobStatus::failed, std::nullopt, std::string(e.what())});
        throw;
    }
}

}  // namespace graincal::service
