// The results a run writes, declared once (result_table.hpp): the keys of lab/src/report.cpp's
// shear stage, shear result and oedometer result, with their schemas, listings and the check a
// test holds the report to.

#include "graincal/contract/result_table.hpp"

#include "graincal/contract/curve_columns.hpp"
#include "graincal/contract/result_fields.hpp"

#include <algorithm>
#include <stdexcept>

namespace graincal::contract::detail {

namespace {

using nlohmann::json;
using namespace graincal::contract::result;
using T = ResultType;

std::string at(const std::string& prefix, const char* key) {
    return prefix + "/" + key;
}

/// The rows of a fit's or an envelope's quality object at `prefix`.
void addQuality(std::vector<ResultRow>& rows, const std::string& prefix) {
    rows.push_back({prefix, T::object, "", false, "", "how well the fit went"});
    rows.push_back({prefix + "/ok", T::boolean, "", false, "", "whether the fit is usable"});
    rows.push_back({prefix + "/r2", T::number, "", true, "", "its R²; null when not finite"});
    rows.push_back({prefix + "/points", T::integer, "", false, "", "the points it was fitted to"});
    rows.push_back({prefix + "/message", T::string, "", false, "the fit says something",
                    "what went wrong, or what to know"});
}

/// The rows of a curve object at `prefix`: one array per column, from the curve's CSV columns.
void addCurve(std::vector<ResultRow>& rows, const std::string& prefix, const std::string& doc,
              const std::vector<std::string>& only = {}) {
    rows.push_back({prefix, T::object, "", false, "", doc});
    for (const auto& column : shearCurveColumns()) {
        if (!only.empty() && std::find(only.begin(), only.end(), column.name) == only.end())
            continue;
        rows.push_back({prefix + "/" + column.name, T::array, column.unit, false, "", column.doc});
    }
}

/// A key among several of one object, written under the same condition: its key, unit, whether
/// it may be null, what it is, its type.
struct Parameter {
    const char* key;
    const char* unit;
    bool nullable;
    const char* doc;
    ResultType type = ResultType::number;
};

/// The rows of `parameters` under `prefix`, each written when `when` says.
void addUnder(std::vector<ResultRow>& rows, const std::string& prefix, const std::string& when,
              const std::vector<Parameter>& parameters) {
    for (const auto& p : parameters)
        rows.push_back({prefix + "/" + p.key, p.type, p.unit, p.nullable, when, p.doc});
}

/// The rows of a fitted model at `prefix`: which model (the first of `models` keeps the pulse),
/// its equation, the symbols of the equation (a key ending in _kPa is in kPa), what else it
/// gives, its R² and quality.
void addFit(std::vector<ResultRow>& rows, const std::string& prefix, const std::string& equation,
            const std::vector<std::string>& models, const std::vector<std::string>& symbols,
            const std::vector<Parameter>& more) {
    rows.push_back({prefix, T::object, "", false, "", equation});
    rows.push_back({prefix + "/model", T::string, "", false, "",
                    models.front() + ": the pulse is kept; " + models.back() + ": it is not",
                    T::number, models});
    rows.push_back({prefix + "/equation", T::string, "", false, "", "the model"});
    for (const auto& symbol : symbols) {
        const bool kPa = symbol.ends_with("_kPa");
        rows.push_back({prefix + "/" + symbol, T::number, kPa ? "kPa" : "", false, "",
                        "the equation's " + (kPa ? symbol.substr(0, symbol.size() - 4) : symbol)});
    }
    addUnder(rows, prefix, "", more);
    rows.push_back({prefix + "/r2", T::number, "", true, "", "R²; null when not finite"});
    addQuality(rows, prefix + "/quality");
}

/// The rows of a point read from the curve (a peak, the residual) at `/key`: q, the strain,
/// `more`, the friction angle mobilised there and how it was read; null when there is none.
void addPoint(std::vector<ResultRow>& rows, const char* key, const std::string& doc,
              const std::vector<Parameter>& more) {
    const std::string prefix = at("", key);
    rows.push_back({prefix, T::object, "", true, "", doc});
    addUnder(rows, prefix, "",
             {{"q_kPa", "kPa", false, "q there"}, {"axial_strain", "", false, "the strain there"}});
    addUnder(rows, prefix, "", more);
    rows.push_back({at(prefix, kFrictionAngleDeg), T::number, "deg", false, "",
                    "the friction angle mobilised there"});
    rows.push_back({prefix + "/from", T::string, "", false, "", "how it was read"});
}

const char* const kFitted = "the curve has 6 points or more and a positive last strain (fitted)";
const char* const kFittedPeak = "the deviator fit is usable and has a positive peak";
const char* const kLoop = "the spec asks for an unload-reload loop";
const char* const kLoopDone = "the unload-reload loop was completed";

std::vector<ResultRow> shearStageRows() {
    std::vector<ResultRow> r;
    r.push_back(
        {at("", kConfiningKPa), T::number, "kPa", false, "", "the stage's confining stress"});
    r.push_back({at("", kStatus),
                 T::string,
                 "",
                 false,
                 "",
                 "whether the stage was sheared",
                 T::number,
                 {"ok", "failed"}});
    r.push_back({at("", kReason), T::string, "", false, "", "why it failed; empty when ok"});
    r.push_back({"/strain_rate_per_s", T::number, "1/s", false, "",
                 "the axial rate's ceiling (from inertial_number_max unless strain_rate_per_s "
                 "was given)"});
    r.push_back({"/min_strain_rate_per_s", T::number, "1/s", false, "",
                 "the lowest ceiling the rate control set (equal to strain_rate_per_s when it "
                 "never slowed)"});
    r.push_back({"/rate_slowdowns", T::integer, "", false, "",
                 "how many times the rate control halved the rate"});
    r.push_back({"/peak_rate", T::object, "", true, "",
                 "the slow part to the peak, from the start; null when it is off"});
    r.push_back({"/peak_rate/strain_rate_per_s", T::number, "1/s", false, "", "its rate"});
    r.push_back({"/peak_rate/to_axial_strain", T::number, "", true, "",
                 "where it began to ease back up; null: it lasted to the end"});
    r.push_back({"/peak_rate/ended_because",
                 T::string,
                 "",
                 true,
                 "",
                 "why it ended; null while it had not",
                 T::number,
                 {"peak_passed", "slow_strain_limit"}});
    r.push_back({"/max_inertial_number", T::number, "", false, "",
                 "the largest inertial number of the shearing"});
    r.push_back({"/max_kinetic_elastic_ratio", T::number, "", false, "",
                 "the largest kinetic over elastic energy of the shearing"});
    r.push_back({at("", kIsotropic), T::object, "", false, "",
                 "the sample after isotropic compression to the confining stress"});
    r.push_back({at("/isotropic", kPorosity), T::number, "", false, "", "its porosity"});
    r.push_back(
        {"/isotropic/coordination_number", T::number, "", false, "", "its contacts per grain"});
    r.push_back({"/isotropic/steps", T::integer, "", false, "", "DEM steps of the compression"});
    r.push_back({"/shear_steps", T::integer, "", false, "", "DEM steps of the shearing"});
    r.push_back({"/time_step_s", T::number, "s", false, "", "the DEM time step"});
    addCurve(r, "/curve",
             "the records, one entry per record in each array (the columns of the curve's CSV), "
             "compression positive");
    addPoint(r, kMeasuredPeak,
             "the largest sigma1/sigma3 of the records, each the mean of those within +-0.25 % "
             "axial strain, sigma3 as the walls measure it; null when none",
             {{"stress_ratio", "", false, "sigma1/sigma3 there"}});
    r.push_back({at("", kDefinitions), T::object, "", false, "",
                 "each quantity under each definition a calibration target can name, the soil's "
                 "values (plane strain converted, E with the nu of its own definition); null: "
                 "not measured"});
    const std::string friction = at("/definitions", kFrictionDeg);
    r.push_back({friction, T::object, "", false, "", "the friction angle"});
    r.push_back({at(friction, kMeasuredPeak), T::number, "deg", true, "",
                 "at the measured peak (measured_peak)"});
    r.push_back({friction + "/fitted_peak", T::number, "deg", true, "",
                 "at the fitted deviator curve's peak (peak)"});
    r.push_back({at(friction, kResidual), T::number, "deg", true, "",
                 "of the fitted curve at the largest strain (residual)"});
    const std::string poisson = at("/definitions", kPoisson);
    r.push_back({poisson, T::object, "", false, "", "Poisson's ratio"});
    r.push_back({poisson + "/initial", T::number, "", true, "", "tangent at the origin"});
    r.push_back({at(poisson, kSecant50), T::number, "", true, "",
                 "volumetric secant at the strain of half the fitted peak"});
    r.push_back({at(poisson, kUnloadReload), T::number, "", true, "", "of the unload-reload loop"});
    const std::string modulus = at("/definitions", kModulusMPa);
    r.push_back({modulus, T::object, "", false, "", "Young's modulus"});
    r.push_back({modulus + "/initial", T::number, "MPa", true, "", "tangent at the origin"});
    r.push_back({at(modulus, kE50), T::number, "MPa", true, "",
                 "secant of the records at half the fitted peak"});
    r.push_back({at(modulus, kEur), T::number, "MPa", true, "", "of the unload-reload loop"});
    r.push_back({"/definitions/note", T::string, "", false, "", "the definitions in words"});
    r.push_back({at("", kUnloadReload), T::object, "", false, kLoop,
                 "the unload-reload loop, sheared again from a copy of the isotropic state"});
    r.push_back({"/unload_reload/status",
                 T::string,
                 "",
                 false,
                 "",
                 "whether the loop was completed",
                 T::number,
                 {"ok", "failed"}});
    r.push_back({"/unload_reload/reason", T::string, "", false, "", "why not; empty when ok"});
    r.push_back({"/unload_reload/peak_fraction", T::number, "", false, "",
                 "the fraction of the monotonic curve's largest q it turned at"});
    r.push_back({"/unload_reload/peak_q_kPa", T::number, "kPa", false, "",
                 "the monotonic curve's largest q"});
    r.push_back({"/unload_reload/steps", T::integer, "", false, "", "DEM steps of the loop"});
    addCurve(r, "/unload_reload/curve", "the loop's records, one entry per record",
             {"axial_strain", "lateral_strain", "volumetric_strain", "q_kPa"});
    r.push_back({"/unload_reload/bottom_index", T::integer, "", false, "",
                 "the record at the loop's bottom (B)"});
    r.push_back({"/unload_reload/reason_code",
                 T::string,
                 "",
                 false,
                 "the loop gives no E_ur",
                 "why there is none",
                 T::number,
                 {"loop_not_completed", "loop_not_reversed", "loop_not_recoverable",
                  "loop_not_isotropic"}});
    addUnder(r, "/unload_reload", kLoopDone,
             {{"top_q_kPa", "kPa", false, "q at the loop's top"},
              {"bottom_q_kPa", "kPa", false, "q at the loop's bottom"},
              {"loading_slope_MPa", "MPa", true,
               "dq/de1 over the first halves of the unloading and reloading branches (a line per "
               "branch, the slope shared)"},
              {"volumetric_slope", "", true, "dev/de1 over the same points"},
              {"elastic_points", "", false, "the points the slopes are fitted to", T::integer},
              {"stiffness_mismatch", "", true,
               "|unloading - reloading| dq/de1 over their mean; above 0.3 the loop is not "
               "recoverable"}});
    for (const char* branch : {"unloading", "reloading"}) {
        const std::string at = std::string("/unload_reload/") + branch;
        r.push_back({at, T::object, "", false, kLoopDone,
                     std::string("the ") + branch +
                         " branch's first half, from where the axial strain reverses"});
        addUnder(r, at, "",
                 {{"start_index", "", false, "the record where the strain reverses", T::integer},
                  {"points", "", false, "the records of its first half", T::integer},
                  {"slope_MPa", "MPa", true, "its own dq/de1"},
                  {"volumetric_slope", "", true, "its own dev/de1"}});
    }
    addUnder(r, "/unload_reload", kLoopDone,
             {{"chord_slope_MPa", "MPa", true, "the old chord's dq/de1 (B to the mean of A and C)"},
              {"chord_volumetric_slope", "", true, "the old chord's dev/de1"},
              {"E_ur_MPa", "MPa", true,
               "the soil's unload-reload modulus; null when the loop is not elastic"},
              {"poisson_ratio", "", true,
               "the soil's unload-reload Poisson's ratio; null when the loop is not elastic"}});
    r.push_back({"/unload_reload/message", T::string, "", false,
                 "the loop was completed and is not elastic", "why not"});
    addPoint(r, kPeak, "the fitted deviator curve's peak; null when the fit gives none", {});
    addPoint(r, kResidual,
             "the fitted curve at the largest strain; null when the fit gives no peak",
             {{"asymptote_q_kPa", "kPa", false, "the fitted curve's asymptote"}});
    r.push_back({at("", kElasticity), T::object, "", true, "",
                 "the soil's E and nu from the initial slopes; null when they are not usable"});
    r.push_back({at("/elasticity", kYoungModulusMPa), T::number, "MPa", true, "",
                 "the soil's initial tangent E"});
    r.push_back({at("/elasticity", kYoungModulus50MPa), T::number, "MPa", true, "",
                 "the soil's secant E at half the fitted peak"});
    r.push_back(
        {at("/elasticity", kPoissonRatio), T::number, "", true, "", "the soil's initial nu"});
    r.push_back({"/elasticity/plane_strain_modulus_MPa",
                 T::number,
                 "MPa",
                 false,
                 "",
                 "dq/de1 at the origin, E/(1 - nu^2)",
                 T::number,
                 {},
                 "",
                 "plane_strain"});
    r.push_back({"/elasticity/oedometric_modulus_MPa",
                 T::number,
                 "MPa",
                 true,
                 "",
                 "the soil's oedometric modulus from E and nu",
                 T::number,
                 {},
                 "",
                 "plane_strain"});
    r.push_back({"/elasticity/ok",
                 T::boolean,
                 "",
                 false,
                 "",
                 "whether the slopes admit an isotropic elastic solid",
                 T::number,
                 {},
                 "",
                 "plane_strain"});
    r.push_back({"/elasticity/message",
                 T::string,
                 "",
                 false,
                 "the slopes admit no isotropic elastic solid",
                 "why not",
                 T::number,
                 {},
                 "",
                 "plane_strain"});
    r.push_back({"/elasticity/note", T::string, "", false, "", "how they were read"});
    r.push_back({at("", kInitialModulusMPa), T::number, "MPa", true, "",
                 "tangent dq/de1 at the origin, fitted over the points up to 30 % of the peak "
                 "(plane strain: E/(1 - nu^2))"});
    r.push_back(
        {at("", kSecantModulus50MPa), T::number, "MPa", true, "",
         "secant q/e1 of the records at half the fitted peak (plane strain: E/(1 - nu^2))"});
    r.push_back({at("", kPoissonRatio), T::number, "", true, "",
                 "the soil's initial nu, from the volumetric curve's tangent at the origin"});
    r.push_back({"/interpretation_note", T::string, "", false,
                 "the curve has fewer than 6 points or a last strain <= 0 (not fitted)",
                 "why nothing was fitted"});
    r.push_back({"/fits", T::object, "", false, kFitted, "the fitted models"});
    addFit(r, "/fits/deviator", "q = e / (1/E_h + e/sigma_res) + c e exp(-(e/b)^a)",
           {"softening", "hyperbola"}, {"E_h_kPa", "sigma_res_kPa", "c_kPa", "a", "b"},
           {{"initial_tangent_modulus_MPa", "MPa", false, "the model's tangent at the origin"}});
    addFit(r, "/fits/volumetric", "ev = e / (1/s + e/ev_res) + h e exp(-(e/g)^f)",
           {"transient", "hyperbola"}, {"s", "ev_res", "h", "g", "f"},
           {{"initial_slope", "", false, "the model's slope at the origin"},
            {"poisson_ratio", "", true, "nu from the model's own features"}});
    r.push_back({"/initial_slopes", T::object, "", false, kFitted,
                 "the tangents at the origin E_initial_MPa and poisson_ratio come from"});
    r.push_back({"/initial_slopes/axial_strain_up_to", T::number, "", false, "",
                 "the strain of 30 % of the peak, up to which they are fitted"});
    r.push_back({"/initial_slopes/points", T::integer, "", false, "", "the points fitted"});
    r.push_back({"/initial_slopes/r2_q", T::number, "", true, "", "R² of q"});
    r.push_back(
        {"/initial_slopes/r2_volumetric", T::number, "", true, "", "R² of the volumetric strain"});
    r.push_back(
        {"/initial_slopes/volumetric_slope", T::number, "", false, "", "dev/de1 at the origin"});
    r.push_back({"/initial_slopes/note", T::string, "", false, "", "how they were read"});
    r.push_back({"/dilates", T::boolean, "", false, kFitted,
                 "whether the volumetric fit is usable and the sample dilates"});
    r.push_back({"/dilatancy_angle_deg", T::number, "deg", true, kFitted,
                 "the dilatancy angle (0 when it does not dilate); null when the volumetric fit "
                 "is not usable"});
    r.push_back({at("", kSecant50), T::object, "", false, kFittedPeak,
                 "the volumetric secant at the strain of half the fitted peak, where E50 is read"});
    r.push_back({"/secant50/axial_strain", T::number, "", true, "",
                 "that strain, where the records first reach half the fitted peak (interpolated); "
                 "null when they never do"});
    r.push_back({"/secant50/modulus_MPa", T::number, "MPa", true, "",
                 "the records' secant there, E50_MPa (plane strain: E/(1 - nu^2))"});
    r.push_back({"/secant50/fitted_curve_axial_strain", T::number, "", false, "",
                 "the strain where the fitted curve reaches half its peak (E50's before "
                 "interpretation 8)"});
    r.push_back({"/secant50/fitted_curve_modulus_MPa", T::number, "MPa", false, "",
                 "the fitted curve's secant there"});
    r.push_back({"/secant50/volumetric_slope", T::number, "", true, "", "ev/e1 there"});
    r.push_back(
        {"/secant50/poisson_ratio", T::number, "", true, "", "its nu; null outside (-1, 0.5)"});
    r.push_back({"/secant50/reason_code",
                 T::string,
                 "",
                 false,
                 "poisson_ratio is null",
                 "why nu50 and E50 are null",
                 T::number,
                 {"secant50_not_reached", "secant50_not_isotropic"}});
    r.push_back({"/secant50/message", T::string, "", false, "poisson_ratio is null",
                 "why, with the slope and the nu it gives"});
    return r;
}

/// The rows of a Janbu law's object at `prefix`.
void addJanbu(std::vector<ResultRow>& rows, const std::string& prefix, bool nullable,
              const std::string& when, const std::string& doc) {
    rows.push_back({prefix, T::object, "", nullable, when, doc});
    rows.push_back({prefix + "/K", T::number, "", true, "", "the modulus number K"});
    rows.push_back({prefix + "/n", T::number, "", true, "", "the stress exponent n"});
    rows.push_back({prefix + "/r2", T::number, "", true, "", "R² of the fit"});
    rows.push_back({prefix + "/p_a_kPa", T::number, "kPa", false, "", "the reference pressure"});
    rows.push_back({prefix + "/law", T::string, "", false, "", "the law"});
}

std::vector<ResultRow> shearResultRows() {
    std::vector<ResultRow> r;
    r.push_back({at("", kStages),
                 T::array,
                 "",
                 false,
                 "",
                 "one per confining stress, in order",
                 T::object,
                 {},
                 "ShearStage"});
    r.push_back({"/envelope", T::object, "", false, "",
                 "Mohr-Coulomb envelopes through the fitted stages"});
    for (const char* which : {"peak", "residual"}) {
        const std::string p = std::string("/envelope/") + which;
        r.push_back({p, T::object, "", true, "",
                     std::string("through the stages' ") + which + "s; null when none was fitted"});
        r.push_back({at(p, kFrictionAngleDeg), T::number, "deg", true, "", "friction angle"});
        r.push_back({p + "/cohesion_kPa", T::number, "kPa", true, "", "cohesion"});
        r.push_back({p + "/r2", T::number, "", true, "", "R² of the fit"});
        r.push_back({p + "/tests", T::integer, "", false, "", "the stages it goes through"});
        r.push_back({p + "/from_single_test", T::boolean, "", false, "",
                     "only one stage: its mobilised friction, c = 0 by assumption"});
        r.push_back({p + "/cohesion_assumed_zero", T::boolean, "", false, "",
                     "c = 0 was imposed, not measured"});
        addQuality(r, p + "/quality");
    }
    addJanbu(r, "/janbu", true, "",
             "E_initial / p_a = K (sigma_c / p_a)^n over the fitted stages; null with fewer "
             "than two");
    return r;
}

std::vector<ResultRow> oedometerResultRows() {
    std::vector<ResultRow> r;
    r.push_back(
        {at("", kStages), T::array, "", false, "", "one per load stage, in order", T::object});
    for (const auto& column : oedometerCurveColumns())
        r.push_back({"/stages/[]/" + column.name, column.count ? T::integer : T::number,
                     column.unit, false, "", column.doc});
    r.push_back({"/stages/[]/unloading", T::boolean, "", false, "",
                 "whether the stage is on an unloading branch"});
    r.push_back({"/stages/[]/soft_grains", T::boolean, "", false, "",
                 "flagged: the void ratio is <= 0 or the mean overlap beyond 1 % of the radius"});
    r.push_back({"/soft_grain_warnings", T::array, "", false, "", "one message per flagged stage",
                 T::string});
    r.push_back({at("", kKappa), T::number, "", true, "",
                 "recompression index, per log10 of stress, from the void ratio while positive"});
    r.push_back({at("", kLambda), T::number, "", true, "", "virgin compression index, likewise"});
    r.push_back({at("", kPreconsolidationKPa), T::number, "kPa", true, "",
                 "preconsolidation stress from the void ratio (Pacheco Silva)"});
    r.push_back({at("", kPreconsolidationFromStrainKPa), T::number, "kPa", true, "",
                 "preconsolidation stress from the vertical strain"});
    const char* const interpreted = "the loading stages are 5 or more, their stress increasing";
    r.push_back({"/interpretation_note", T::string, "", false,
                 "the loading stages are fewer than 5 or their stress not increasing",
                 "why nothing was read"});
    r.push_back({"/kappa_strain", T::number, "", true, interpreted,
                 "recompression index from the vertical strain (reliable with soft grains)"});
    r.push_back({"/lambda_strain", T::number, "", true, interpreted,
                 "virgin compression index from the vertical strain"});
    r.push_back({"/indices_note", T::string, "", false, interpreted, "how they were read"});
    r.push_back({"/E_oed", T::array, "", false, interpreted,
                 "the oedometric modulus along the loading stages", T::object});
    r.push_back({"/E_oed/[]/stress_kPa", T::number, "kPa", false, "", "at this stress"});
    r.push_back({"/E_oed/[]/E_oed_MPa", T::number, "MPa", false, "", "the modulus"});
    addJanbu(r, "/janbu", false, interpreted, "E_oed / p_a = K (sigma / p_a)^n");
    r.push_back({"/kappa_unload", T::number, "", true,
                 "the stages unload after loading (and the loading was read)",
                 "recompression index of the first unloading branch"});
    return r;
}

// ---- schemas, listings, the check ----

const char* typeName(ResultType type) {
    // In ResultType's order.
    static constexpr const char* names[] = {"number", "integer", "boolean",
                                            "string", "object",  "array"};
    return names[static_cast<int>(type)];
}

std::string parentOf(const std::string& pointer) {
    return pointer.substr(0, pointer.rfind('/'));
}

std::string keyOf(const std::string& pointer) {
    return pointer.substr(pointer.rfind('/') + 1);
}

std::string modeWords(const std::string& mode) {
    return mode == "plane_strain" ? "in plane strain" : "in 3D";
}

/// When the row is written, in words.
std::string written(const ResultRow& row) {
    std::string text = row.when.empty() ? "always" : "when " + row.when;
    if (!row.mode.empty()) text += ", " + modeWords(row.mode) + " only";
    return text;
}

json itemsSchema(const ResultRow& row) {
    if (!row.reference.empty()) return {{"$ref", "#/components/schemas/" + row.reference}};
    if (row.items == T::number) return {{"type", {"number", "null"}}};
    json items = {{"type", typeName(row.items)}};
    if (row.items == T::object) items["additionalProperties"] = false;
    return items;
}

json leafSchema(const ResultRow& row) {
    json schema = {
        {"type", row.nullable ? json{typeName(row.type), "null"} : json(typeName(row.type))}};
    std::string description = row.doc;
    if (!row.when.empty() || !row.mode.empty()) description += " (written " + written(row) + ")";
    schema["description"] = description;
    if (!row.unit.empty() && row.type != T::object) schema["x-unit"] = row.unit;
    if (!row.choices.empty()) {
        schema["enum"] = row.choices;
        if (row.nullable) schema["enum"].push_back(nullptr);
    }
    if (row.type == T::object) schema["additionalProperties"] = false;
    if (row.type == T::array) schema["items"] = itemsSchema(row);
    return schema;
}

/// The schema node a pointer names within `root` ("[]" steps into items).
json& nodeAt(json& root, const std::string& pointer) {
    json* node = &root;
    std::size_t start = 1;
    while (start <= pointer.size() && !pointer.empty()) {
        const auto end = std::min(pointer.find('/', start), pointer.size());
        const std::string key = pointer.substr(start, end - start);
        node = key == "[]" ? &(*node)["items"] : &(*node)["properties"][key];
        start = end + 1;
    }
    return *node;
}

const char* jsonTypeOf(const json& value) {
    if (value.is_number_integer()) return "integer";
    if (value.is_number()) return "number";
    if (value.is_boolean()) return "boolean";
    if (value.is_string()) return "string";
    if (value.is_object()) return "object";
    if (value.is_array()) return "array";
    return "null";
}

/// Whether `value` is of `type` (an integer is a number too).
bool hasType(const json& value, ResultType type) {
    const std::string_view is = jsonTypeOf(value);
    return is == typeName(type) || (type == T::number && is == "integer");
}

struct Checker {
    const ResultTable& table;
    std::string_view mode;
    std::set<std::string>* seen;
    std::vector<std::string> out;

    bool inMode(const ResultRow& row) const { return row.mode.empty() || row.mode == mode; }

    /// `value` is the object at schema path `pattern`, at the result's `where`.
    void object(const json& value, const std::string& pattern, const std::string& where) {
        for (const auto& [key, child] : value.items()) {
            const ResultRow* row = nullptr;
            for (const auto& candidate : table.rows)
                if (candidate.pointer == pattern + "/" + key && inMode(candidate)) row = &candidate;
            if (!row) {
                out.push_back(where + "/" + key + ": is written and not declared");
                continue;
            }
            this->value(child, *row, where + "/" + key);
        }
        for (const auto& row : table.rows)
            if (parentOf(row.pointer) == pattern && row.when.empty() && inMode(row) &&
                !value.contains(keyOf(row.pointer)))
                out.push_back(where + "/" + keyOf(row.pointer) + ": is declared and not written");
    }

    void value(const json& value, const ResultRow& row, const std::string& where) {
        if (seen) seen->insert(row.pointer);
        if (value.is_null()) {
            if (!row.nullable) out.push_back(where + ": is null and declared not nullable");
            return;
        }
        if (!hasType(value, row.type)) {
            out.push_back(where + ": is a " + jsonTypeOf(value) + ", declared a " +
                          typeName(row.type));
            return;
        }
        if (!row.choices.empty() && std::find(row.choices.begin(), row.choices.end(),
                                              value.get<std::string>()) == row.choices.end())
            out.push_back(where + ": \"" + value.get<std::string>() +
                          "\" is not one of its choices");
        if (row.type == T::object) object(value, row.pointer, where);
        if (row.type != T::array || !row.reference.empty()) return;
        for (std::size_t k = 0; k < value.size(); ++k) {
            const json& item = value[k];
            const std::string entry = where + "/" + std::to_string(k);
            if (row.items == T::number && (item.is_number() || item.is_null())) continue;
            if (!hasType(item, row.items))
                out.push_back(entry + ": is a " + jsonTypeOf(item) + ", declared a " +
                              typeName(row.items));
            else if (row.items == T::object)
                object(item, row.pointer + "/[]", entry);
        }
    }
};

}  // namespace

const std::vector<ResultTable>& resultTables() {
    static const std::vector<ResultTable> tables = {
        {"ShearStage", "result.stages[k] (biaxial, triaxial)",
         "One confining stress of a biaxial or triaxial result (result.stages[k]): how it was "
         "sheared, its curve, and what was read from it. A null value is not measured: the "
         "curve did not give it.",
         false, shearStageRows()},
        {"ShearResult", "result (biaxial, triaxial)",
         "A biaxial or triaxial run's result: besides the fields every result has (status, "
         "reason, spec, packing, versions, wall_seconds), its stages and what is read across "
         "them.",
         true, shearResultRows()},
        {"OedometerResult", "result (oedometer)",
         "An oedometer run's result: besides the fields every result has (status, reason, "
         "spec, packing, versions, wall_seconds, steps), its load stages and what is read from "
         "them. A null value is not measured.",
         true, oedometerResultRows()}};
    return tables;
}

const ResultTable& resultTable(std::string_view schemaName) {
    for (const auto& table : resultTables())
        if (table.schemaName == schemaName) return table;
    throw std::logic_error("no result table is " + std::string(schemaName));
}

json resultComponent(const ResultTable& table) {
    json root = {
        {"type", "object"}, {"description", table.description}, {"properties", json::object()}};
    if (!table.open) root["additionalProperties"] = false;
    std::set<std::string> objects = {""};
    for (const auto& row : table.rows) {
        if (!objects.contains(parentOf(row.pointer)))
            throw std::logic_error(row.pointer + ": declared before the object that holds it");
        if (row.type == T::object) objects.insert(row.pointer);
        if (row.type == T::array && row.items == T::object) objects.insert(row.pointer + "/[]");
        json& parent = nodeAt(root, parentOf(row.pointer));
        parent["properties"][keyOf(row.pointer)] = leafSchema(row);
        if (row.when.empty() && row.mode.empty()) parent["required"].push_back(keyOf(row.pointer));
    }
    return root;
}

std::string resultMarkdown(const ResultTable& table) {
    std::string text =
        "| " + table.at + " | type | unit | written | what |\n|---|---|---|---|---|\n";
    for (const auto& row : table.rows) {
        std::string type = typeName(row.type);
        if (row.type == T::array)
            type = "array of " + (row.reference.empty() ? std::string(typeName(row.items)) + "s"
                                                        : "`" + row.reference + "`");
        if (row.nullable) type += " or null";
        text.append("| `")
            .append(row.pointer)
            .append("` | ")
            .append(type)
            .append(" | ")
            .append(row.type == T::object ? "" : row.unit)
            .append(" | ")
            .append(written(row))
            .append(" | ")
            .append(row.doc)
            .append(row.choices.empty() ? "" : "; one of ")
            .append([&] {
                std::string words;
                for (const auto& c : row.choices)
                    words.append(words.empty() ? "" : ", ").append("`" + c + "`");
                return words;
            }())
            .append(" |\n");
    }
    return text;
}

std::vector<std::string> resultMismatches(const ResultTable& table, const json& value,
                                          std::string_view mode, std::set<std::string>* seen) {
    Checker checker{table, mode, seen, {}};
    if (!value.is_object())
        checker.out.push_back(std::string("/: is a ") + jsonTypeOf(value) + ", not an object");
    else
        checker.object(value, "", "");
    return checker.out;
}

}  // namespace graincal::contract::detail
