#include "graincal/service/measurements.hpp"

#include <cmath>

namespace graincal::service {

using nlohmann::json;

optimizer::ParticleParameters particleParametersOf(const json& spec) {
    const auto& m = spec.at("material");
    optimizer::ParticleParameters p;
    p.frictionDeg = m.at("friction_deg").get<double>();
    p.youngModulusPa = m.at("E_MPa").get<double>() * 1e6;
    p.poissonRatio = m.at("poisson").get<double>();
    p.rollingResistance = m.at("rolling_resistance").get<double>();
    return p;
}

json withParticleParameters(json spec, const optimizer::ParticleParameters& p, std::uint64_t seed,
                            const std::vector<double>& confiningKPa) {
    spec["material"]["friction_deg"] = p.frictionDeg;
    spec["material"]["E_MPa"] = p.youngModulusPa / 1e6;
    spec["material"]["poisson"] = p.poissonRatio;
    spec["material"]["rolling_resistance"] = p.rollingResistance;
    spec["sample"]["seed"] = seed;
    spec["confining_kPa"] = confiningKPa;
    return spec;
}

namespace {
double number(const json& object, const char* key) {
    const auto it = object.find(key);
    return it != object.end() && it->is_number() ? it->get<double>() : NAN;
}
}  // namespace

std::vector<optimizer::Measurement> measurementsOf(const json& result) {
    std::vector<optimizer::Measurement> out;
    if (!result.contains("spec")) return out;
    const auto& spec = result["spec"];
    const auto parameters = particleParametersOf(spec);
    const auto seed = spec["sample"]["seed"].get<std::uint64_t>();
    const bool runOk = result.value("status", "") == "ok";
    const auto stages = result.value("stages", json::array());
    const auto confining = spec.value("confining_kPa", json::array());
    for (std::size_t k = 0; k < confining.size(); ++k) {
        optimizer::Measurement m;
        m.request.parameters = parameters;
        m.request.seed = seed;
        m.request.confiningPa = confining[k].get<double>() * 1e3;
        auto& r = m.response;
        if (k >= stages.size()) {
            r.reason = runOk ? "no result for this stage" : result.value("reason", "failed");
            out.push_back(m);
            continue;
        }
        const auto& stage = stages[k];
        const auto& peak = stage.value("peak", json());
        const auto& residual = stage.value("residual", json());
        const auto& elasticity = stage.value("elasticity", json());
        r.peakFrictionDeg = peak.is_object() ? number(peak, "friction_angle_deg") : NAN;
        r.residualFrictionDeg = residual.is_object() ? number(residual, "friction_angle_deg") : NAN;
        r.initialModulusPa =
            elasticity.is_object() ? number(elasticity, "young_modulus_MPa") * 1e6 : NAN;
        r.secantModulus50Pa =
            elasticity.is_object() ? number(elasticity, "young_modulus_50_MPa") * 1e6 : NAN;
        r.poissonRatio = number(stage, "poisson_ratio");
        r.porosity = stage.contains("isotropic") ? number(stage["isotropic"], "porosity") : NAN;
        // A field the curve does not give (no clear peak, a volumetric curve without a linear
        // start) stays NaN and is skipped for its own target only: the run still tells the
        // calibration what it measured.
        const bool anything = std::isfinite(r.peakFrictionDeg) ||
                              std::isfinite(r.secantModulus50Pa) ||
                              std::isfinite(r.initialModulusPa) || std::isfinite(r.poissonRatio);
        r.ok = stage.value("status", "") == "ok" && anything;
        if (!r.ok)
            r.reason = stage.value("status", "") != "ok" ? stage.value("reason", "stage failed")
                                                         : "the curve could not be interpreted";
        out.push_back(m);
    }
    return out;
}

}  // namespace graincal::service
