#include "graincal/lab/lab_spec.hpp"

#include "graincal/engine/contact_laws/profiles.hpp"
#include "graincal/engine/contact_laws/registry.hpp"
#include "graincal/lab/runner.hpp"

#include <algorithm>
#include <optional>

namespace graincal::lab::detail {

using contract::SpecError;
using contract::detail::labSpecTable;
using contract::detail::Range;
using contract::detail::Variant;
using contract::detail::withOneDensity;

namespace {

using nlohmann::json;

constexpr double kPa = 1e3, MPa = 1e6, mm = 1e-3;

/// Engine-level checks (several fields at once) come back as InvalidParameter("a.b"): point at
/// the JSON field they are about.
std::string pointerFor(const std::string& field) {
    std::string pointer = "/" + field;
    for (auto& c : pointer)
        if (c == '.') c = '/';
    if (field.rfind("grading.", 0) == 0) pointer = "/sample" + pointer;
    return pointer;
}

/// Reads a canonical lab spec by the table's pointers, in the API's units.
class CanonicalSpec {
  public:
    explicit CanonicalSpec(const json& canonical) : canonical_(canonical) {}
    const json& at(std::string_view pointer) const {
        return canonicalValue(labSpecTable(), canonical_, pointer);
    }
    double number(std::string_view pointer) const { return at(pointer).get<double>(); }
    std::optional<double> optionalNumber(std::string_view pointer) const {
        const json& v = at(pointer);
        return v.is_null() ? std::nullopt : std::optional<double>(v.get<double>());
    }
    std::vector<double> numbers(std::string_view pointer, double scale) const {
        std::vector<double> values;
        for (const auto& v : at(pointer))
            values.push_back(v.get<double>() * scale);
        return values;
    }

  private:
    const json& canonical_;
};

Material readMaterial(const CanonicalSpec& c) {
    Material m;
    m.frictionAngle = radians(c.number("/material/friction_deg"));
    m.youngModulus = c.number("/material/E_MPa") * MPa;
    m.poissonRatio = c.number("/material/poisson");
    m.density = c.number("/material/density_kg_m3");
    m.restitutionNormal = c.number("/material/restitution_normal");
    m.restitutionTangential = c.number("/material/restitution_tangential");
    m.rollingResistance = c.number("/material/rolling_resistance");
    return m;
}

lab::Grading readGrading(const CanonicalSpec& c) {
    lab::Grading g;
    g.diameters = c.numbers("/sample/grading/diameters_mm", mm);
    g.passingFraction = c.numbers("/sample/grading/passing_percent", 0.01);
    g.kind = c.at("/sample/grading/kind") == "discrete" ? lab::GradingKind::Discrete
                                                        : lab::GradingKind::Continuous;
    return g;
}

void readPacking(const CanonicalSpec& c, bool threeD, LabPlan& plan) {
    auto& p = plan.packing;
    p.mode = plan.mode;
    p.wallStiffnessFactor = c.number("/walls/stiffness_factor");
    p.width = c.number("/sample/width_mm") * mm;
    p.height = c.number("/sample/height_mm") * mm;
    if (threeD) p.depth = c.number("/sample/depth_mm") * mm;
    if (const auto dr = c.optionalNumber("/sample/relative_density"))
        p.relativeDensity = *dr;
    else
        p.porosity = c.number("/sample/porosity");
    p.grading = readGrading(c);
    p.seed = c.at("/sample/seed").get<std::uint64_t>();
    const json& file = c.at("/sample/packing_file");
    if (!file.is_null()) plan.packingFile = file.get<std::string>();
    if (!threeD) p.thickness = c.optionalNumber("/sample/thickness_mm").value_or(0.0) * mm;
    if (const auto friction = c.optionalNumber("/sample/generation_friction_deg"))
        p.generationFriction = radians(*friction);
    p.porosityTolerance = c.number("/sample/porosity_tolerance");
    p.generationStress = c.number("/sample/generation_stress_kPa") * kPa;
    p.threads = plan.threads;
}

lab::TestConditions readConditions(const CanonicalSpec& c, const LabPlan& plan) {
    lab::TestConditions t;
    t.material = readMaterial(c);
    t.wallStiffnessFactor = c.number("/walls/stiffness_factor");
    if (const auto wallFriction = c.optionalNumber("/walls/friction_deg"))
        t.wallFriction = radians(*wallFriction);
    t.contactLaw = contactLawNamed(c.at("/numerics/contact_law").get<std::string>());
    const ContactProfile& profile =
        contactProfileNamed(c.at("/numerics/profile").get<std::string>());
    t.tangentialModel = profile.tangentialModel;
    t.contactOptions = profile.options;
    t.clipAttractiveNormalForce = c.at("/numerics/clip_attractive_normal_force").get<bool>();
    t.timeStepSafety = c.number("/numerics/time_step_safety");
    t.cundallDamping = c.number("/numerics/cundall_damping");
    t.unbalancedForceLimit = c.number("/numerics/unbalanced_force_max");
    t.stressTolerance = c.number("/numerics/stress_tolerance");
    t.maxStepsPerStage = c.at("/numerics/max_steps_per_stage").get<std::int64_t>();
    t.servoInertialNumber = c.number("/numerics/servo_inertial_number");
    t.yadeServo = c.at("/numerics/servo").get<std::string>() == "yade";
    t.threads = plan.threads;
    t.thickness = plan.packing.thickness;
    return t;
}

void readShear(const CanonicalSpec& c, const lab::TestConditions& conditions, LabPlan& plan) {
    auto& s = plan.shear;
    s.conditions = conditions;
    s.confiningPa = c.numbers("/confining_kPa", kPa);
    s.axialStrainMax = c.number("/axial_strain_max");
    s.strainRate = c.optionalNumber("/strain_rate_per_s");
    s.inertialNumberMax = c.number("/inertial_number_max");
    s.peakInertialNumber = c.optionalNumber("/peak_inertial_number");
    if (const Range upToTheCeiling{0, s.inertialNumberMax, true, false};
        s.peakInertialNumber && !upToTheCeiling.contains(*s.peakInertialNumber))
        throw outOfRange("/peak_inertial_number", *s.peakInertialNumber, upToTheCeiling);
    s.kineticElasticMax = c.optionalNumber("/kinetic_elastic_max");
    s.stressDropMax = c.optionalNumber("/stress_drop_max");
    s.slowestRateFraction = c.number("/slowest_rate_fraction");
    s.gravity = c.at("/gravity").get<bool>();
    s.recordEvery = c.number("/record_every_strain");
    if (const double loop = c.number("/unload_reload_at_peak_fraction"); loop > 0)
        s.unloadReloadAtPeakFraction = loop;
    const Range upToTheEnd{0, s.axialStrainMax, true, false};
    if (!upToTheEnd.contains(s.recordEvery))
        throw outOfRange("/record_every_strain", s.recordEvery, upToTheEnd);
}

void readOedometer(const CanonicalSpec& c, const lab::TestConditions& conditions, LabPlan& plan) {
    auto& o = plan.oedometer;
    o.conditions = conditions;
    o.stagesPa = c.numbers("/stages_kPa", kPa);
    if (c.at("/unload_reload").is_null()) return;
    const double from = c.number("/unload_reload/from_kPa");
    const double to = c.number("/unload_reload/to_kPa");
    const Range belowTheTop{0, from, true, true};
    if (!belowTheTop.contains(to))
        throw outOfRange("/unload_reload/to_kPa", to, belowTheTop, "kPa");
    try {
        o.addUnloadReload(from * kPa, to * kPa);
    } catch (const InvalidParameter& e) {
        throw SpecError(pointerFor(e.field()), e.what());
    }
}

}  // namespace

Variant labSpecVariant(const json& spec) {
    if (!spec.is_object()) throw SpecError("/", "a lab spec must be a JSON object");
    const auto& table = labSpecTable();
    const auto& tests = *table.row("/test").choices.at({});
    const auto test = spec.find("test");
    // A missing or unknown test is refused by the table's own check, in any variant.
    if (test == spec.end() || !test->is_string() ||
        std::ranges::find(tests, test->get<std::string>()) == tests.end()) {
        canonicalise(table, spec, table.variants.front());
        throw SpecError("/test", "is required");
    }
    Variant variant{test->get<std::string>(), ""};
    variant.mode = table.row("/mode").fallback.at(variant)->get<std::string>();
    const auto mode = spec.find("mode");
    if (mode != spec.end() && mode->is_string()) {
        const std::string asked = mode->get<std::string>();
        if (variant.test == "biaxial" && asked == "3d")
            throw SpecError("/mode", "a biaxial test is plane strain; the 3D test is \"triaxial\"");
        if (variant.test == "triaxial" && asked == "plane_strain")
            throw SpecError("/mode", "a triaxial test is 3D; in plane strain it is \"biaxial\"");
        if (asked == "3d" || asked == "plane_strain") variant.mode = asked;
    }
    return variant;
}

LabPlan readLabSpec(const json& given) {
    const Variant variant = labSpecVariant(given);
    const json spec = withOneDensity(given);
    LabPlan plan;
    plan.test = variant.test;
    plan.mode = variant.mode == "3d" ? lab::Mode::ThreeD : lab::Mode::PlaneStrain;
    plan.canonical = canonicalise(labSpecTable(), spec, variant);
    // Results are bit for bit the same on any number of threads, so the count is checked and
    // kept for the run but is no part of the spec's identity: a result made on one count serves
    // a request on any other (stored runs, sweeps, calibrations).
    plan.threads = plan.canonical.at("numerics").at("threads").get<int>();
    plan.canonical["numerics"].erase("threads");
    const CanonicalSpec c(plan.canonical);
    const bool threeD = plan.mode == lab::Mode::ThreeD;
    const bool shearTest = plan.test == "biaxial" || plan.test == "triaxial";

    readPacking(c, threeD, plan);
    const lab::TestConditions conditions = readConditions(c, plan);
    if (shearTest) readShear(c, conditions, plan);
    if (plan.test == "oedometer") readOedometer(c, conditions, plan);

    // What the table cannot say field by field (a grading that decreases, a sample narrower
    // than four grains) the engine checks; its message points at the field.
    try {
        if (!plan.packingFile) plan.packing.validate();
        if (shearTest) plan.shear.validate();
        if (plan.test == "oedometer") plan.oedometer.validate();
    } catch (const InvalidParameter& e) {
        throw SpecError(pointerFor(e.field()), e.what());
    }

    // A packing is geometry: it is generated with reference grains (the study's elasticity, the
    // spec's density), so every stiffness a calibration tries shares one, as all the study's
    // tests shared one packing.
    plan.packing.material = Material{};
    plan.packing.material.density = conditions.material.density;
    plan.packingKey = {{"mode", variant.mode},
                       {"sample", plan.canonical["sample"]},
                       {"density_kg_m3", plan.canonical["material"]["density_kg_m3"]},
                       {"walls_stiffness_factor", plan.packing.wallStiffnessFactor},
                       {"engine_version", engineVersion()}};
    plan.relationKey = plan.packingKey;
    for (const char* varies : {"seed", "porosity", "relative_density", "porosity_tolerance",
                               "generation_friction_deg", "packing_file"})
        plan.relationKey["sample"].erase(varies);
    return plan;
}

}  // namespace graincal::lab::detail
