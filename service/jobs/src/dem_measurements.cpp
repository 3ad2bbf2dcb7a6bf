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
                                 RunsFinished runsFinished, std::optional<Oedometer> oedometer)
    : broker_(broker),
      baseSpec_(std::move(baseSpec)),
      baseKey_(sampleKey(baseSpec_)),
      oedometer_(std::move(oedometer)),
      cancelled_(std::move(cancelled)),
      runsFinished_(std::move(runsFinished)) {
    if (oedometer_) oedometerKey_ = sampleKey(oedometerSpec(baseSpec_));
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
        if (oedometer_) smallOedometerKey_ = sampleKey(oedometerSpec(smallSpec_));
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

json DemMeasurements::oedometerSpec(const json& shearSpec) const {
    return lab::canonicalLabSpec(calibration::oedometerSpecOf(shearSpec, oedometer_->stagesKPa));
}

std::vector<calibration::Measurement> DemMeasurements::measure(
    const std::vector<calibration::MeasurementRequest>& requests) {
    // An oedometer request without an oedometer to run is answered as a failed run, in place.
    std::vector<json> specs;
    std::vector<std::size_t> asked;  ///< per spec, its request
    for (std::size_t k = 0; k < requests.size(); ++k) {
        const auto& r = requests[k];
        const bool small = r.fidelity == calibration::Fidelity::Small && offersSmallSample();
        const bool oedometer = r.test == calibration::MeasurementTest::Oedometer;
        if (oedometer && !oedometer_) continue;
        json spec = calibration::withParticleParameters(
            small ? smallSpec_ : baseSpec_, r.parameters, r.seed, {r.confiningPa / 1e3});
        specs.push_back(oedometer ? oedometerSpec(spec) : std::move(spec));
        asked.push_back(k);
    }
    // The broker reports at every look; only a change is news.
    std::optional<std::size_t> reported;
    const auto runs = broker_.runAll(specs, cancelled_, [&](std::size_t finished, std::size_t all) {
        if (!runsFinished_ || reported == finished) return;
        reported = finished;
        runsFinished_(finished, all);
    });
    std::vector<calibration::Measurement> out(requests.size());
    for (std::size_t k = 0; k < requests.size(); ++k) {
        out[k].request = requests[k];
        if (requests[k].test == calibration::MeasurementTest::Oedometer && !oedometer_)
            out[k].response.reason = "no oedometer is offered to this calibration";
    }
    for (std::size_t j = 0; j < runs.size(); ++j) {
        const std::size_t k = asked[j];
        const auto& run = runs[j].run;
        runIds_.push_back(run.id);
        calibration::Measurement& m = out[k];
        m.response = {};
        m.fromCache = runs[j].fromCache;
        if (!m.fromCache) m.seconds = run.wallSeconds.value_or(0.0);
        const bool oedometer = m.request.test == calibration::MeasurementTest::Oedometer;
        if (run.resultJson) {
            const json result = json::parse(*run.resultJson);
            if (oedometer) {
                const auto measured =
                    calibration::oedometerMeasurementOf(result, oedometer_->referenceKPa);
                if (measured) m.response = measured->response;
            } else {
                const auto measured = calibration::measurementsOf(result);
                if (!measured.empty()) m.response = measured.front().response;
            }
            const json particles =
                result.value("packing", json::object()).value("particles", json());
            if (particles.is_number() && !oedometer &&
                m.request.fidelity == calibration::Fidelity::Study) {
                particleSum_ += particles.get<double>();
                ++particleRuns_;
            }
        }
        if (!m.response.ok && m.response.reason.empty())
            m.response.reason = run.failureReason.value_or("the run did not finish");
        measurements_.push_back(m);
    }
    // A short answer (cancelled) stops where the broker did, as the calibration expects.
    if (runs.size() < asked.size()) out.resize(asked[runs.size()]);
    return out;
}

std::size_t DemMeasurements::parallelism() const {
    return std::max(1u, std::thread::hardware_concurrency());
}

std::vector<calibration::Measurement> DemMeasurements::known() {
    std::vector<calibration::Measurement> out;
    collectKnown(baseSpec_["test"].get<std::string>(), baseKey_, smallKey_,
                 &calibration::measurementsOf, out);
    if (oedometer_) {
        const double reference = oedometer_->referenceKPa;
        collectKnown(
            "oedometer", oedometerKey_, smallOedometerKey_,
            [reference](const json& result) {
                std::vector<calibration::Measurement> read;
                if (auto m = calibration::oedometerMeasurementOf(result, reference))
                    read.push_back(std::move(*m));
                return read;
            },
            out);
    }
    return out;
}

void DemMeasurements::collectKnown(
    const std::string& kind, const json& studyKey, const json& smallKey,
    const std::function<std::vector<calibration::Measurement>(const json& result)>& read,
    std::vector<calibration::Measurement>& out) {
    auto& store = broker_.store();
    db::RunFilter filter;
    filter.status = db::JobStatus::ok;
    filter.kind = kind;
    filter.paging.limit = 200;
    for (filter.paging.offset = 0;; filter.paging.offset += filter.paging.limit) {
        const auto page = store.listRuns(filter);
        for (const auto& listed : page.items) {
            // Only what the current engine and interpretation would measure is known.
            if (listed.engineVersion != broker_.laboratory().engineVersion ||
                listed.interpretationVersion != broker_.laboratory().interpretationVersion)
                continue;
            const json key = sampleKey(json::parse(listed.specJson));
            const bool small = offersSmallSample() && key == smallKey;
            if (key != studyKey && !small) continue;
            const auto run = listed.resultJson ? listed : store.getRun(listed.id).value_or(listed);
            if (!run.resultJson) continue;
            for (auto& m : read(json::parse(*run.resultJson))) {
                m.fromCache = true;
                if (small) m.request.fidelity = calibration::Fidelity::Small;
                out.push_back(m);
            }
        }
        if (filter.paging.offset + filter.paging.limit >= page.total) break;
    }
}

}  // namespace graincal::service
