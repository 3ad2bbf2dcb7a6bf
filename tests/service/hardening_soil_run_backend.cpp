#include "hardening_soil_run_backend.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include "graincal/lab/runner.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

double sinDeg(double degrees) {
    return std::sin(degrees * std::numbers::pi / 180.0);
}

json shearResult(const HardeningSoilTruth& t, double sigma3KPa, double factor) {
    const double e50 = factor * t.e50RefMPa * std::pow(sigma3KPa / 100.0, t.m);
    const double s = sinDeg(t.phiDeg);
    const double failureKPa = sigma3KPa * 2 * s / (1 - s);
    const double asymptoteKPa = failureKPa / t.failureRatio;
    const double initialKPa = 2 * e50 * 1e3 / (2 - t.failureRatio);
    json strain = json::array();
    json q = json::array();
    for (int k = 0; k <= 200; ++k) {
        const double e = 0.0005 * k;
        strain.push_back(e);
        q.push_back(std::min(e / (1.0 / initialKPa + e / asymptoteKPa), failureKPa));
    }
    return {{"status", "ok"},
            {"stages",
             {{{"confining_kPa", sigma3KPa},
               {"status", "ok"},
               {"definitions",
                {{"friction_deg", {{"fitted_peak", t.phiDeg}}},
                 {"E_MPa", {{"E50", e50}, {"E_ur", 3 * e50}}},
                 {"poisson", {{"unload_reload", t.nuUr}}}}},
               {"dilatancy_angle_deg", t.psiDeg},
               {"curve", {{"axial_strain", strain}, {"q_kPa", q}}}}}}};
}

json oedometerResult(const HardeningSoilTruth& t, const json& stagesKPa) {
    // ε = σ^(1−n) / (A (1 − n)) integrates E_oed = A σ^n (σ in kPa, E in kPa).
    const double n = t.oedometerExponent;
    const double a = t.eOedRefMPa * 1e3 / std::pow(100.0, n);
    json stages = json::array();
    for (const json& stress : stagesKPa) {
        const double s = stress.get<double>();
        stages.push_back({{"stress_kPa", s},
                          {"strain", std::pow(s, 1 - n) / (a * (1 - n))},
                          {"K0", t.k0},
                          {"unloading", false}});
    }
    return {{"status", "ok"}, {"stages", stages}};
}

// Lasts `milliseconds`; false when cancelled on the way.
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

json runSpec(const HardeningSoilTruth& truth, const json& spec, const lab::LabHooks& hooks,
             int milliseconds) {
    if (!last(milliseconds, hooks)) return {{"status", "failed"}, {"reason", "cancelled"}};
    const std::string test = spec.value("test", "");
    if (test == "packing")
        return {{"status", "ok"}, {"spec", spec}, {"packing", {{"porosity", 0.17}}}};
    json result =
        test == "oedometer"
            ? oedometerResult(truth, spec.at("stages_kPa"))
            : shearResult(truth, spec.at("confining_kPa").at(0).get<double>(),
                          stiffnessFactorOfSeed(spec.at("sample").at("seed").get<std::uint64_t>()));
    result["spec"] = spec;
    return result;
}

}  // namespace

double stiffnessFactorOfSeed(std::uint64_t seed) {
    return 0.9 + 0.1 * double((seed + 2) % 3);
}

RunBackend hardeningSoilRunBackend(std::shared_ptr<SyntheticLabControl> control,
                                   HardeningSoilTruth truth) {
    return {
        .canonicalSpec = lab::canonicalLabSpec,
        .testKind = lab::testKind,
        .engineVersion = kSyntheticEngineVersion,
        .interpretationVersion = kSyntheticInterpretationVersion,
        .run =
            [control, truth](const json& spec, const lab::LabHooks& hooks) {
                ++control->runs;
                return runSpec(truth, spec, hooks, control->runMilliseconds);
            },
    };
}

}  // namespace graincal::service::testing
