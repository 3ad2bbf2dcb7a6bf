#include "lab_spec.hpp"

#include "graincal/service/lab_runner.hpp"
#include "spec_fields.hpp"

#include <cmath>
#include <limits>

namespace graincal::service::detail {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double kPa = 1e3, MPa = 1e6, mm = 1e-3;

const Range positive{0, inf, true};
const Range fraction{0, 1, true, false};

Material readMaterial(Fields& f) {
    Material m;
    m.frictionAngle = radians(f.number("friction_deg", 30, {0, 90, false, true}, "deg"));
    m.youngModulus = f.number("E_MPa", 800, {0, 1e7, true}, "MPa") * MPa;
    m.poissonRatio = f.number("poisson", 0.25, {-1, 0.5, true, true});
    m.density = f.number("density_kg_m3", 2600, {0, 1e5, true}, "kg/m3");
    m.restitutionNormal = f.number("restitution_normal", 0.5, fraction);
    m.restitutionTangential = f.number("restitution_tangential", 0.5, fraction);
    m.rollingResistance = f.number("rolling_resistance", 0, {0, 1});
    return m;
}

lab::Grading readGrading(Fields& f) {
    const lab::Grading study = lab::Grading::study();
    std::vector<double> diameters, passing;
    for (const double d : study.diameters)
        diameters.push_back(d / mm);
    for (const double p : study.passingFraction)
        passing.push_back(p * 100);
    lab::Grading g;
    for (const double d : f.numbers("diameters_mm", diameters, {0, 1000, true}, "mm"))
        g.diameters.push_back(d * mm);
    for (const double p : f.numbers("passing_percent", passing, {0, 100}, "%"))
        g.passingFraction.push_back(p / 100);
    g.kind = f.choice("kind", "discrete", {"discrete", "continuous"}) == "discrete"
                 ? lab::GradingKind::Discrete
                 : lab::GradingKind::Continuous;
    return g;
}

/// Engine-level checks (several fields at once) come back as InvalidParameter("a.b"): point at
/// the JSON field they are about.
std::string pointerFor(const std::string& field) {
    std::string pointer = "/" + field;
    for (auto& c : pointer)
        if (c == '.') c = '/';
    if (field.rfind("grading.", 0) == 0) pointer = "/sample" + pointer;
    return pointer;
}

}  // namespace

LabPlan readLabSpec(const nlohmann::json& spec) {
    if (!spec.is_object()) throw SpecError("/", "a lab spec must be a JSON object");
    LabPlan plan;
    Fields top(&spec, "");
    if (!top.has("test"))
        throw SpecError("/test",
                        "is required: one of \"packing\", \"oedometer\", \"biaxial\", "
                        "\"triaxial\"");
    plan.test = top.choice("test", "", {"packing", "oedometer", "biaxial", "triaxial"});
    const bool shearTest = plan.test == "biaxial" || plan.test == "triaxial";
    const std::string defaultMode = plan.test == "triaxial" ? "3d" : "plane_strain";
    const std::string mode = top.choice("mode", defaultMode, {"plane_strain", "3d"});
    if (plan.test == "biaxial" && mode != "plane_strain")
        throw SpecError("/mode", "a biaxial test is plane strain; the 3D test is \"triaxial\"");
    if (plan.test == "triaxial" && mode != "3d")
        throw SpecError("/mode", "a triaxial test is 3D; in plane strain it is \"biaxial\"");
    plan.mode = mode == "3d" ? lab::Mode::ThreeD : lab::Mode::PlaneStrain;
    const bool threeD = plan.mode == lab::Mode::ThreeD;

    Fields material(top.object("material"), "/material");
    const Material grains = readMaterial(material);
    top.canonical()["material"] = material.finish();

    Fields walls(top.object("walls"), "/walls");
    const double wallFactor = walls.number("stiffness_factor", 10, {0, 1e6, true});
    const auto wallFriction = walls.optionalNumber("friction_deg", {0, 90, false, true}, "deg");
    top.canonical()["walls"] = walls.finish();

    Fields sample(top.object("sample"), "/sample");
    auto& p = plan.packing;
    p.mode = plan.mode;
    p.wallStiffnessFactor = wallFactor;
    p.width = sample.number("width_mm", threeD ? 15 : 50, {0, 1e4, true}, "mm") * mm;
    p.height = sample.number("height_mm", threeD ? 30 : 100, {0, 1e4, true}, "mm") * mm;
    if (threeD)
        p.depth = sample.number("depth_mm", 15, {0, 1e4, true}, "mm") * mm;
    else if (sample.has("depth_mm"))
        throw SpecError("/sample/depth_mm", "is for 3D samples; plane strain has thickness_mm");
    p.porosity = sample.number("porosity", threeD ? 0.40 : 0.16, {0, 1, true, true});
    Fields grading(sample.object("grading"), "/sample/grading");
    p.grading = readGrading(grading);
    sample.canonical()["grading"] = grading.finish();
    p.seed = std::uint64_t(sample.integer("seed", 1, 0, std::int64_t(1) << 53));
    plan.packingFile = sample.optionalText("packing_file");
    if (!threeD) {
        const auto thickness = sample.optionalNumber("thickness_mm", positive, "mm");
        p.thickness = thickness ? *thickness * mm : 0.0;
    } else if (sample.has("thickness_mm")) {
        throw SpecError("/sample/thickness_mm", "is for plane strain samples; 3D has depth_mm");
    }
    p.generationFriction =
        radians(sample.number("generation_friction_deg", 0, {0, 90, false, true}, "deg"));
    p.generationStress = sample.number("generation_stress_kPa", 1, {0, 1e5, true}, "kPa") * kPa;
    top.canonical()["sample"] = sample.finish();

    Fields numerics(top.object("numerics"), "/numerics");
    lab::TestConditions c;
    c.material = grains;
    c.wallStiffnessFactor = wallFactor;
    if (wallFriction) c.wallFriction = radians(*wallFriction);
    c.contactLaw = contactLawNamed(numerics.choice("contact_law", "hertz_mindlin",
                                                   {"hertz_mindlin", "linear_spring_dashpot"}));
    c.clipAttractiveNormalForce = numerics.boolean("clip_attractive_normal_force", false);
    c.timeStepSafety = numerics.number("time_step_safety", 0.5, fraction);
    c.cundallDamping = numerics.number("cundall_damping", 0, {0, 1, false, true});
    c.unbalancedForceLimit = numerics.number("unbalanced_force_max", 0.01, {0, 1, true, true});
    c.stressTolerance = numerics.number("stress_tolerance", 0.01, {0, 0.5, true, true});
    c.maxStepsPerStage = numerics.integer("max_steps_per_stage", 3'000'000, 1000, 1'000'000'000);
    c.servoInertialNumber = numerics.number("servo_inertial_number", 0.01, {0, 0.1, true});
    c.thickness = p.thickness;
    top.canonical()["numerics"] = numerics.finish();

    if (shearTest) {
        auto& s = plan.shear;
        s.conditions = c;
        s.confiningPa.clear();
        for (const double v : top.numbers("confining_kPa", {100}, {0, 1e6, true}, "kPa"))
            s.confiningPa.push_back(v * kPa);
        s.axialStrainMax = top.number("axial_strain_max", 0.25, {0, 0.6, true});
        s.strainRate = top.optionalNumber("strain_rate_per_s", {0, 1e4, true}, "1/s");
        s.inertialNumberMax = top.number("inertial_number_max", 1e-3, {0, 0.1, true});
        s.gravity = top.boolean("gravity", true);
        s.recordEvery = top.number("record_every_strain", 0.0025, {0, s.axialStrainMax, true});
    } else if (plan.test == "oedometer") {
        auto& o = plan.oedometer;
        o.conditions = c;
        std::vector<double> stages;
        for (const double v : lab::OedometerSpec::studyStages())
            stages.push_back(v / kPa);
        o.stagesPa.clear();
        for (const double v : top.numbers("stages_kPa", stages, {0, 1e7, true}, "kPa"))
            o.stagesPa.push_back(v * kPa);
        Fields loop(top.object("unload_reload"), "/unload_reload");
        if (top.has("unload_reload")) {
            const double from = loop.number("from_kPa", 0, {0, 1e7, true}, "kPa");
            const double to = loop.number("to_kPa", 0, {0, from, true, true}, "kPa");
            try {
                o.addUnloadReload(from * kPa, to * kPa);
            } catch (const InvalidParameter& e) {
                throw SpecError(pointerFor(e.field()), e.what());
            }
            top.canonical()["unload_reload"] = loop.finish();
        } else {
            top.canonical()["unload_reload"] = nullptr;
        }
    }
    plan.canonical = top.finish();

    try {
        if (!plan.packingFile) p.validate();
        if (shearTest) plan.shear.validate();
        if (plan.test == "oedometer") plan.oedometer.validate();
    } catch (const InvalidParameter& e) {
        throw SpecError(pointerFor(e.field()), e.what());
    }

    // A packing is geometry: it is generated with reference grains (the study's elasticity, the
    // spec's density), so every stiffness a calibration tries shares one, as all the study's
    // tests shared one packing.
    plan.packing.material = Material{};
    plan.packing.material.density = grains.density;
    plan.packingKey = {{"mode", mode},
                       {"sample", plan.canonical["sample"]},
                       {"density_kg_m3", plan.canonical["material"]["density_kg_m3"]},
                       {"walls_stiffness_factor", wallFactor},
                       {"engine_version", engineVersion()}};
    return plan;
}

}  // namespace graincal::service::detail
