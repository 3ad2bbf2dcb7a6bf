#pragma once
// The calibration's "run or fetch these tests", answered with DEM runs through the store: each
// request becomes a lab spec (the calibration's base spec with the particle parameters, packing
// seed and confining stress written in), goes through the RunBroker — so an identical run that
// finished before costs nothing — and is read back as a Measurement. known() offers every
// finished run in the store made on the same sample and test, whatever its particle parameters:
// what earlier sweeps and calibrations paid for.
//
// The small sample (calibration::Fidelity::Small): the base spec's sample with half its width
// and height, the rest as it is — offered only when the sample is set by a relative density
// (D_r means the same at every size; a porosity does not, and may not pack at the other size)
// or a generation friction, not read from a file. known() offers the small sample's runs too.
//
// The oedometer (calibration::MeasurementTest::Oedometer, offered for an E_oed^ref target): the
// oedometer spec of the request's sample (calibration::oedometerSpecOf: the shear spec's sample,
// packing seed and particle parameters, the calibration's stages), read at sigma1 = the reference
// stress as the soil report reads it; through the broker like the shear runs, so cached per
// packing. known() then offers the store's oedometer runs of the same sample and stages too (a
// soil report's among them: at p_ref 100 kPa its default stages are a calibration's).

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "graincal/jobs/run_broker.hpp"

namespace graincal::service {

class DemMeasurements : public calibration::MeasurementSource {
  public:
    using RunsFinished = std::function<void(std::size_t finished, std::size_t total)>;
    /// The oedometer of an E_oed^ref target: its loading stages and the stress sigma1 its
    /// tangent is read at (the calibration's reference stress), kPa.
    struct Oedometer {
        std::vector<double> stagesKPa;
        double referenceKPa = 100.0;
    };

    /// `baseSpec` is a canonical lab spec (biaxial or triaxial); without `oedometer`, an
    /// oedometer request is answered as a failed run.
    DemMeasurements(RunBroker& broker, nlohmann::json baseSpec,
                    std::function<bool()> cancelled = {}, RunsFinished runsFinished = {},
                    std::optional<Oedometer> oedometer = std::nullopt);

    std::vector<calibration::Measurement> measure(
        const std::vector<calibration::MeasurementRequest>& requests) override;
    std::vector<calibration::Measurement> known() override;
    /// The runs handed out at once: one per worker, as the service and the command line size
    /// their pools (a core each), so that none waits on another's batch.
    std::size_t parallelism() const override;
    bool offersSmallSample() const override { return !smallSpec_.is_null(); }

    /// The runs measure() went through, in order (for the answer's "verification_runs").
    const std::vector<std::int64_t>& runIds() const { return runIds_; }
    /// What measure() returned, in the same order as runIds().
    const std::vector<calibration::Measurement>& measurements() const { return measurements_; }
    /// The mean number of grains of the study-sized samples measure() ran (0 before any): what
    /// a factor on the grains per sample multiplies.
    double meanParticles() const { return particleRuns_ > 0 ? particleSum_ / particleRuns_ : 0.0; }

  private:
    /// The spec with what a calibration varies taken out: equal for runs on the same sample.
    static nlohmann::json sampleKey(nlohmann::json spec);
    /// The canonical oedometer spec of a shear spec's sample and packing.
    nlohmann::json oedometerSpec(const nlohmann::json& shearSpec) const;
    /// The store's finished runs of `kind` whose sample key is one of these (the small one's
    /// as Fidelity::Small), each read by `read`.
    void collectKnown(
        const std::string& kind, const nlohmann::json& studyKey, const nlohmann::json& smallKey,
        const std::function<std::vector<calibration::Measurement>(const nlohmann::json& result)>&
            read,
        std::vector<calibration::Measurement>& out);

    RunBroker& broker_;
    nlohmann::json baseSpec_;
    nlohmann::json baseKey_;
    nlohmann::json smallSpec_;  ///< null when the small sample is not offered
    nlohmann::json smallKey_;
    std::optional<Oedometer> oedometer_;
    nlohmann::json oedometerKey_;       ///< null without oedometer_
    nlohmann::json smallOedometerKey_;  ///< null without oedometer_ or the small sample
    std::function<bool()> cancelled_;
    RunsFinished runsFinished_;
    std::vector<std::int64_t> runIds_;
    std::vector<calibration::Measurement> measurements_;
    double particleSum_ = 0.0;
    int particleRuns_ = 0;
};

}  // namespace graincal::service
