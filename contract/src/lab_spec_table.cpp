// The lab spec's fields: the public contract of the virtual laboratory, one row each. Units are
// the API's (kPa, MPa, mm, degrees) and in the field names; lab_spec.cpp converts to SI for the
// engine. Defaults are the study's (SPEC.md; the grading is its Table 3.2).

#include "graincal/contract/lab_spec_table.hpp"

#include <string_view>

#include "graincal/engine/contact_laws/profiles.hpp"
#include "graincal/engine/contact_laws/registry.hpp"

#include <cmath>
#include <limits>

namespace graincal::contract::detail {

namespace {

using nlohmann::json;
using enum FieldType;

constexpr double inf = std::numeric_limits<double>::infinity();

const Where shearTests{{"biaxial", "triaxial"}, {}};
const Where oedometer{{"oedometer"}, {}};

/// The study's oedometer stages: 1 kPa doubling to 32768 kPa.
json studyStagesKPa() {
    json stages = json::array();
    for (int k = 0; k <= 15; ++k)
        stages.push_back(std::ldexp(1.0, k));
    return stages;
}

SpecTable makeLabSpecTable() {
    SpecTable t;
    t.name = "lab spec";
    t.schemaName = "LabSpec";
    t.description =
        "A virtual laboratory test in the field's units (kPa, MPa, mm, degrees): one of the "
        "variants below, chosen by test (and mode for a packing or an oedometer). Every field "
        "but test has a default; unknown fields are refused. The server canonicalises it "
        "(defaults filled in, numbers as written); its canonical text and the engine and "
        "interpretation versions are the cache key.";
    t.testPointer = "/test";
    t.modePointer = "/mode";
    t.modeLabels = studyModeLabels();
    t.crossChecks = {
        "sample.grading: diameters_mm strictly increasing, passing_percent non-decreasing, "
        "one passing value per diameter",
        "sample: at least 4 of the largest grains across its width, height (and depth)",
        "record_every_strain at most axial_strain_max",
        "sample: porosity or relative_density, not both (porosity given: relative_density is "
        "null)",
        "unload_reload: to_kPa below from_kPa, from_kPa one of stages_kPa",
    };
    t.variants = {{"packing", "plane_strain"},   {"packing", "3d"},
                  {"oedometer", "plane_strain"}, {"oedometer", "3d"},
                  {"biaxial", "plane_strain"},   {"triaxial", "3d"}};
    using Modes = PerVariant<std::vector<std::string>>;
    using ModeDefault = PerVariant<json>;
    t.rows = {
        {.pointer = "/test",
         .type = choice,
         .choices = std::vector<std::string>{"packing", "oedometer", "biaxial", "triaxial"},
         .required = true,
         .doc = "the virtual test: a packing, an oedometer, a biaxial test (plane strain) or a "
                "triaxial test (3D)"},
        {.pointer = "/mode",
         .type = choice,
         .fallback = ModeDefault({{Where{{"triaxial"}, {}}, "3d"}, {Where{}, "plane_strain"}}),
         .choices = Modes({{Where{{"biaxial"}, {}}, {"plane_strain"}},
                           {Where{{"triaxial"}, {}}, {"3d"}},
                           {Where{}, {"plane_strain", "3d"}}}),
         .doc = "plane strain (disks) or 3D (spheres); fixed by a biaxial or triaxial test"},

        {.pointer = "/material", .type = object, .doc = "the grains"},
        {.pointer = "/material/friction_deg",
         .unit = "deg",
         .fallback = 30.0,
         .range = fromBelow(0, 90),
         .doc = "interparticle friction angle phi_mu"},
        {.pointer = "/material/E_MPa",
         .unit = "MPa",
         .fallback = 800.0,
         .range = above(0, 1e7),
         .doc = "Young's modulus of the grains E_p"},
        {.pointer = "/material/poisson",
         .fallback = 0.25,
         .range = open(-1, 0.5),
         .doc = "Poisson's ratio of the grains nu_p"},
        {.pointer = "/material/density_kg_m3",
         .unit = "kg/m3",
         .fallback = 2600.0,
         .range = above(0, 1e5),
         .doc = "density of the grains"},
        {.pointer = "/material/restitution_normal",
         .fallback = 0.5,
         .range = above(0, 1),
         .doc = "normal coefficient of restitution (sets the contact damping)"},
        {.pointer = "/material/restitution_tangential",
         .fallback = 0.5,
         .range = above(0, 1),
         .doc = "tangential coefficient of restitution"},
        {.pointer = "/material/rolling_resistance",
         .fallback = 0.0,
         .range = closed(0, 1),
         .doc = "rolling resistance coefficient mu_r (0: none)"},

        {.pointer = "/walls", .type = object, .doc = "the rigid walls around the sample"},
        {.pointer = "/walls/stiffness_factor",
         .fallback = 10.0,
         .range = above(0, 1e6),
         .doc = "wall Young's modulus as a multiple of the grains'"},
        {.pointer = "/walls/friction_deg",
         .unit = "deg",
         .fallback = nullptr,
         .range = fromBelow(0, 90),
         .nullable = true,
         .doc = "wall friction angle; null: the grains' (the study's walls)"},

        {.pointer = "/sample", .type = object, .doc = "the sample and how its packing is made"},
        {.pointer = "/sample/width_mm",
         .unit = "mm",
         .fallback = byMode<json>(50.0, 15.0),
         .range = above(0, 1e4),
         .doc = "sample width"},
        {.pointer = "/sample/height_mm",
         .unit = "mm",
         .fallback = byMode<json>(100.0, 30.0),
         .range = above(0, 1e4),
         .doc = "sample height (the axial direction)"},
        {.pointer = "/sample/depth_mm",
         .unit = "mm",
         .fallback = 15.0,
         .range = above(0, 1e4),
         .where = {{}, {"3d"}},
         .doc = "sample depth",
         .elsewhere = "is for 3D samples; plane strain has thickness_mm"},
        {.pointer = "/sample/relative_density",
         .fallback = 0.9,
         .range = closed(0, 1),
         .nullable = true,
         .doc = "relative density D_r (ASTM D4253/D4254, on void ratios) between the loosest (0) "
                "and densest (1) states this grading packs to in this sample, measured on each "
                "seed; null when porosity is given"},
        {.pointer = "/sample/porosity",
         .fallback = nullptr,
         .range = byMode(closed(0.12, 0.30), closed(0.33, 0.48)),
         .nullable = true,
         .doc = "target porosity instead of relative_density (plane strain: by area, random disk "
                "packings hold 0.12-0.30; 3D: by volume, random sphere packings 0.33-0.48; what "
                "packs depends on the grading, the sample size and the seed); null: set by "
                "relative_density"},
        {.pointer = "/sample/grading", .type = object, .doc = "the grain size distribution"},
        {.pointer = "/sample/grading/diameters_mm",
         .type = numberList,
         .unit = "mm",
         .fallback = json::array({0.6, 0.9, 1.2, 1.5, 1.8, 2.1, 2.4}),
         .range = above(0, 1000),
         .doc = "sieve diameters, strictly increasing"},
        {.pointer = "/sample/grading/passing_percent",
         .type = numberList,
         .unit = "%",
         .fallback = json::array({0.1, 7.3, 41.3, 76.8, 93.5, 98.5, 100.0}),
         .range = closed(0, 100),
         .doc = "cumulative mass passing each sieve, non-decreasing, one per diameter"},
        {.pointer = "/sample/grading/kind",
         .type = choice,
         .fallback = "discrete",
         .choices = std::vector<std::string>{"discrete", "continuous"},
         .doc = "discrete: grains of exactly the sieve sizes (as Yade's PSD); continuous: "
                "between sieves, linear in log d"},
        {.pointer = "/sample/seed",
         .type = integer,
         .fallback = 1,
         .range = closed(0, 9007199254740992.0),
         .doc = "random seed of the packing (another seed is another replicate)"},
        {.pointer = "/sample/packing_file",
         .type = text,
         .fallback = nullptr,
         .nullable = true,
         .doc = "a packing to read instead of generating one: rows x y z r in m (Yade's "
                "export.text); a line \"# box lower x y z upper x y z\" (m) puts the walls where "
                "they stood, else they go at the grains' bounding box, which unloads a packing "
                "made under stress"},
        {.pointer = "/sample/thickness_mm",
         .unit = "mm",
         .fallback = nullptr,
         .range = open(0, inf),
         .where = {{}, {"plane_strain"}},
         .nullable = true,
         .doc = "out-of-plane thickness of the disks' slab; null: 1.01 times the largest diameter",
         .elsewhere = "is for plane strain samples; 3D has depth_mm"},
        {.pointer = "/sample/porosity_tolerance",
         .fallback = 0.003,
         .range = above(0, 0.1),
         .doc = "a generated packing is ok only this close to the target porosity (what it reached "
                "is reported)"},
        {.pointer = "/sample/generation_friction_deg",
         .unit = "deg",
         .fallback = nullptr,
         .range = fromBelow(0, 90),
         .nullable = true,
         .doc = "interparticle friction while the packing is made; null: searched so that the "
                "packing meets the target porosity (0 gives the densest state; a number fixes it, "
                "and a packing it leaves outside the tolerance fails)"},
        {.pointer = "/sample/generation_stress_kPa",
         .unit = "kPa",
         .fallback = 1.0,
         .range = above(0, 1e5),
         .doc = "stress under which the packing relaxes"},

        {.pointer = "/numerics", .type = object, .doc = "how the DEM integrates"},
        {.pointer = "/numerics/contact_law",
         .type = choice,
         .fallback = "hertz_mindlin",
         .choices = contactLawNames(),
         .doc = "the contact law"},
        {.pointer = "/numerics/profile",
         .type = choice,
         .fallback = "yade",
         .choices = contactProfileNames(),
         .doc = "contact-law profile: the tangential spring, Coulomb slider, wall contact and "
                "damping conventions of a DEM code, so that the parameters carry over to it "
                "(default yade, the code the study used, and the only profile that meets Yade "
                "within 1 deg of peak and 10 % of E50 at phi_mu 60 deg on Yade's own procedure; "
                "graincal: total tangential displacement, limit on the elastic normal force, "
                "walls R* = r; yade: Yade 2023's Law2_ScGeom_MindlinPhys_Mindlin - incremental "
                "tangential force, limit on the total normal force, walls R* = r/2, no pull; "
                "liggghts: LIGGGHTS' hertz tangential_history - total displacement, limit on "
                "the total normal force, one restitution for both dashpots)"},
        {.pointer = "/numerics/clip_attractive_normal_force",
         .type = boolean,
         .fallback = false,
         .doc = "clip the damped normal force at zero (no attraction on separation)"},
        {.pointer = "/numerics/time_step_safety",
         .fallback = 0.5,
         .range = above(0, 1),
         .doc = "time step as a fraction of the critical (Rayleigh) one"},
        {.pointer = "/numerics/cundall_damping",
         .fallback = 0.0,
         .range = fromBelow(0, 1),
         .doc = "Cundall's local non-viscous damping (0: none, as the study)"},
        {.pointer = "/numerics/unbalanced_force_max",
         .fallback = 0.01,
         .range = open(0, 1),
         .doc = "equilibrium: unbalanced force ratio below this"},
        {.pointer = "/numerics/stress_tolerance",
         .fallback = 0.01,
         .range = open(0, 0.5),
         .doc = "equilibrium: wall stresses within this fraction of their goal"},
        {.pointer = "/numerics/max_steps_per_stage",
         .type = integer,
         .fallback = 3000000,
         .range = closed(1000, 1e9),
         .doc = "a stage that has not reached equilibrium after this many steps fails"},
        {.pointer = "/numerics/servo_inertial_number",
         .fallback = 0.01,
         .range = above(0, 0.1),
         .doc = "inertial number that limits how fast the stress servo moves the walls"},
        {.pointer = "/numerics/servo",
         .type = choice,
         .fallback = "graincal",
         .choices = std::vector<std::string>{"graincal", "yade"},
         .doc = "how a wall driven toward a stress moves (isotropic stage, lateral walls, "
                "oedometer): graincal: a smoothed PI step on the stiffness-predicted correction, "
                "its speed capped by servo_inertial_number; yade: Yade's "
                "TriaxialStressController (stressDamping 0.97: 3 % of the correction plus 0.8 of "
                "the last step's motion, at most 1 m/s), for a test made the Yade way"},
        {.pointer = "/numerics/threads",
         .type = integer,
         .fallback = 1,
         .range = closed(1, 256),
         .doc = "threads each DEM run of the test is split over; the results are bit for bit "
                "the same for any count. 1: the service's worker pool runs one run per core "
                "(--workers, by default the cores), so a run has one to itself; more pays for a "
                "single run on an otherwise idle machine, and an oversubscribed one slows to "
                "about one thread's speed. Not part of the spec's identity: a stored result "
                "made on any count answers a request on any other, and the canonical spec "
                "leaves it out, so runs queued in the service run on one thread each"},

        {.pointer = "/confining_kPa",
         .type = numberList,
         .unit = "kPa",
         .fallback = json::array({100.0}),
         .range = above(0, 1e6),
         .where = shearTests,
         .doc = "confining stresses sigma_3, one shear stage each"},
        {.pointer = "/axial_strain_max",
         .fallback = 0.25,
         .range = above(0, 0.6),
         .where = shearTests,
         .doc = "axial strain at which shearing stops"},
        {.pointer = "/strain_rate_per_s",
         .unit = "1/s",
         .fallback = nullptr,
         .range = above(0, 1e4),
         .where = shearTests,
         .nullable = true,
         .doc = "axial strain rate; null: from inertial_number_max (quasi-static)"},
        {.pointer = "/inertial_number_max",
         .fallback = 0.001,
         .range = above(0, 0.1),
         .where = shearTests,
         .doc =
             "inertial number I the shear rate is set from (a ceiling: see kinetic_elastic_max)"},
        {.pointer = "/peak_inertial_number",
         .fallback = 0.00025,
         .range = above(0, 0.1),
         .where = shearTests,
         .nullable = true,
         .doc = "inertial number the shear runs at until the peak has passed (its highest q has "
                "stood for 2 % axial strain, q 5 % below it; at most to 40 % of "
                "axial_strain_max), then eased up to inertial_number_max: rough grains' peak "
                "falls with the rate; at most inertial_number_max. null: the ceiling "
                "throughout; ignored with strain_rate_per_s"},
        {.pointer = "/kinetic_elastic_max",
         .fallback = nullptr,
         .range = above(0, 10),
         .where = shearTests,
         .nullable = true,
         .doc = "the shear's rate halves while the grains' kinetic energy apart from the "
                "homogeneous deformation exceeds this fraction of the contacts' elastic energy, "
                "and climbs back to its ceiling once they are calm; null: not watched (with "
                "stress_drop_max null too, the rate stays fixed)"},
        {.pointer = "/stress_drop_max",
         .fallback = nullptr,
         .range = above(0, 10),
         .where = shearTests,
         .nullable = true,
         .doc = "the rate also halves while q falls by more than this fraction of sigma_3 "
                "between two checks (half a rearrangement time d sqrt(rho/sigma_3) apart); "
                "null: not watched"},
        {.pointer = "/slowest_rate_fraction",
         .fallback = 0.0625,
         .range = above(0, 1),
         .where = shearTests,
         .doc = "the slowest the rate control goes, as a fraction of the ceiling"},
        {.pointer = "/gravity",
         .type = boolean,
         .fallback = true,
         .where = shearTests,
         .doc = "gravity on during the shear test"},
        {.pointer = "/record_every_strain",
         .fallback = 0.0025,
         .range = above(0, 0.6),
         .where = shearTests,
         .doc = "axial strain between records of the curve (at most axial_strain_max)"},
        {.pointer = "/unload_reload_at_peak_fraction",
         .fallback = 0.5,
         .range = fromBelow(0, 1),
         .where = shearTests,
         .doc = "top of an unload-reload loop (to half that q and back, for E_ur and nu_ur) as a "
                "fraction of the peak q, run on a copy of the isotropic state so the monotonic "
                "curve is unchanged; 0: no loop (saves about a fifth of the shear's time)"},

        {.pointer = "/stages_kPa",
         .type = numberList,
         .unit = "kPa",
         .fallback = studyStagesKPa(),
         .range = above(0, 1e7),
         .where = oedometer,
         .doc = "vertical stress stages"},
        {.pointer = "/unload_reload",
         .type = object,
         .fallback = nullptr,
         .where = oedometer,
         .nullable = true,
         .doc = "an unload-reload loop from one of the stages down and back; null: none"},
        {.pointer = "/unload_reload/from_kPa",
         .unit = "kPa",
         .range = above(0, 1e7),
         .where = oedometer,
         .required = true,
         .doc = "the stage the loop starts from (one of stages_kPa)"},
        {.pointer = "/unload_reload/to_kPa",
         .unit = "kPa",
         .range = above(0, 1e7),
         .where = oedometer,
         .required = true,
         .doc = "the stress the loop unloads to (below from_kPa)"},
    };
    return t;
}

}  // namespace

json withOneDensity(json spec) {
    if (!spec.is_object() || !spec.contains("sample") || !spec["sample"].is_object()) return spec;
    json& sample = spec["sample"];
    const bool porosity = sample.contains("porosity") && sample["porosity"].is_number();
    const bool dr = sample.contains("relative_density");
    if (porosity && dr && sample["relative_density"].is_number())
        throw SpecError("/sample/relative_density",
                        "and porosity are both given: ask for the density one way (a porosity "
                        "means something else at every sample size and grading; relative_density "
                        "does not)");
    if (porosity && !dr) sample["relative_density"] = nullptr;
    if (!porosity && dr && sample["relative_density"].is_null())
        throw SpecError("/sample/relative_density",
                        "is null and no porosity is given: give relative_density in [0, 1] or a "
                        "porosity");
    return spec;
}

const SpecTable& labSpecTable() {
    static const SpecTable table = makeLabSpecTable();
    return table;
}

SpecTable shearStudyTable(std::string name, std::string schemaName, std::string description) {
    SpecTable t;
    t.name = std::move(name);
    t.schemaName = std::move(schemaName);
    t.description = std::move(description);
    t.testPointer = "/test";
    t.modeLabels = studyModeLabels();
    t.variants = {{"biaxial", "plane_strain"}, {"triaxial", "3d"}};
    return t;
}

FieldRow shearStudyTestRow() {
    return {.pointer = "/test",
            .type = FieldType::choice,
            .fallback = "biaxial",
            .choices = std::vector<std::string>{"biaxial", "triaxial"},
            .doc = "the test every run is: biaxial (plane strain) or triaxial (3D)"};
}

namespace {

bool startsWith(std::string_view text, std::string_view prefix) {
    return text.substr(0, prefix.size()) == prefix;
}

}  // namespace

std::vector<FieldRow> shearTestRows() {
    const Variant planeStrain{"biaxial", "plane_strain"};
    const Variant threeD{"triaxial", "3d"};
    std::vector<FieldRow> rows;
    for (const FieldRow& row : labSpecTable().rows) {
        const bool shearTest = row.where.covers(planeStrain) || row.where.covers(threeD);
        const bool embedded =
            startsWith(row.pointer, "/walls") || startsWith(row.pointer, "/numerics");
        if (shearTest && !embedded && row.pointer != "/test") rows.push_back(row);
    }
    return rows;
}

FieldRow labPart(const std::string& pointer, const std::string& doc) {
    return {.pointer = pointer,
            .type = FieldType::embedded,
            .doc = doc,
            .reference = PerVariant<std::string>("LabSpec." + pointer.substr(1))};
}

}  // namespace graincal::contract::detail
