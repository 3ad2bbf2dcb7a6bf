// The calibration request's fields, one row each: what a calibration targets, how closely, over
// which particle parameters, with what budget, and the test and sample every run uses (those
// are the lab spec's, declared by its table and referred to here). Units are the API's.
//
// The defaults are the service's: the definitions scatter least between packings
// (graincal bench --scatter, README): nu_ur far less than the initial nu, the fitted peak no
// more than the measured one.

#include "graincal/contract/calibration_request_table.hpp"

#include "graincal/contract/lab_spec_table.hpp"

#include <limits>

namespace graincal::contract::detail {

namespace {

using nlohmann::json;
using enum FieldType;

const Range kFrictionAngle = fromBelow(0, 90);
const Range kPoissonRatio = open(-1, 0.5);

/// A lab spec part every run of the calibration uses, as that table declares it per mode.
FieldRow labPart(const std::string& pointer, PerVariant<std::string> reference,
                 const std::string& doc) {
    return {.pointer = pointer, .type = embedded, .doc = doc, .reference = std::move(reference)};
}

/// A grain property the calibration does not vary: the lab spec's row, default and range.
FieldRow grainProperty(const std::string& pointer) {
    FieldRow row = labSpecTable().row(pointer);
    row.doc += " (not varied)";
    return row;
}

/// A property the soil's tests measured, in `range`; null, the default, when it is not a target.
FieldRow target(const std::string& pointer, const std::string& unit, const Range& range,
                const std::string& doc, PerVariant<json> example = {}) {
    return {.pointer = pointer,
            .unit = unit,
            .fallback = nullptr,
            .range = range,
            .nullable = true,
            .doc = doc,
            .example = std::move(example)};
}

/// What a target's value means: one of `definitions`, `fallback` when left out.
FieldRow definition(const std::string& pointer, const std::string& fallback,
                    std::vector<std::string> definitions, const std::string& doc) {
    return {.pointer = pointer,
            .type = choice,
            .fallback = fallback,
            .choices = std::move(definitions),
            .doc = doc};
}

/// A target's weight in the search: 1 unless told otherwise.
FieldRow weight(const std::string& pointer, const std::string& doc) {
    return {.pointer = pointer, .fallback = 1.0, .range = closed(0, 1e3), .doc = doc};
}

SpecTable makeCalibrationRequestTable() {
    SpecTable t = shearStudyTable(
        "calibration request", "CalibrationRequest",
        "Target soil properties, the test and sample every run uses (as in a lab spec), the "
        "bounds of the particle parameters searched and the budget. At least one target. Units: "
        "degrees, MPa, kPa. The server canonicalises it (defaults filled in) and stores that.");
    t.crossChecks = {
        "targets: at least one of friction_deg, residual_friction_deg, E_MPa, poisson, psi_deg, "
        "m",
        "targets.residual_friction_deg: not with friction_deg under friction_definition "
        "residual (that is already the residual friction)",
        "weights: at least one given target weighs more than 0",
        "targets.m: needs E_MPa under E_definition E50 (E50^ref at reference_confining_kPa)",
        "targets.second_confining_kPa: differs from reference_confining_kPa by at least 10 %",
        "targets.oedometer_stages_kPa (with E_oed_MPa): at least five, increasing, with "
        "reference_confining_kPa between the geometric means of the first two and of the last "
        "two (E_oed^ref is read between stages)",
        "sample, numerics, walls: as a lab spec's (LabSpec) of the test's mode",
    };
    using Test = PerVariant<std::string>;
    const Test sample({{Where{{"biaxial"}, {}}, "LabSpec.sample.plane_strain"},
                       {Where{{"triaxial"}, {}}, "LabSpec.sample.3d"}});
    t.rows = {
        shearStudyTestRow(),

        {.pointer = "/targets",
         .type = object,
         .required = true,
         .doc = "what the laboratory measured on the soil"},
        target("/targets/friction_deg", "deg", kFrictionAngle,
               "peak friction angle, under friction_definition; null: not a target", 32.0),
        definition("/targets/friction_definition", "fitted_peak",
                   {"measured_peak", "fitted_peak", "residual"},
                   "what friction_deg is: the largest sigma1/sigma3 of the measured curve (lightly "
                   "smoothed, sigma3 on the walls), the peak of the fitted deviator model, or the "
                   "residual (fitted curve at the largest strain; then residual_friction_deg is "
                   "not given). The default has no more scatter between packings than the "
                   "measured peak (graincal bench --scatter)"),
        target("/targets/residual_friction_deg", "deg", kFrictionAngle,
               "residual friction angle (fitted curve at the largest strain); null: not a "
               "target"),
        target("/targets/E_MPa", "MPa", above(0, 1e6),
               "the soil's Young's modulus under E_definition; null: not a target", 20.0),
        definition("/targets/E_definition", "E50", {"E50", "initial", "E_ur"},
                   "secant at half the peak, tangent at the origin, or the unload-reload loop's "
                   "(PLAXIS's E_ur); the soil's E, plane strain converted with the nu of the same "
                   "definition"),
        target("/targets/poisson", "", kPoissonRatio,
               "the soil's Poisson's ratio under poisson_definition; null: not a target", 0.3),
        definition("/targets/poisson_definition", "secant50",
                   {"initial", "secant50", "unload_reload"},
                   "initial slope of the volumetric curve, its secant at the strain of half the "
                   "peak, or the unload-reload loop's (nu_ur, from the first half of its "
                   "unloading branch, where the grains do not yet slide back); the soil's nu, "
                   "plane strain converted. The default is measured on the most packings with the "
                   "least scatter between them (graincal bench --scatter: nu_ur scatters as "
                   "little on dense samples, but is null on rough stiff grains)"),
        target("/targets/psi_deg", "deg", fromBelow(0, 45),
               "the dilatancy angle psi at the peak dilatancy rate of the volumetric curve "
               "(sin psi = -dev/(2 de1 - dev), compression positive, in both modes; 0 when the "
               "sample does not dilate), each run's own at reference_confining_kPa; null: not a "
               "target. Dense sands reach about 20 (Bolton: (phi_peak - phi_cv)/0.8); smooth "
               "discs at D_r 0.9 about 15 at phi_mu 30 (the soil report)"),
        {.pointer = "/targets/reference_confining_kPa",
         .unit = "kPa",
         .fallback = 100.0,
         .range = above(0, 1e5),
         .doc = "every calibration run is sheared at this confining stress (p_ref of E50^ref "
                "with a target m)"},
        target("/targets/m", "", above(0, 1),
               "Hardening Soil's stress exponent m of E50 = E50^ref (sigma3/p_ref)^m "
               "(cohesionless, c = 0), E50^ref being E_MPa (E_definition E50) at "
               "reference_confining_kPa; each run at the reference stress gets a twin on the same "
               "packing at second_confining_kPa, and m is their paired ratio ln(E50(sigma2)/"
               "E50(p_ref))/ln(sigma2/p_ref); null: not a target. Hertz contacts give about 1/3 "
               "where they stay elastic, sands 0.4-0.6"),
        {.pointer = "/targets/second_confining_kPa",
         .unit = "kPa",
         .fallback = nullptr,
         .range = above(0, 1e5),
         .nullable = true,
         .doc = "sigma2, the second confining stress of an m target (every run at the reference "
                "stress is also sheared here); null: 4 x reference_confining_kPa (the paired m "
                "scatters as 1/ln(sigma2/p_ref): half of what 2 x gives, for the same runs); "
                "unused without m"},
        target("/targets/E_oed_MPa", "MPa", above(0, 1e7),
               "Hardening Soil's E_oed^ref: the oedometer's tangent modulus at sigma1 = "
               "reference_confining_kPa (p_ref) on primary loading, as the soil report reads it; "
               "every run at the reference stress gets an oedometer twin on the same packing (the "
               "same seed and particle parameters, in the same batch, counted in max_runs), so "
               "oedometer runs are cached per packing like the shear runs and shared with soil "
               "reports; null: not a target. On the DEM's dense sand about 0.9 x E50^ref"),
        {.pointer = "/targets/oedometer_stages_kPa",
         .type = numberList,
         .unit = "kPa",
         .fallback = nullptr,
         .range = above(0, 1e6),
         .nullable = true,
         .doc = "the oedometer's loading stages of an E_oed_MPa target; null: the soil report's "
                "default stages (1, 2, 4, ..., 512 kPa) scaled by reference_confining_kPa / "
                "100 kPa, so that at 100 kPa a soil report's oedometer runs are the "
                "calibration's; unused without E_oed_MPa"},
        {.pointer = "/tolerances",
         .type = object,
         .doc = "how close a verified mean must come to its target"},
        {.pointer = "/tolerances/friction_deg",
         .unit = "deg",
         .fallback = 1.0,
         .range = above(0, 90),
         .doc = "absolute, for friction_deg and residual_friction_deg"},
        {.pointer = "/tolerances/E_relative",
         .fallback = 0.10,
         .range = above(0, 1),
         .doc = "relative, for E_MPa (0.1 is +-10 %)"},
        {.pointer = "/tolerances/poisson",
         .fallback = 0.05,
         .range = above(0, 1),
         .doc = "absolute, for poisson"},
        {.pointer = "/tolerances/psi_deg",
         .unit = "deg",
         .fallback = 2.0,
         .range = above(0, 45),
         .doc = "absolute, for psi_deg: psi is read from the slope of a volumetric curve, and "
                "two tests on one sand commonly differ by a degree or two; study-sized DEM "
                "packings scatter by about 1 deg (SD), so a 3-packing mean (SE about 0.5) settles "
                "2 deg"},
        {.pointer = "/tolerances/m",
         .fallback = 0.05,
         .range = above(0, 1),
         .doc = "absolute, for m"},
        {.pointer = "/tolerances/E_oed_relative",
         .fallback = 0.10,
         .range = above(0, 1),
         .doc = "relative, for E_oed_MPa: as E_relative, since the DEM's dense sand scattered "
                "alike in both (4.3 % per packing in E_oed^ref, 4.7 % in E50^ref at the study "
                "size), so 10 % is about two packings' SD and a 3-packing mean settles within "
                "it"},

        {.pointer = "/weights",
         .type = object,
         .doc = "each target's weight in the search; 0 monitors a target without searching for "
                "it"},
        weight("/weights/friction", "weight of friction_deg and residual_friction_deg"),
        weight("/weights/E", "weight of E_MPa"),
        weight("/weights/poisson", "weight of poisson"),
        weight("/weights/psi", "weight of psi_deg"),
        weight("/weights/m", "weight of m"),
        weight("/weights/E_oed", "weight of E_oed_MPa"),

        {.pointer = "/bounds",
         .type = object,
         .doc = "[lower, upper] of each particle parameter searched; equal bounds fix it"},
        {.pointer = "/bounds/friction_deg",
         .type = numberPair,
         .unit = "deg",
         .fallback = json::array({0.0, 89.0}),
         .range = kFrictionAngle,
         .doc = "interparticle friction phi_mu; the default's 89 is as rough as grains get"},
        {.pointer = "/bounds/E_MPa",
         .type = numberPair,
         .unit = "MPa",
         .fallback = json::array({10.0, 100000.0}),
         .range = above(0, 1e7),
         .doc = "particle Young's modulus E_p, searched in log space"},
        {.pointer = "/bounds/poisson",
         .type = numberPair,
         .fallback = json::array({0.25, 0.25}),
         .range = kPoissonRatio,
         .doc = "particle Poisson's ratio nu_p"},
        {.pointer = "/bounds/rolling_resistance",
         .type = numberPair,
         .fallback = json::array({0.0, 0.0}),
         .range = closed(0, 1),
         .doc = "rolling resistance mu_r; smooth discs at D_r 0.9 peak at about 30 deg in plane "
                "strain however rough (graincal bench --scatter; the study's denser samples "
                "reached more): above that, open it",
         .example = json::array({0.0, 0.3})},

        {.pointer = "/budget", .type = object, .doc = "what the calibration may spend"},
        {.pointer = "/budget/max_runs",
         .type = integer,
         .fallback = 60,
         .range = closed(1, 10000),
         .doc = "new DEM runs at most (answers from the store are free)"},
        {.pointer = "/budget/max_minutes",
         .unit = "min",
         .fallback = 15.0,
         .range = above(0, 1440),
         .doc = "wall time at most"},
        {.pointer = "/budget/replicates",
         .type = integer,
         .fallback = 3,
         .range = closed(1, 10),
         .doc = "DEM runs (packings) at the answer before it may be converged"},
        {.pointer = "/budget/low_fidelity",
         .type = choice,
         .fallback = "off",
         .choices = std::vector<std::string>{"auto", "off"},
         .doc =
             "auto: the calibration may also run a small sample (half the width and height, "
             "the same density; about a quarter of the grains and cost) where a run teaches "
             "more per second, in one model with the study size's (an autoregressive "
             "co-kriging); the verdict still rests on study-sized runs; off: study size only. "
             "Offered for a sample set by relative_density (or a generation friction), not a "
             "porosity or a packing file; max_runs counts the small runs too. Off by default: on "
             "the README's example it cost more (23 runs, 19.2 study-sized runs' worth, 509 s, "
             "E_p interval x4.8) than the study size alone (13 runs, 404 s, x2.2)"},

        {.pointer = "/axial_strain_max",
         .fallback = nullptr,
         .range = above(0, 0.6),
         .nullable = true,
         .doc = "axial strain at which each run stops shearing; null: 0.10, or 0.25 with a "
                "residual_friction_deg target"},
        labPart("/sample", sample, "the sample every run uses, as a lab spec's"),
        labPart("/numerics", Test("LabSpec.numerics"), "how the DEM integrates, as a lab spec's"),
        labPart("/walls", Test("LabSpec.walls"), "the walls, as a lab spec's"),
        {.pointer = "/material",
         .type = object,
         .doc = "the grains' properties the calibration does not vary (the others are searched)"},
        grainProperty("/material/density_kg_m3"),
        grainProperty("/material/restitution_normal"),
        grainProperty("/material/restitution_tangential"),
    };
    return t;
}

}  // namespace

const SpecTable& calibrationRequestTable() {
    static const SpecTable table = makeCalibrationRequestTable();
    return table;
}

}  // namespace graincal::contract::detail
