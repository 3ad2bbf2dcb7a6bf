#include "graincal/calibration/report_measurements.hpp"

#include "graincal/contract/field_table.hpp"
#include "graincal/contract/lab_spec_table.hpp"
#include "graincal/contract/result_fields.hpp"
#include "graincal/contract/soil_report_request_table.hpp"
#include "graincal/interpretation/hardening_soil.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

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

json oedometerSpecOf(const json& shearSpec, const json& stagesKPa) {
    const contract::detail::Variant variant{"oedometer", shearSpec.at("mode").get<std::string>()};
    json spec = json::object();
    for (const auto& [key, value] : shearSpec.items()) {
        const std::string pointer = "/" + key;
        const auto& rows = contract::detail::labSpecTable().rows;
        const bool oedometerHasIt = std::ranges::any_of(rows, [&](const auto& row) {
            return row.pointer == pointer && row.where.covers(variant);
        });
        if (oedometerHasIt) spec[key] = value;
    }
    spec["test"] = "oedometer";
    spec["stages_kPa"] = stagesKPa;
    spec["unload_reload"] = nullptr;
    return spec;
}

std::string oedometerStagesProblem(const std::vector<double>& stages, double referenceKPa,
                                   const std::string& referenceName) {
    if (stages.size() < 5)
        return "has " + std::to_string(stages.size()) +
               " stages; at least five are needed to read E_oed about " + referenceName;
    for (std::size_t i = 1; i < stages.size(); ++i)
        if (!(stages[i] > stages[i - 1]))
            return "must increase: stage " + std::to_string(i) + " is not above the one before it";
    const double low = std::sqrt(stages[0] * stages[1]);
    const double high = std::sqrt(stages[stages.size() - 2] * stages.back());
    if (!(referenceKPa >= low && referenceKPa <= high)) {
        char text[240];
        std::snprintf(text, sizeof text,
                      "%s %g is outside the stages' interval moduli (%.4g to %.4g kPa): add "
                      "stages around it",
                      referenceName.c_str(), referenceKPa, low, high);
        return text;
    }
    return "";
}

OedometerReading readOedometer(const json& result, double referenceKPa) {
    constexpr double kPa = 1e3;
    constexpr double MPa = 1e6;
    OedometerReading reading;
    if (!result.is_object() || result.value("status", std::string()) != "ok") {
        reading.problem = result.is_object() ? result.value("reason", std::string("failed"))
                                             : std::string("no result");
        return reading;
    }
    std::vector<double> stress, strain, k0;
    for (const json& stage : result.at("stages")) {
        if (stage.value("unloading", false)) break;  // primary loading only
        stress.push_back(stage.at("stress_kPa").get<double>() * kPa);
        strain.push_back(stage.at("strain").get<double>());
        k0.push_back(stage.at("K0").get<double>());
    }
    try {
        reading.tangentMPa =
            interpretation::tangentOedometricModulusAt(stress, strain, referenceKPa * kPa) / MPa;
        reading.k0 = interpretation::valueAtStressInLogStress(stress, k0, referenceKPa * kPa);
    } catch (const std::invalid_argument& e) {
        reading.problem = e.what();
    }
    if (!std::isfinite(reading.tangentMPa) && reading.problem.empty())
        reading.problem = "the oedometer's loading curve does not bracket p_ref";
    return reading;
}

std::optional<calibration::Measurement> oedometerMeasurementOf(const json& result,
                                                               double referenceKPa) {
    if (!result.is_object() || !result.contains(result::kSpec)) return std::nullopt;
    const json& spec = result[result::kSpec];
    calibration::Measurement m;
    m.request.parameters = particleParametersOf(spec);
    m.request.seed = spec["sample"]["seed"].get<std::uint64_t>();
    m.request.confiningPa = referenceKPa * 1e3;
    m.request.test = calibration::MeasurementTest::Oedometer;
    const OedometerReading reading = readOedometer(result, referenceKPa);
    m.response.oedometerModulusPa = reading.tangentMPa * 1e6;
    m.response.ok = std::isfinite(reading.tangentMPa) && reading.tangentMPa > 0.0;
    if (!m.response.ok)
        m.response.reason = reading.problem.empty() ? "no E_oed at the reference stress"
                                                    : "oedometer: " + reading.problem;
    return m;
}

// Declared in calibration.hpp beside the other targets' defaults; defined here, where the soil
// report's table is at hand: its default stages are the one declaration of an oedometer's.
std::vector<double> oedometerStagesPaOf(const CalibrationTargets& targets) {
    if (!targets.oedometerStagesPa.empty()) return targets.oedometerStagesPa;
    const auto& table = contract::detail::soilReportRequestTable();
    const auto fallback = [&](const char* pointer) { return *table.row(pointer).fallback.at({}); };
    // Scaled about the soil report's p_ref: the same stages per decade of stress around it.
    const double scale =
        targets.referenceConfiningPa / (fallback("/p_ref_kPa").get<double>() * 1e3);
    std::vector<double> stages;
    for (const json& kPa : fallback("/oedometer_stages_kPa"))
        stages.push_back(kPa.get<double>() * 1e3 * scale);
    return stages;
}

}  // namespace graincal::calibration
