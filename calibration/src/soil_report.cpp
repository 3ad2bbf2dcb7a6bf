#include "graincal/calibration/soil_report.hpp"

#include "graincal/calibration/report_measurements.hpp"

#include "graincal/contract/field_table.hpp"
#include "graincal/contract/lab_spec_table.hpp"
#include "graincal/contract/soil_report_request_table.hpp"
#include "graincal/contract/spec_error.hpp"
#include "graincal/interpretation/hardening_soil.hpp"
#include "graincal/interpretation/mohr_coulomb.hpp"
#include "graincal/lab/runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <sstream>

namespace graincal::calibration {

using nlohmann::json;
namespace interp = graincal::interpretation;

namespace {

constexpr double kPa = 1e3;
constexpr double MPa = 1e6;

double sinDeg(double degrees) {
    return std::sin(degrees * std::numbers::pi / 180.0);
}

/// A number of a result, NaN where it is null or missing.
double numberAt(const json& object, const json::json_pointer& pointer) {
    if (!object.is_object() || !object.contains(pointer)) return std::nan("");
    const json& value = object.at(pointer);
    return value.is_number() ? value.get<double>() : std::nan("");
}

json finiteOrNull(double value) {
    return std::isfinite(value) ? json(value) : json(nullptr);
}

json withSeedAndStress(json spec, std::uint64_t seed, const json& confining) {
    spec["sample"]["seed"] = seed;
    if (!confining.is_null()) spec["confining_kPa"] = confining;
    return lab::canonicalLabSpec(spec);
}

void checkStages(const std::vector<double>& stages, double referenceKPa) {
    const std::string problem = oedometerStagesProblem(stages, referenceKPa, "p_ref_kPa");
    if (!problem.empty()) throw contract::SpecError("/oedometer_stages_kPa", problem);
}

/// Mean, SD and SE over the packings where the value is measured.
json statistic(const std::vector<double>& values, const std::string& unit,
               const std::string& what) {
    std::vector<double> measured;
    for (const double v : values)
        if (std::isfinite(v)) measured.push_back(v);
    json out = {{"unit", unit}, {"what", what}, {"packings", measured.size()}};
    json perPacking = json::array();
    for (const double v : values)
        perPacking.push_back(finiteOrNull(v));
    out["per_packing"] = perPacking;
    if (measured.empty()) {
        out["mean"] = nullptr;
        out["sd"] = nullptr;
        out["se"] = nullptr;
        return out;
    }
    double mean = 0.0;
    for (const double v : measured)
        mean += v / double(measured.size());
    out["mean"] = mean;
    if (measured.size() < 2) {
        out["sd"] = nullptr;
        out["se"] = nullptr;
        return out;
    }
    double ss = 0.0;
    for (const double v : measured)
        ss += (v - mean) * (v - mean);
    const double sd = std::sqrt(ss / double(measured.size() - 1));
    out["sd"] = sd;
    out["se"] = sd / std::sqrt(double(measured.size()));
    return out;
}

double meanOfFinite(const std::vector<double>& values) {
    double sum = 0.0;
    int n = 0;
    for (const double v : values)
        if (std::isfinite(v)) sum += v, ++n;
    return n > 0 ? sum / n : std::nan("");
}

struct StressReading {
    double confiningKPa = 0;
    double peakFrictionDeg = std::nan("");
    double e50MPa = std::nan("");
    double eUrMPa = std::nan("");
    double nuUr = std::nan("");
    double dilatancyDeg = std::nan("");
    interp::FailureRatio failureRatio;
    std::string problem;
};

StressReading readShear(const json& result, double confiningKPa) {
    StressReading reading;
    reading.confiningKPa = confiningKPa;
    if (!result.is_object() || result.value("status", std::string()) != "ok") {
        reading.problem = result.is_object() ? result.value("reason", std::string("failed"))
                                             : std::string("no result");
        return reading;
    }
    const json& stage = result.at("stages").at(0);
    reading.peakFrictionDeg = numberAt(stage, "/definitions/friction_deg/fitted_peak"_json_pointer);
    reading.e50MPa = numberAt(stage, "/definitions/E_MPa/E50"_json_pointer);
    reading.eUrMPa = numberAt(stage, "/definitions/E_MPa/E_ur"_json_pointer);
    reading.nuUr = numberAt(stage, "/definitions/poisson/unload_reload"_json_pointer);
    reading.dilatancyDeg = numberAt(stage, "/dilatancy_angle_deg"_json_pointer);
    const auto strain = stage.at("curve").at("axial_strain").get<std::vector<double>>();
    auto q = stage.at("curve").at("q_kPa").get<std::vector<double>>();
    for (double& v : q)
        v *= kPa;
    if (strain.size() >= 3) reading.failureRatio = interp::fitFailureRatio(strain, q);
    return reading;
}

json stressReadingJson(const StressReading& r) {
    return {{"confining_kPa", r.confiningKPa},
            {"peak_friction_deg", finiteOrNull(r.peakFrictionDeg)},
            {"E50_MPa", finiteOrNull(r.e50MPa)},
            {"E_ur_MPa", finiteOrNull(r.eUrMPa)},
            {"nu_ur", finiteOrNull(r.nuUr)},
            {"psi_deg", finiteOrNull(r.dilatancyDeg)},
            {"q_f_kPa", finiteOrNull(r.failureRatio.failureDeviatorPa / kPa)},
            {"q_a_kPa", finiteOrNull(r.failureRatio.asymptoticDeviatorPa / kPa)},
            {"R_f", finiteOrNull(r.failureRatio.ratio)},
            {"R_f_fit",
             {{"ok", r.failureRatio.quality.ok},
              {"r2", finiteOrNull(r.failureRatio.quality.rSquared)},
              {"points", r.failureRatio.quality.pointCount},
              {"message", r.failureRatio.quality.message}}},
            {"problem", r.problem.empty() ? json(nullptr) : json(r.problem)}};
}

json fitJson(const interp::StressDependentModulus& fit) {
    return {{"ref_MPa", finiteOrNull(fit.referenceModulusPa / MPa)},
            {"m", finiteOrNull(fit.exponent)},
            {"m_se", finiteOrNull(fit.exponentStandardError)},
            {"ref_relative_se", finiteOrNull(fit.logReferenceModulusStandardError)},
            {"r2", finiteOrNull(fit.quality.rSquared)},
            {"points", fit.quality.pointCount},
            {"ok", fit.quality.ok},
            {"message", fit.quality.message}};
}

/// The stress law fitted over the stresses where `modulus` is measured; nullopt with fewer than
/// two.
std::optional<interp::StressDependentModulus> stressLaw(const std::vector<StressReading>& readings,
                                                        double StressReading::*modulus,
                                                        double phiDeg, double cohesionPa,
                                                        double referencePa,
                                                        std::optional<double> exponent) {
    std::vector<double> stress, value;
    for (const auto& r : readings)
        if (std::isfinite(r.*modulus) && r.*modulus > 0) {
            stress.push_back(r.confiningKPa * kPa);
            value.push_back(r.*modulus * MPa);
        }
    if (stress.size() < (exponent ? 1u : 2u) || !std::isfinite(phiDeg)) return std::nullopt;
    try {
        return exponent ? interp::fitReferenceModulusAtExponent(stress, value, *exponent, phiDeg,
                                                                cohesionPa, referencePa)
                        : interp::fitStressDependentModulus(stress, value, phiDeg, cohesionPa,
                                                            referencePa);
    } catch (const std::invalid_argument&) {
        return std::nullopt;
    }
}

}  // namespace

SoilReportPlan readSoilReportRequest(const json& request) {
    if (!request.is_object())
        throw contract::SpecError("/", "a soil report request must be a JSON object");
    const auto& table = contract::detail::soilReportRequestTable();
    SoilReportPlan plan;
    plan.canonical =
        contract::detail::canonicalise(table, contract::detail::withOneDensity(request),
                                       contract::detail::chosenVariant(table, request, "test"));
    json shear = plan.canonical;
    for (const char* own : {"replicates", "p_ref_kPa", "oedometer_stages_kPa"})
        shear.erase(own);
    plan.shearSpec = lab::canonicalLabSpec(shear);

    plan.confiningKPa = plan.shearSpec.at("confining_kPa").get<std::vector<double>>();
    if (std::set<double>(plan.confiningKPa.begin(), plan.confiningKPa.end()).size() < 3)
        throw contract::SpecError("/confining_kPa",
                                  "needs at least three different stresses (the report fits m "
                                  "over them); got " +
                                      std::to_string(plan.confiningKPa.size()));
    plan.referenceStressKPa = plan.canonical.at("p_ref_kPa").get<double>();
    const auto stages = plan.canonical.at("oedometer_stages_kPa").get<std::vector<double>>();
    checkStages(stages, plan.referenceStressKPa);

    const auto firstSeed = plan.shearSpec.at("sample").at("seed").get<std::uint64_t>();
    const int replicates = plan.canonical.at("replicates").get<int>();
    const json oedometer = oedometerSpecOf(plan.shearSpec, plan.canonical["oedometer_stages_kPa"]);
    for (int k = 0; k < replicates; ++k) {
        const std::uint64_t seed = firstSeed + std::uint64_t(k);
        plan.seeds.push_back(seed);
        plan.runs.push_back(
            {SoilReportRun::Kind::oedometer, seed, 0, withSeedAndStress(oedometer, seed, nullptr)});
        for (const double sigma : plan.confiningKPa)
            plan.runs.push_back({SoilReportRun::Kind::shear, seed, sigma,
                                 withSeedAndStress(plan.shearSpec, seed, json::array({sigma}))});
    }
    return plan;
}

json soilReport(const SoilReportPlan& plan, const std::vector<json>& results) {
    if (results.size() != plan.runs.size())
        throw std::invalid_argument("soilReport: " + std::to_string(results.size()) +
                                    " results for " + std::to_string(plan.runs.size()) + " runs");
    const double referencePa = plan.referenceStressKPa * kPa;
    const bool planeStrain = plan.shearSpec.at("mode") == "plane_strain";

    std::vector<double> e50Ref, m, eUrRef, mUr, nuUr, eOedRef, phi, cohesion, psi, rf, k0, jaky,
        phiTriaxial;
    json packings = json::array();
    json problems = json::array();
    for (const std::uint64_t seed : plan.seeds) {
        std::vector<StressReading> readings;
        OedometerReading oedometer;
        for (std::size_t i = 0; i < plan.runs.size(); ++i) {
            const auto& run = plan.runs[i];
            if (run.seed != seed) continue;
            if (run.kind == SoilReportRun::Kind::oedometer)
                oedometer = readOedometer(results[i], plan.referenceStressKPa);
            else
                readings.push_back(readShear(results[i], run.confiningKPa));
        }
        json packing = {{"seed", seed}};
        json packingProblems = json::array();
        for (const auto& r : readings)
            if (!r.problem.empty())
                packingProblems.push_back("shear at " + std::to_string(int(r.confiningKPa)) +
                                          " kPa: " + r.problem);
        if (!oedometer.problem.empty())
            packingProblems.push_back("oedometer: " + oedometer.problem);

        // The envelope of the fitted peaks.
        std::vector<double> sigma3, sigma1;
        for (const auto& r : readings)
            if (std::isfinite(r.peakFrictionDeg)) {
                const double s = sinDeg(r.peakFrictionDeg);
                sigma3.push_back(r.confiningKPa * kPa);
                sigma1.push_back(r.confiningKPa * kPa * (1 + s) / (1 - s));
            }
        double phiDeg = std::nan("");
        double cohesionPa = std::nan("");
        if (sigma3.size() >= 2) {
            const auto envelope = interp::fitMohrCoulomb(sigma3, sigma1);
            if (envelope.quality.ok) {
                phiDeg = envelope.frictionAngleDeg;
                cohesionPa = envelope.cohesionPa;
            }
            packing["envelope"] = {{"phi_deg", finiteOrNull(phiDeg)},
                                   {"c_kPa", finiteOrNull(cohesionPa / kPa)},
                                   {"r2", finiteOrNull(envelope.quality.rSquared)},
                                   {"message", envelope.quality.message}};
        }
        // A negative intercept is the tests' scatter, not a tension strength of a sand: the
        // stress law then takes c = 0 (its bracket σ sin φ), as the study took c ≈ 0.5 kPa as 0.
        const double lawCohesionPa = std::isfinite(cohesionPa) ? std::max(cohesionPa, 0.0) : 0.0;
        const auto e50Law = stressLaw(readings, &StressReading::e50MPa, phiDeg, lawCohesionPa,
                                      referencePa, std::nullopt);
        std::optional<interp::StressDependentModulus> urLaw, urFree;
        if (e50Law && e50Law->quality.ok) {
            urLaw = stressLaw(readings, &StressReading::eUrMPa, phiDeg, lawCohesionPa, referencePa,
                              e50Law->exponent);
        }
        urFree = stressLaw(readings, &StressReading::eUrMPa, phiDeg, lawCohesionPa, referencePa,
                           std::nullopt);
        packing["E50_law"] = e50Law ? fitJson(*e50Law) : json(nullptr);
        packing["E_ur_law_at_m"] = urLaw ? fitJson(*urLaw) : json(nullptr);
        packing["E_ur_law_free"] = urFree ? fitJson(*urFree) : json(nullptr);
        json perStress = json::array();
        std::vector<double> nu, dil, ratio;
        for (const auto& r : readings) {
            perStress.push_back(stressReadingJson(r));
            nu.push_back(r.nuUr);
            dil.push_back(r.dilatancyDeg);
            ratio.push_back(r.failureRatio.quality.ok ? r.failureRatio.ratio : std::nan(""));
        }
        packing["stresses"] = perStress;
        packing["oedometer"] = {{"E_oed_ref_MPa", finiteOrNull(oedometer.tangentMPa)},
                                {"K0_nc", finiteOrNull(oedometer.k0)}};
        packing["problems"] = packingProblems;
        for (const auto& p : packingProblems)
            problems.push_back("seed " + std::to_string(seed) + ", " + p.get<std::string>());
        packings.push_back(packing);

        const auto ok = [](const std::optional<interp::StressDependentModulus>& law) {
            return law && law->quality.ok;
        };
        e50Ref.push_back(ok(e50Law) ? e50Law->referenceModulusPa / MPa : std::nan(""));
        m.push_back(ok(e50Law) ? e50Law->exponent : std::nan(""));
        eUrRef.push_back(ok(urLaw) ? urLaw->referenceModulusPa / MPa : std::nan(""));
        mUr.push_back(ok(urFree) ? urFree->exponent : std::nan(""));
        nuUr.push_back(meanOfFinite(nu));
        eOedRef.push_back(oedometer.tangentMPa);
        phi.push_back(phiDeg);
        cohesion.push_back(cohesionPa / kPa);
        psi.push_back(meanOfFinite(dil));
        rf.push_back(meanOfFinite(ratio));
        k0.push_back(oedometer.k0);
        jaky.push_back(std::isfinite(phiDeg) ? interp::jakyEarthPressureCoefficient(phiDeg)
                                             : std::nan(""));
        phiTriaxial.push_back(std::isfinite(phiDeg)
                                  ? interp::triaxialFrictionFromPlaneStrainDeg(phiDeg)
                                  : std::nan(""));
    }

    const std::string pRef = std::to_string(int(std::lround(plan.referenceStressKPa)));
    json parameters = {
        {"E50_ref_MPa", statistic(e50Ref, "MPa",
                                  "secant at half the peak, at p_ref = " + pRef +
                                      " kPa, from HS's stress law fitted over the confining "
                                      "stresses")},
        {"m", statistic(m, "", "the stress exponent of E50")},
        {"E_oed_ref_MPa",
         statistic(eOedRef, "MPa", "tangent of the oedometer's loading curve at sigma1 = p_ref")},
        {"E_ur_ref_MPa", statistic(eUrRef, "MPa",
                                   "of the unload-reload loops at p_ref, the stress law at E50's "
                                   "m (PLAXIS has one m)")},
        {"m_ur", statistic(mUr, "", "E_ur's own stress exponent, fitted freely (for comparison)")},
        {"nu_ur", statistic(nuUr, "", "of the unload-reload loops, the mean over the stresses")},
        {"phi_deg", statistic(phi, "deg", "Mohr-Coulomb envelope of the fitted peaks")},
        {"c_kPa", statistic(cohesion, "kPa", "the envelope's intercept")},
        {"psi_deg",
         statistic(psi, "deg", "at the peak dilatancy rate, the mean over the stresses")},
        {"R_f", statistic(rf, "",
                          "q_f / q_a of the Duncan-Chang hyperbola (70-95 % of the peak), the "
                          "mean over the stresses")},
        {"K0_nc",
         statistic(k0, "", "sigma_h / sigma_v on the oedometer's primary loading at p_ref")},
        {"K0_jaky", statistic(jaky, "", "Jaky's 1 - sin phi', for comparison")},
    };
    json report = {{"test", plan.shearSpec.at("test")},
                   {"mode", plan.shearSpec.at("mode")},
                   {"p_ref_kPa", plan.referenceStressKPa},
                   {"confining_kPa", plan.confiningKPa},
                   {"seeds", plan.seeds},
                   {"parameters", parameters},
                   {"packings", packings},
                   {"problems", problems},
                   {"engine_version", lab::engineVersion()},
                   {"interpretation_version", lab::interpretationVersion()}};
    if (planeStrain) {
        report["parameters"]["phi_triaxial_deg"] =
            statistic(phiTriaxial, "deg",
                      "the triaxial equivalent of the plane-strain phi' by Lade & Lee (1976): "
                      "phi_ps = 1.5 phi_tx - 17 deg above 34 deg, equal below");
        report["plane_strain"] =
            "Plane strain (a biaxial test of disks): the moduli are the soil's Young's moduli, "
            "converted from the plane-strain slopes with the Poisson's ratio of their own "
            "definition (E = E_ps (1 - nu^2)); psi is read with the plane-strain dilatancy "
            "formula; phi' is the plane-strain angle, with its triaxial equivalent beside it "
            "(an empirical relation for sands, not a property of the disks).";
    }
    return report;
}

namespace {

std::string number(const json& value) {
    if (!value.is_number()) return "";
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value.get<double>());
    return text;
}

std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (const char c : text)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

}  // namespace

std::string soilReportCsv(const json& report) {
    std::ostringstream out;
    out << "parameter,unit,mean,sd,se,packings,what\n";
    for (const auto& [name, p] : report.at("parameters").items())
        out << name << "," << p.at("unit").get<std::string>() << "," << number(p.at("mean")) << ","
            << number(p.at("sd")) << "," << number(p.at("se")) << ","
            << p.at("packings").get<std::size_t>() << "," << quoted(p.at("what")) << "\n";
    return out.str();
}

std::string soilReportPlaxisTable(const json& report) {
    const json& p = report.at("parameters");
    std::ostringstream out;
    out << "# PLAXIS Hardening Soil parameters from graincal (mean over "
        << report.at("seeds").size() << " packings; SE its standard error)\n"
        << "parameter\tvalue\tSE\tunit\n";
    const auto row = [&](const char* name, const char* key, double scale, const char* unit) {
        const json& s = p.at(key);
        const auto scaled = [&](const json& v) {
            return v.is_number() ? number(v.get<double>() * scale) : std::string();
        };
        out << name << "\t" << scaled(s.at("mean")) << "\t" << scaled(s.at("se")) << "\t" << unit
            << "\n";
    };
    row("E50ref", "E50_ref_MPa", 1e3, "kN/m2");
    row("Eoedref", "E_oed_ref_MPa", 1e3, "kN/m2");
    row("Eurref", "E_ur_ref_MPa", 1e3, "kN/m2");
    row("power (m)", "m", 1, "-");
    // PLAXIS takes no negative c'ref: an envelope intercept below zero is the tests' scatter
    // (the stress laws above took c = 0 for it too), so 0 is entered and the measured one said.
    const json& cohesion = p.at("c_kPa");
    const bool cohesionBelowZero =
        cohesion.at("mean").is_number() && cohesion.at("mean").get<double>() < 0;
    if (cohesionBelowZero) {
        out << "c'ref\t0\t\tkN/m2\n";
    } else {
        row("c'ref", "c_kPa", 1, "kN/m2");
    }
    row("phi'", report.at("mode") == "plane_strain" ? "phi_triaxial_deg" : "phi_deg", 1, "deg");
    row("psi", "psi_deg", 1, "deg");
    row("nu_ur", "nu_ur", 1, "-");
    out << "pref\t" << number(report.at("p_ref_kPa")) << "\t\tkN/m2\n";
    row("K0nc", "K0_nc", 1, "-");
    row("Rf", "R_f", 1, "-");
    if (cohesionBelowZero)
        out << "# c'ref: the envelope's intercept is " << number(cohesion.at("mean")) << " +- "
            << number(cohesion.at("se"))
            << " kPa, below zero (scatter of the tests): 0 entered; PLAXIS advises a small "
               "positive c'ref for numerical stability\n";
    if (report.at("mode") == "plane_strain")
        out << "# phi' is the triaxial equivalent (Lade & Lee 1976) of the plane-strain angle "
            << number(p.at("phi_deg").at("mean")) << " deg; see the report\n";
    return out.str();
}

}  // namespace graincal::calibration
