#include "graincal/export/material_export.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "graincal/calibration/report_measurements.hpp"
#include "graincal/calibration/request_spec.hpp"
#include "graincal/engine/contact_laws/profiles.hpp"
#include "material_text.hpp"

namespace graincal::service {

using nlohmann::json;

namespace {

struct FormatEntry {
    MaterialFormat format;
    std::string_view name;
    std::string_view profile;  // the contact-law profile of the code
    std::string_view mediaType;
    std::string_view extension;
};

// The one place that says which profile each code is (numerics.profile): a calibration under
// "yade" exports to Yade without a profile warning.
constexpr FormatEntry kFormats[] = {
    {MaterialFormat::graincal, "graincal", "graincal", "application/json", "json"},
    {MaterialFormat::yade, "yade", "yade", "text/x-python", "py"},
    {MaterialFormat::liggghts, "liggghts", "liggghts", "text/plain", "liggghts"},
};

constexpr std::string_view kStoredBeforeProfiles = "graincal";

const FormatEntry& entryOf(MaterialFormat format) {
    for (const FormatEntry& entry : kFormats) {
        if (entry.format == format) return entry;
    }
    throw std::logic_error("unknown material format");
}

// How far the code's contact law is from the profile a material was calibrated under.
std::string otherProfileWarning(std::string_view profile, MaterialFormat format) {
    const std::string calibrated = "This material was calibrated under the \"" +
                                   std::string(profile) + "\" contact-law profile";
    switch (format) {
        case MaterialFormat::yade:
            return calibrated +
                   ", not Yade's: Yade's Law2_ScGeom_MindlinPhys_Mindlin increments the "
                   "tangential force (dF_t = -k_t dxi), caps it against the total normal force "
                   "and takes a wall as a sphere of the grain's radius (R* = r/2), so the soil's "
                   "stiffness in Yade differs. Calibrate under numerics.profile \"yade\" for "
                   "parameters that carry over to Yade.";
        case MaterialFormat::liggghts:
            return calibrated +
                   ", not LIGGGHTS': its hertz model with tangential history keeps the tangential "
                   "displacement, caps the spring against the total normal force and damps both "
                   "directions with one restitution, so its response differs. Calibrate under "
                   "numerics.profile \"liggghts\" for parameters that carry over to LIGGGHTS.";
        case MaterialFormat::graincal:
            return calibrated + "; this graincal spec runs it under that profile.";
    }
    return calibrated;
}

double medianDiameter(const json& grading) {
    const json& diameters = grading.at("diameters_mm");
    const json& passing = grading.at("passing_percent");
    double previousDiameter = 0.0;
    double previousPassing = 0.0;
    for (std::size_t k = 0; k < diameters.size() && k < passing.size(); ++k) {
        const double d = diameters[k].get<double>();
        const double p = passing[k].get<double>();
        if (p >= 50.0) {
            if (k == 0 || p == previousPassing) return d * 1e-3;
            const double t = (50.0 - previousPassing) / (p - previousPassing);
            return (previousDiameter + t * (d - previousDiameter)) * 1e-3;
        }
        previousDiameter = d;
        previousPassing = p;
    }
    return previousDiameter * 1e-3;
}

std::string describeTargets(const json& request) {
    const json& targets = request.at("targets");
    std::string words;
    // The canonical request names every target, null for those not asked.
    const auto add = [&](const char* key, const std::string& before, const std::string& unit) {
        if (!targets.contains(key) || !targets[key].is_number()) return;
        words += (words.empty() ? "" : ", ") + before + " " +
                 detail::number(targets[key].get<double>()) + unit;
    };
    add("friction_deg", "peak friction", " deg");
    add("residual_friction_deg", "residual friction", " deg");
    add("E_MPa", targets.value("E_definition", std::string("E50")), " MPa");
    add("poisson", "Poisson's ratio", "");
    add("psi_deg", "dilatancy angle", " deg");
    add("m", "E50's stress exponent m", "");
    add("E_oed_MPa", "E_oed^ref", " MPa");
    return words + " at a confining stress of " +
           detail::number(targets.value("reference_confining_kPa", 100.0)) + " kPa";
}

calibration::ParticleParameters answerParameters(std::int64_t calibrationId, const json& answer) {
    if (!answer.is_object() || !answer.contains("parameters") || !answer["parameters"].is_object())
        throw MaterialExportError("calibration " + std::to_string(calibrationId) +
                                  " has no answer to export yet");
    return calibration::particleParametersFrom(answer["parameters"]);
}

// The calibration's lab spec (its test and sample at the reference stress, first packing) with
// the particle parameters found: what `graincal run` takes.
json calibratedSpec(const json& request, const calibration::ParticleParameters& parameters) {
    const calibration::CalibrationPlan plan = calibration::readCalibrationSpec(request);
    const double referenceKPa = plan.request.targets.referenceConfiningPa / 1e3;
    return calibration::withParticleParameters(plan.baseSpec, parameters, 1, {referenceKPa});
}

std::string unsettledWarning(const std::string& outcome) {
    return "The calibration ended " + outcome +
           ", not converged: its explanation says which targets are not settled within "
           "tolerance, and why; this is its best answer.";
}

detail::CalibratedMaterial readMaterial(std::int64_t calibrationId, const json& request,
                                        const json& answer) {
    const calibration::ParticleParameters parameters = answerParameters(calibrationId, answer);
    detail::CalibratedMaterial m;
    m.calibrationId = calibrationId;
    m.outcome = answer.value("status", std::string("unknown"));
    m.profile = calibrationProfile(request);
    m.labSpec = calibratedSpec(request, parameters);
    const double reference = m.labSpec.at("confining_kPa").at(0).get<double>() * 1e3;
    const json& spec = m.labSpec;
    if (spec["numerics"].value("contact_law", std::string()) != "hertz_mindlin")
        throw MaterialExportError(
            "calibration " + std::to_string(calibrationId) + " used the " +
            spec["numerics"].value("contact_law", std::string()) +
            " contact law; the export to other codes covers hertz_mindlin only (the graincal "
            "spec of format=graincal runs it)");
    m.frictionDeg = parameters.frictionDeg;
    m.youngModulusPa = parameters.youngModulusPa;
    m.poissonRatio = parameters.poissonRatio;
    m.rollingResistance = parameters.rollingResistance;
    const json& material = spec.at("material");
    m.densityKgM3 = material.at("density_kg_m3").get<double>();
    m.restitutionNormal = material.at("restitution_normal").get<double>();
    m.restitutionTangential = material.at("restitution_tangential").get<double>();
    const json& walls = spec.at("walls");
    m.wallStiffnessFactor = walls.at("stiffness_factor").get<double>();
    m.wallFrictionDeg =
        walls["friction_deg"].is_number() ? walls["friction_deg"].get<double>() : m.frictionDeg;
    m.planeStrain = spec.value("mode", std::string("plane_strain")) == "plane_strain";
    m.gravity = spec.value("gravity", true);
    m.clipAttractiveNormalForce = spec["numerics"].value("clip_attractive_normal_force", false) ||
                                  contactProfileNamed(m.profile).options.clipAttractiveNormalForce;
    m.restitutionAfterClipping = contactProfileNamed(m.profile).options.restitutionAfterClipping;
    m.cundallDamping = spec["numerics"].value("cundall_damping", 0.0);
    m.timeStepSafety = spec["numerics"].value("time_step_safety", 0.5);
    m.referenceConfiningPa = reference;
    m.medianDiameterM = medianDiameter(spec.at("sample").at("grading"));
    m.targets = describeTargets(request);
    return m;
}

std::vector<std::string> warningsFor(const detail::CalibratedMaterial& m, MaterialFormat format) {
    std::vector<std::string> warnings;
    if (m.outcome != "converged") warnings.push_back(unsettledWarning(m.outcome));
    if (m.profile != nativeProfile(format))
        warnings.push_back(otherProfileWarning(m.profile, format));
    if (format == MaterialFormat::liggghts) {
        if (m.restitutionTangential != m.restitutionNormal)
            warnings.push_back(
                "LIGGGHTS damps the tangential direction with the normal restitution (" +
                detail::number(m.restitutionNormal) + "); graincal's tangential restitution " +
                detail::number(m.restitutionTangential) + " does not carry over.");
        if (m.cundallDamping > 0)
            warnings.push_back("graincal's non-viscous (Cundall) damping " +
                               detail::number(m.cundallDamping) +
                               " has no counterpart in LIGGGHTS' pair style.");
    }
    if (format == MaterialFormat::yade && m.rollingResistance > 0)
        warnings.push_back(
            "Yade's Hertz-Mindlin rolling spring has a fixed stiffness krot; graincal's grows "
            "with the normal stiffness. krot is set for two median grains at the reference "
            "confining stress: rolling resistance carries over only near that stress.");
    return warnings;
}

}  // namespace

std::optional<MaterialFormat> parseMaterialFormat(std::string_view name) {
    for (const FormatEntry& entry : kFormats) {
        if (entry.name == name) return entry.format;
    }
    return std::nullopt;
}

std::string_view formatName(MaterialFormat format) {
    return entryOf(format).name;
}

std::string_view nativeProfile(MaterialFormat format) {
    return entryOf(format).profile;
}

std::string calibrationProfile(const json& request) {
    const json::json_pointer pointer("/numerics/profile");
    if (request.contains(pointer) && request[pointer].is_string())
        return request[pointer].get<std::string>();
    // A request stored before profiles existed ran graincal's own law.
    return std::string(kStoredBeforeProfiles);
}

MaterialExport exportMaterial(std::int64_t calibrationId, const json& request, const json& answer,
                              MaterialFormat format) {
    const FormatEntry& entry = entryOf(format);
    MaterialExport out;
    out.mediaType = entry.mediaType;
    out.filename = "graincal-calibration-" + std::to_string(calibrationId) + "-" +
                   std::string(entry.name) + "." + std::string(entry.extension);
    out.profile = calibrationProfile(request);
    if (format == MaterialFormat::graincal) {
        // graincal runs its own law whatever the spec names: no contact-law check here.
        out.text = calibratedSpec(request, answerParameters(calibrationId, answer)).dump(2) + "\n";
        const std::string outcome = answer.value("status", std::string("unknown"));
        if (outcome != "converged") out.warnings.push_back(unsettledWarning(outcome));
        return out;
    }
    const detail::CalibratedMaterial material = readMaterial(calibrationId, request, answer);
    out.warnings = warningsFor(material, format);
    out.text = format == MaterialFormat::yade ? detail::yadeText(material, out.warnings)
                                              : detail::liggghtsText(material, out.warnings);
    return out;
}

namespace detail {

double hertzDampingRatio(double restitution) {
    const double logarithm = std::log(restitution);
    return -std::sqrt(5.0 / 6.0) * logarithm /
           std::sqrt(logarithm * logarithm + std::numbers::pi * std::numbers::pi);
}

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", value);
    return text;
}

std::string headerComment(const CalibratedMaterial& m, const std::vector<std::string>& warnings) {
    const std::vector<std::string> lines = {
        "Material calibrated by graincal: calibration " + std::to_string(m.calibrationId) + " (" +
            m.outcome + "), contact-law profile \"" + m.profile + "\".",
        "Targets: " + m.targets + ".",
        "Particle parameters: friction angle " + number(m.frictionDeg) + " deg, E_p " +
            number(m.youngModulusPa / 1e6) + " MPa, Poisson's ratio " + number(m.poissonRatio) +
            ", rolling resistance " + number(m.rollingResistance) + "; density " +
            number(m.densityKgM3) + " kg/m3, restitution " + number(m.restitutionNormal) +
            " (normal), " + number(m.restitutionTangential) + " (tangential).",
        "Walls: the grains' material with E x" + number(m.wallStiffnessFactor) +
            ", friction angle " + number(m.wallFrictionDeg) + " deg."};
    std::string comment;
    for (const std::string& line : lines)
        comment += "# " + line + "\n";
    for (const std::string& warning : warnings)
        comment += "# WARNING: " + warning + "\n";
    return comment;
}

}  // namespace detail

}  // namespace graincal::service
