#include "sweep_measurements_api.hpp"

#include <cmath>

#include "graincal/calibration/report_measurements.hpp"
#include "json_response.hpp"
#include "request_parameters.hpp"

namespace graincal::service {

using nlohmann::json;

namespace {

json finiteOrNull(double value, double scale = 1.0) {
    return std::isfinite(value) ? json(value * scale) : json(nullptr);
}

}  // namespace

SweepMeasurementsApi::SweepMeasurementsApi(db::Store& store) : store_(store) {}

void SweepMeasurementsApi::addRoutes(Router& router) {
    router.add("GET", "/api/sweeps/{id}/measurements",
               [this](const auto& request, auto& response, const PathParameters& parameters) {
                   checkQueryParameters(request, {});
                   show(response, parseId(parameters[0], "sweep"));
               });
}

void SweepMeasurementsApi::show(httplib::Response& response, std::int64_t sweepId) {
    const std::optional<db::SweepDetail> detail = store_.getSweep(sweepId);
    if (!detail) throw ApiError(404, "no sweep " + std::to_string(sweepId));
    json items = json::array();
    for (const db::SweepRun& sweepRun : detail->runs) {
        json item = json::parse(sweepRun.designParametersJson);
        item["run_id"] = sweepRun.runId;
        item["status"] = std::string(db::statusName(sweepRun.status));
        item["ok"] = false;
        item["reason"] = nullptr;
        for (const char* key : {"peak_friction_deg", "residual_friction_deg", "E_initial_MPa",
                                "E50_MPa", "poisson_ratio", "porosity"})
            item[key] = nullptr;
        const std::optional<db::RunRecord> run =
            db::isFinished(sweepRun.status) ? store_.getRun(sweepRun.runId) : std::nullopt;
        if (run && run->resultJson) {
            const auto measured = calibration::measurementsOf(json::parse(*run->resultJson));
            if (!measured.empty()) {
                const calibration::MacroResponse& r = measured.front().response;
                item["ok"] = r.ok;
                if (!r.ok) item["reason"] = r.reason;
                item["peak_friction_deg"] = finiteOrNull(r.peakFrictionDeg);
                item["residual_friction_deg"] = finiteOrNull(r.residualFrictionDeg);
                item["E_initial_MPa"] = finiteOrNull(r.initialModulusPa, 1e-6);
                item["E50_MPa"] = finiteOrNull(r.secantModulus50Pa, 1e-6);
                item["poisson_ratio"] = finiteOrNull(r.poissonRatio);
                item["porosity"] = finiteOrNull(r.porosity);
            }
        } else if (run && run->failureReason) {
            item["reason"] = *run->failureReason;
        }
        items.push_back(std::move(item));
    }
    sendJson(response, 200, {{"sweep_id", sweepId}, {"items", std::move(items)}});
}

}  // namespace graincal::service
