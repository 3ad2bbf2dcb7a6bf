#include "graincal/jobs/dem_measurements.hpp"

#include <algorithm>
#include <optional>
#include <thread>

#include "graincal/calibration/report_measurements.hpp"
#include "graincal/lab/packability.hpp"
#include "graincal/lab/runner.hpp"

namespace graincal::service {

using nlohmann::json;

DemMeasurements::DemMeasurements(RunBroker& broker, json baseSpec, std::function<bool()> cancelled,
                                 RunsFinished runsFinished)
    : broker_(broker),
      baseSpec_(std::move(baseSpec)),
      baseKey_(sampleKey(baseSpec_)),
      cancelled_(std::move(cancelled)),
      runsFinished_(std::move(runsFinished)) {
    json& sample = baseSpec_["sample"];
    if (!sample.is_object() || !sample["width_mm"].is_number() || !sample["height_mm"].is_number())
        return;
    try {
        if (lab::asksPorosity(baseSpec_)) return;
        json small = baseSpec_;
        for (const char* key : {"width_mm", "height_mm"})
            small["sample"][key] = 0.5 * sample[key].get<double>();
        smallSpec_ = lab::canonicalLabSpec(small);
        smallKey_ = sampleKey(smallSpec_);
    } catch (const std::exception&) {  // too small to pack, or no sample to halve
        smallSpec_ = nullptr;
    }
}

json DemMeasurements::sampleKey(json spec) {
    for (const char* key : {"friction_deg", "E_MPa", "poisson", "rolling_resistance"})
        spec["material"].erase(key);
    spec["sample"].erase("seed");
    spec.erase("confining_kPa");
    return spec;
}

std::vector<calibration::Measurement> DemMeasurements::measure(
    const std::vector<calibration::MeasurementRequest>& requests) {
    std::vector<json> specs;
    for (const auto& r : requests) {
        const bool small = r.fidelity == calibration::Fidelity::Small && offersSmallSample();
        specs.push_back(calibration::withParticleParameters(
            small ? smallSpec_ : baseSpec_, r.parameters, r.seed, {r.confiningPa / 1e3}));
    }
    // The broker reports at every look; only a change is news.
    std::optional<std::size_t> reported;
    const auto runs = broker_.runAll(specs, cancelled_, [&](std::size_t finished, std::size_t all) {
        if (!runsFinished_ || reported == finished) return;
        reported = finished;
        runsFinished_(finished, all);
    });
    std::vector<calibration::Measurement> out;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const auto& run = runs[k].run;
        runIds_.push_back(run.id);
        calibration::Measurement m;
        m.request = requests[k];
        m.fromCache = runs[k].fromCache;
        if (!m.fromCache) m.seconds = run.wallSeconds.value_or(0.0);
        if (run.resultJson) {
            const json result = json::parse(*run.resultJson);
            const auto measured = calibration::measurementsOf(result);
            if (!measured.empty()) m.response = measured.front().response;
            const json particles =
                result.value("packing", json::object()).value("particles", json());
            if (particles.is_number() && m.request.fidelity == calibration::Fidelity::Study) {
                particleSum_ += particles.get<double>();
                ++particleRuns_;
            }
        }
        if (!m.response.ok && m.response.reason.empty())
            m.response.reason = run.failureReason.value_or("the run did not finish");
        out.push_back(m);
        measurements_.push_back(m);
    }
    return out;
}

std::size_t DemMeasurements::parallelism() const {
    return std::max(1u, std::thread::hardware_concurrency());
}

std::vector<calibration::Measurement> DemMeasurements::known() {
    std::vector<calibration::Measurement> out;
    auto& store = broker_.store();
    db::RunFilter filter;
    filter.status = db::JobStatus::ok;
    filter.kind = baseSpec_["test"].get<std::string>();
    filter.paging.limit = 200;
    for (filter.paging.offset = 0;; filter.paging.offset += filter.paging.limit) {
        const auto page = store.listRuns(filter);
        for (const auto& listed : page.items) {
            // Only what the current engine and interpretation would measure is known.
            if (listed.engineVersion != broker_.laboratory().engineVersion ||
                listed.interpretationVersion != broker_.laboratory().interpretationVersion)
                continue;
            const json key = sampleKey(json::parse(listed.specJson));
            const bool small = offersSmallSample() && key == smallKey_;
            if (key != baseKey_ && !small) continue;
            const auto run = listed.resultJson ? listed : store.getRun(listed.id).value_or(listed);
            if (!run.resultJson) continue;
            for (auto& m : calibration::measurementsOf(json::parse(*run.resultJson))) {
                m.fromCache = true;
                if (small) m.request.fidelity = calibration::Fidelity::Small;
                out.push_back(m);
            }
        }
        if (filter.paging.offset + filter.paging.limit >= page.total) break;
    }
    return out;
}

}  // namespace graincal::service
