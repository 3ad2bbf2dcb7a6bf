#include "calibration_candidates_json.hpp"

#include <cmath>

#include "graincal/calibration/candidates.hpp"

namespace graincal::service {

using nlohmann::json;

json candidatesJson(const calibration::CalibrationRequest& request,
                    const std::vector<calibration::Measurement>& measurements,
                    const std::vector<std::int64_t>& runIds) {
    json out = json::array();
    for (const calibration::CandidatePoint& point :
         calibration::candidatePoints(request, measurements)) {
        json ids = json::array();
        for (const std::size_t k : point.measurements) {
            if (k < runIds.size()) ids.push_back(runIds[k]);
        }
        const calibration::ParticleParameters& p = point.parameters;
        out.push_back({{"friction_deg", p.frictionDeg},
                       {"E_MPa", p.youngModulusPa / 1e6},
                       {"poisson", p.poissonRatio},
                       {"rolling_resistance", p.rollingResistance},
                       {"runs", point.measurements.size()},
                       {"failed_runs", point.failedRuns},
                       {"error", std::isfinite(point.error) ? json(point.error) : json()},
                       {"within_tolerance", point.withinTolerance},
                       {"run_ids", std::move(ids)}});
    }
    return out;
}

}  // namespace graincal::service
