#include "graincal/calibration/report_measurements.hpp"

#include "graincal/contract/result_fields.hpp"

#include <cmath>

namespace graincal::calibration {

namespace result = contract::result;
using nlohmann::json;

calibration::ParticleParameters particleParametersFrom(const json& m) {
    calibration::ParticleParameters p;
    p.frictionDeg = m.at("friction_deg").get<double>();
    p.youngModulusPa = m.at("E_MPa").get<double>() * 1e6;
    p.poissonRatio = m.at("poisson").get<double>();
    p.rollingResistance = m.at("rolling_resistance").get<double>();
    return p;
}

calibration::ParticleParameters particleParametersOf(const json& spec) {
    return particleParametersFrom(spec.at("material"));
}

json withParticleParameters(json spec, const calibration::ParticleParameters& p, std::uint64_t seed,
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

double orNaN(std::optional<double> value) {
    return value ? *value : NAN;
}

}  // namespace

std::vector<calibration::Measurement> measurementsOf(const json& result) {
    namespace field = result::stage;
    std::vector<calibration::Measurement> out;
    if (!result.contains(result::kSpec)) return out;
    const auto& spec = result[result::kSpec];
    const auto parameters = particleParametersOf(spec);
    const auto seed = spec["sample"]["seed"].get<std::uint64_t>();
    const bool runOk = result::readText(result, result::Field{result::kStatus}) == "ok";
    // A failed run may have stopped before its first stage; an ok one has them all.
    const json noStages = json::array();
    const json& stages = runOk || result.contains(result::kStages)
                             ? result::read(result, result::Field{result::kStages})
                             : noStages;
    const auto confining = spec.value("confining_kPa", json::array());
    for (std::size_t k = 0; k < confining.size(); ++k) {
        calibration::Measurement m;
        m.request.parameters = parameters;
        m.request.seed = seed;
        m.request.confiningPa = confining[k].get<double>() * 1e3;
        auto& r = m.response;
        if (k >= stages.size()) {
            r.reason = runOk ? "no result for this stage"
                             : result::readText(result, result::Field{result::kReason});
            out.push_back(m);
            continue;
        }
        const auto& stage = stages[k];
        const std::string where = "/stages/" + std::to_string(k);
        r.peakFrictionDeg = orNaN(result::readNumber(stage, field::peakFrictionDeg, where));
        r.residualFrictionDeg = orNaN(result::readNumber(stage, field::residualFrictionDeg, where));
        r.initialModulusPa = orNaN(result::readNumber(stage, field::youngModulusMPa, where)) * 1e6;
        r.secantModulus50Pa =
            orNaN(result::readNumber(stage, field::youngModulus50MPa, where)) * 1e6;
        r.poissonRatio = orNaN(result::readNumber(stage, field::poissonRatio, where));
        r.porosity = orNaN(result::readNumber(stage, field::isotropicPorosity, where));
        // The other definitions; E50 as the definitions pair it, with ν50 (plane strain). A
        // stage that failed before it was interpreted has none.
        if (stage.contains(result::kDefinitions)) {
            namespace def = field::definition;
            r.measuredPeakFrictionDeg =
                orNaN(result::readNumber(stage, def::measuredPeakFrictionDeg, where));
            r.secantModulus50Pa =
                orNaN(result::readNumber(stage, def::secantModulus50MPa, where)) * 1e6;
            r.unloadReloadModulusPa =
                orNaN(result::readNumber(stage, def::unloadReloadModulusMPa, where)) * 1e6;
            r.poissonSecant50 = orNaN(result::readNumber(stage, def::poissonSecant50, where));
            r.poissonUnloadReload =
                orNaN(result::readNumber(stage, def::poissonUnloadReload, where));
        }
        // ψ, as the stage reads it (by its mode's flow rule), where the stage was interpreted.
        // It does not make a run ok on its own: a request without ψ counts the runs it did.
        if (stage.contains(result::kDilatancyAngleDeg))
            r.dilatancyAngleDeg = orNaN(result::readNumber(stage, field::dilatancyAngleDeg, where));
        // A field the curve does not give (null: no clear peak, a volumetric curve without a
        // linear start) is skipped for its own target only: the run still tells the
        // calibration what it measured. A missing one is an error (result_fields.hpp).
        const bool anything =
            std::isfinite(r.peakFrictionDeg) || std::isfinite(r.measuredPeakFrictionDeg) ||
            std::isfinite(r.secantModulus50Pa) || std::isfinite(r.initialModulusPa) ||
            std::isfinite(r.poissonRatio) || std::isfinite(r.poissonSecant50) ||
            std::isfinite(r.poissonUnloadReload) || std::isfinite(r.unloadReloadModulusPa);
        const bool stageOk = result::readText(stage, field::status, where) == "ok";
        r.ok = stageOk && anything;
        if (!r.ok)
            r.reason = !stageOk ? result::readText(stage, field::reason, where)
                                : "the curve could not be interpreted";
        out.push_back(m);
    }
    return out;
}

}  // namespace graincal::calibration
