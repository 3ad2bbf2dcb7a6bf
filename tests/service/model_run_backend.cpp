#include "model_run_backend.hpp"

#include <chrono>
#include <cmath>
#include <thread>

#include "graincal/calibration/report_measurements.hpp"
#include "graincal/contract/result_fields.hpp"
#include "graincal/lab/runner.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

double residualFrictionDeg(const calibration::ParticleParameters& p) {
    return 5.00 + 270.4 * p.frictionDeg / (91.5 + 21.41 * p.frictionDeg);
}

json stage(const calibration::ParticleParameters& particles, double confiningKPa) {
    const double secant = syntheticSecantModulusPa(particles, confiningKPa * 1e3);
    using namespace contract::result;
    return {
        {kConfiningKPa, confiningKPa},
        {kStatus, "ok"},
        {kReason, ""},
        {kIsotropic, {{kPorosity, 0.16}}},
        {kPeak, {{kFrictionAngleDeg, syntheticPeakFrictionDeg(particles)}}},
        {kResidual, {{kFrictionAngleDeg, residualFrictionDeg(particles)}}},
        {kElasticity, {{kYoungModulusMPa, 1.8 * secant / 1e6}, {kYoungModulus50MPa, secant / 1e6}}},
        {kPoissonRatio, syntheticPoissonRatio(particles)},
        // The model has one friction and one ν: every definition reads them.
        {kDefinitions,
         {{kFrictionDeg,
           {{kMeasuredPeak, syntheticPeakFrictionDeg(particles)},
            {"fitted_peak", syntheticPeakFrictionDeg(particles)},
            {kResidual, residualFrictionDeg(particles)}}},
          {kPoisson,
           {{"initial", syntheticPoissonRatio(particles)},
            {kSecant50, syntheticPoissonRatio(particles)},
            {kUnloadReload, syntheticPoissonRatio(particles)}}},
          {kModulusMPa,
           {{"initial", 1.8 * secant / 1e6}, {kE50, secant / 1e6}, {kEur, 3 * secant / 1e6}}}}}};
}

json oedometerResult(const calibration::ParticleParameters& particles, const json& stagesKPa) {
    // ε = σ^(1−n) / (A (1 − n)) integrates E_oed = A σ^n (σ and E in kPa), n = 1/3.
    constexpr double n = 1.0 / 3.0;
    const double a = syntheticOedometerModulusPa(particles, 100e3) / 1e3 / std::pow(100.0, n);
    json stages = json::array();
    for (const json& stress : stagesKPa) {
        const double s = stress.get<double>();
        stages.push_back({{"stress_kPa", s},
                          {"strain", std::pow(s, 1 - n) / (a * (1 - n))},
                          {"K0", 0.45},
                          {"unloading", false}});
    }
    return {{"status", "ok"}, {"stages", stages}};
}

// Lasts `milliseconds`, reporting progress; false when cancelled on the way.
bool last(int milliseconds, const lab::LabHooks& hooks) {
    constexpr int kStepMs = 5;
    for (int elapsed = 0; elapsed < milliseconds; elapsed += kStepMs) {
        if (hooks.cancelled && hooks.cancelled()) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(kStepMs));
        if (hooks.progress)
            hooks.progress({.phase = "shear", .percent = 100.0 * elapsed / milliseconds});
    }
    return true;
}

json runSpec(const json& spec, const lab::LabHooks& hooks, int milliseconds) {
    if (!last(milliseconds, hooks)) return {{"status", "failed"}, {"reason", "cancelled"}};
    // The packing a calibration asked as a porosity makes first (studies.cpp): every porosity
    // packs in the model.
    if (spec.value("test", "") == "packing")
        return {{"status", "ok"},
                {"spec", spec},
                {"packing", {{"porosity", spec["sample"].value("porosity", 0.16)}}}};
    const calibration::ParticleParameters particles = calibration::particleParametersOf(spec);
    if (spec.value("test", "") == "oedometer") {
        json result = oedometerResult(particles, spec.at("stages_kPa"));
        result["spec"] = spec;
        return result;
    }
    json stages = json::array();
    for (const json& confining : spec.at("confining_kPa"))
        stages.push_back(stage(particles, confining.get<double>()));
    return {{"status", "ok"}, {"spec", spec}, {"stages", std::move(stages)}};
}

}  // namespace

double syntheticPeakFrictionDeg(const calibration::ParticleParameters& p) {
    return 4.97 + 17.49 * p.frictionDeg / (10.756 + 0.37 * p.frictionDeg) +
           14.0 * (1.0 - std::exp(-p.rollingResistance / 0.08));
}

double syntheticSecantModulusPa(const calibration::ParticleParameters& p, double confiningPa) {
    return 0.68 * std::pow(p.youngModulusPa, 2.0 / 3.0) * std::cbrt(confiningPa) *
           (0.2 + 0.8 * p.frictionDeg / (15.0 + p.frictionDeg));
}

double syntheticPoissonRatio(const calibration::ParticleParameters& p) {
    return 0.42 - 0.18 * p.frictionDeg / (20.0 + p.frictionDeg) + 0.1 * (p.poissonRatio - 0.25);
}

double syntheticOedometerModulusPa(const calibration::ParticleParameters& p, double stressPa) {
    return 0.9 * syntheticSecantModulusPa(p, stressPa) *
           (1.3 - 0.4 * p.frictionDeg / (20.0 + p.frictionDeg));
}

RunBackend modelRunBackend(std::shared_ptr<SyntheticLabControl> control) {
    return {
        .canonicalSpec = lab::canonicalLabSpec,
        .testKind = lab::testKind,
        .engineVersion = kSyntheticEngineVersion,
        .interpretationVersion = kSyntheticInterpretationVersion,
        .run =
            [control](const json& spec, const lab::LabHooks& hooks) {
                ++control->runs;
                return runSpec(spec, hooks, control->runMilliseconds);
            },
    };
}

}  // namespace graincal::service::testing
