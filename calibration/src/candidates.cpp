#include "graincal/calibration/candidates.hpp"

#include <cmath>

#include "objective.hpp"
#include "verification.hpp"

namespace graincal::calibration {

namespace {

// Stresses within this relative difference count as the reference stress (as the campaign's).
constexpr double kSameStress = 1e-6;

}  // namespace

std::vector<CandidatePoint> candidatePoints(const CalibrationRequest& request,
                                            std::span<const Measurement> measurements) {
    const std::vector<detail::TargetSpec> targets = detail::targetSpecs(request);
    const double reference = request.targets.referenceConfiningPa;
    std::vector<CandidatePoint> points;
    for (std::size_t k = 0; k < measurements.size(); ++k) {
        const Measurement& m = measurements[k];
        if (m.request.test != MeasurementTest::Shear ||
            std::abs(m.request.confiningPa - reference) > kSameStress * reference)
            continue;
        CandidatePoint* point = nullptr;
        for (CandidatePoint& p : points) {
            if (detail::sameParameters(p.parameters, m.request.parameters)) point = &p;
        }
        if (!point) {
            points.push_back({m.request.parameters, {}, 0, 0.0, false});
            point = &points.back();
        }
        point->measurements.push_back(k);
    }
    for (CandidatePoint& p : points) {
        std::vector<Measurement> runs;
        for (const std::size_t k : p.measurements)
            runs.push_back(measurements[k]);
        // Each reference run with its oedometer twin's E_oed^ref (the packing's), as the
        // calibration pairs them.
        for (Measurement& run : runs) {
            for (const Measurement& o : measurements) {
                if (o.request.test == MeasurementTest::Oedometer && o.response.ok &&
                    o.request.seed == run.request.seed &&
                    o.request.fidelity == run.request.fidelity &&
                    detail::sameParameters(o.request.parameters, run.request.parameters))
                    run.response.oedometerModulusPa = o.response.oedometerModulusPa;
            }
        }
        for (const Measurement& m : runs) {
            for (const detail::TargetSpec& t : targets) {
                if (detail::calibrated(t) && !detail::observedValue(t, m.response)) {
                    ++p.failedRuns;
                    break;
                }
            }
        }
        const detail::Verification v = detail::summarise(targets, p.parameters, {}, runs);
        p.error = v.error;
        p.withinTolerance = v.allWithin;
    }
    return points;
}

}  // namespace graincal::calibration
