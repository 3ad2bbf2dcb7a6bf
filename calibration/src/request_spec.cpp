#include "graincal/calibration/request_spec.hpp"

#include "graincal/contract/fields.hpp"
#include "graincal/lab/runner.hpp"

#include <cmath>
#include <limits>

namespace graincal::service {

using nlohmann::json;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The defaults scatter least between packings (graincal bench --scatter, README): ν_ur far less
// than the initial ν, the fitted peak no more than the measured one.
constexpr const char* kDefaultFrictionDefinition = "fitted_peak";
constexpr const char* kDefaultPoissonDefinition = "unload_reload";

/// A [lower, upper] pair inside `range`, lower ≤ upper.
void readBounds(detail::Fields& f, const std::string& key, const std::vector<double>& fallback,
                const detail::Range& range, const std::string& unit, double (&out)[2]) {
    const auto values = f.numbers(key, fallback, range, unit);
    if (values.size() != 2) throw SpecError(f.pointerTo(key), "must be a pair [lower, upper]");
    if (values[0] > values[1]) throw SpecError(f.pointerTo(key), "lower bound above the upper one");
    out[0] = values[0];
    out[1] = values[1];
}

std::string pointerOf(const std::string& dotted) {
    std::string pointer = "/" + dotted;
    for (auto& c : pointer)
        if (c == '.') c = '/';
    return pointer;
}

}  // namespace

CalibrationPlan readCalibrationSpec(const json& spec) {
    if (!spec.is_object()) throw SpecError("/", "a calibration request must be a JSON object");
    CalibrationPlan plan;
    auto& request = plan.request;
    detail::Fields top(&spec, "");

    detail::Fields targets(top.object("targets"), "/targets");
    if (!top.has("targets")) throw SpecError("/targets", "is required");
    auto& t = request.targets;
    t.peakFrictionDeg = targets.optionalNumber("friction_deg", {0, 90, false, true}, "deg");
    t.residualFrictionDeg =
        targets.optionalNumber("residual_friction_deg", {0, 90, false, true}, "deg");
    const auto modulus = targets.optionalNumber("E_MPa", {0, 1e6, true}, "MPa");
    if (modulus) t.youngModulusPa = *modulus * 1e6;
    const auto modulusDefinition =
        targets.choice("E_definition", "E50", {"E50", "initial", "E_ur"});
    t.modulusDefinition = modulusDefinition == "E50" ? optimizer::ModulusDefinition::Secant50
                          : modulusDefinition == "initial"
                              ? optimizer::ModulusDefinition::Initial
                              : optimizer::ModulusDefinition::UnloadReload;
    const auto frictionDefinition =
        targets.choice("friction_definition", kDefaultFrictionDefinition,
                       {"measured_peak", "fitted_peak", "residual"});
    t.frictionDefinition =
        frictionDefinition == "measured_peak" ? optimizer::FrictionDefinition::MeasuredPeak
        : frictionDefinition == "fitted_peak" ? optimizer::FrictionDefinition::FittedPeak
                                              : optimizer::FrictionDefinition::Residual;
    t.poissonRatio = targets.optionalNumber("poisson", {-1, 0.5, true, true});
    const auto poissonDefinition = targets.choice("poisson_definition", kDefaultPoissonDefinition,
                                                  {"initial", "secant50", "unload_reload"});
    t.poissonDefinition = poissonDefinition == "initial" ? optimizer::PoissonDefinition::Initial
                          : poissonDefinition == "secant50"
                              ? optimizer::PoissonDefinition::Secant50
                              : optimizer::PoissonDefinition::UnloadReload;
    if (t.residualFrictionDeg && t.peakFrictionDeg && frictionDefinition == "residual")
        throw SpecError("/targets/residual_friction_deg",
                        "friction_deg under friction_definition residual is already the "
                        "residual friction: give one of them");
    const double reference = targets.number("reference_confining_kPa", 100, {0, 1e5, true}, "kPa");
    t.referenceConfiningPa = reference * 1e3;
    if (!t.peakFrictionDeg && !t.residualFrictionDeg && !t.youngModulusPa && !t.poissonRatio)
        throw SpecError("/targets",
                        "names no target: give friction_deg, residual_friction_deg, "
                        "E_MPa or poisson");
    top.canonical()["targets"] = targets.finish();

    detail::Fields tolerances(top.object("tolerances"), "/tolerances");
    auto& tol = request.tolerances;
    tol.frictionDeg = tolerances.number("friction_deg", 1.0, {0, 90, true}, "deg");
    tol.modulusRelative = tolerances.number("E_relative", 0.10, {0, 1, true});
    tol.poisson = tolerances.number("poisson", 0.05, {0, 1, true});
    top.canonical()["tolerances"] = tolerances.finish();

    detail::Fields weights(top.object("weights"), "/weights");
    tol.frictionWeight = weights.number("friction", 1, {0, 1e3});
    tol.modulusWeight = weights.number("E", 1, {0, 1e3});
    tol.poissonWeight = weights.number("poisson", 1, {0, 1e3});
    top.canonical()["weights"] = weights.finish();

    detail::Fields bounds(top.object("bounds"), "/bounds");
    auto& b = request.bounds;
    readBounds(bounds, "friction_deg", {0, 89}, {0, 90, false, true}, "deg", b.frictionDeg);
    readBounds(bounds, "E_MPa", {10, 100000}, {0, 1e7, true}, "MPa", b.youngModulusPa);
    b.youngModulusPa[0] *= 1e6;
    b.youngModulusPa[1] *= 1e6;
    readBounds(bounds, "poisson", {0.25, 0.25}, {-1, 0.5, true, true}, "", b.poissonRatio);
    readBounds(bounds, "rolling_resistance", {0, 0}, {0, 1}, "", b.rollingResistance);
    top.canonical()["bounds"] = bounds.finish();

    detail::Fields budget(top.object("budget"), "/budget");
    auto& money = request.budget;
    money.maxRuns = int(budget.integer("max_runs", 60, 1, 10000));
    money.maxSeconds = 60 * budget.number("max_minutes", 15, {0, 1440, true}, "min");
    money.replicates = int(budget.integer("replicates", 3, 1, 10));
    top.canonical()["budget"] = budget.finish();

    // The lab spec of every run: the calibration's test and sample, at the reference stress.
    const std::string test = top.choice("test", "biaxial", {"biaxial", "triaxial"});
    const double strain =
        top.number("axial_strain_max", t.residualFrictionDeg ? 0.25 : 0.10, {0, 0.6, true});
    json lab = {{"test", test}, {"confining_kPa", {reference}}, {"axial_strain_max", strain}};
    for (const char* key : {"sample", "numerics", "walls"}) {
        const auto* part = top.object(key);
        if (part) lab[key] = *part;
    }
    detail::Fields material(top.object("material"), "/material");
    json grains = json::object();
    for (const char* key : {"density_kg_m3", "restitution_normal", "restitution_tangential"})
        if (material.has(key)) grains[key] = (*top.object("material"))[key];
    material.optionalNumber("density_kg_m3", {0, inf, true});
    material.optionalNumber("restitution_normal", {0, 1, true, false});
    material.optionalNumber("restitution_tangential", {0, 1, true, false});
    material.finish();
    if (!grains.empty()) lab["material"] = grains;
    plan.baseSpec = canonicalLabSpec(lab);
    top.canonical()["sample"] = plan.baseSpec["sample"];
    top.canonical()["numerics"] = plan.baseSpec["numerics"];
    top.canonical()["walls"] = plan.baseSpec["walls"];
    top.canonical()["material"] = grains;
    plan.canonical = top.finish();

    try {
        optimizer::validateCalibrationRequest(request);
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        const auto colon = message.find(':');
        const auto space = message.find(' ');
        const std::string field = message.substr(0, std::min(colon, space));
        throw SpecError(field.find('.') != std::string::npos ? pointerOf(field) : "/", message);
    }
    return plan;
}

namespace {
const char* statusName(optimizer::CalibrationStatus status) {
    switch (status) {
        case optimizer::CalibrationStatus::Converged:
            return "converged";
        case optimizer::CalibrationStatus::Infeasible:
            return "infeasible";
        case optimizer::CalibrationStatus::Unsettled:
            return "unsettled";
        case optimizer::CalibrationStatus::BudgetExhausted:
            return "budget_exhausted";
        case optimizer::CalibrationStatus::Cancelled:
            return "cancelled";
    }
    return "unknown";
}

json finiteOrNull(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}

/// The API's unit per SI unit of a target (MPa for E) or of a parameter (MPa for E_p).
double targetScale(const std::string& name) {
    return name == "E_MPa" ? 1e-6 : 1.0;
}
double parameterScale(optimizer::Parameter p) {
    return p == optimizer::Parameter::Modulus ? 1e-6 : 1.0;
}
const char* targetUnit(const std::string& name) {
    return name == "E_MPa" ? "MPa" : name == "poisson" ? "1" : "deg";
}
const char* parameterUnit(optimizer::Parameter p) {
    switch (p) {
        case optimizer::Parameter::Friction:
            return "deg";
        case optimizer::Parameter::Modulus:
            return "MPa";
        default:
            return "1";
    }
}

json parametersJson(const optimizer::ParticleParameters& p) {
    return {{"friction_deg", p.frictionDeg},
            {"E_MPa", p.youngModulusPa / 1e6},
            {"poisson", p.poissonRatio},
            {"rolling_resistance", p.rollingResistance}};
}

/// A target's verdict; the standard error in the target's unit (MPa for E).
json verdictJson(const optimizer::TargetVerdict& v, const std::string& name, double target) {
    const double unit = name == "E_MPa" ? target * 1e-6 : 1.0;
    return {{"settled", std::string(optimizer::toString(v.settled))},
            {"standard_error", finiteOrNull(v.standardError * unit)},
            {"degrees_of_freedom", v.degreesOfFreedom},
            {"replicates_to_settle",
             v.replicatesToSettle >= 0 ? json(v.replicatesToSettle) : json(nullptr)},
            {"grains_factor_to_settle", finiteOrNull(v.grainsFactorToSettle)}};
}

/// Per parameter, the region's projection (in the API's units).
json intervalsJson(const optimizer::CalibrationUncertainty& u) {
    json intervals = json::object();
    for (const auto& i : u.intervals) {
        const double scale = parameterScale(i.parameter);
        intervals[std::string(optimizer::toString(i.parameter))] = {
            {"free", i.free},
            {"lower", finiteOrNull(i.lower * scale)},
            {"upper", finiteOrNull(i.upper * scale)},
            {"at_lower_bound", i.atLowerBound},
            {"at_upper_bound", i.atUpperBound},
            {"pinned_by", i.pinnedBy.empty() ? json(nullptr) : json(i.pinnedBy)}};
    }
    return intervals;
}

json uncertaintyJson(const optimizer::CalibrationUncertainty& u) {
    json sensitivities = json::object();
    for (const auto& s : u.sensitivities) {
        const std::string parameter(optimizer::toString(s.parameter));
        sensitivities[s.target][parameter] = {
            {"derivative",
             finiteOrNull(s.derivative * targetScale(s.target) / parameterScale(s.parameter))},
            {"unit", std::string(targetUnit(s.target)) + "/" + parameterUnit(s.parameter)},
            {"tolerances_per_step", finiteOrNull(s.tolerancesPerStep)}};
    }
    return {{"level", u.level},
            {"targets", u.targets},
            {"region_empty", u.regionEmpty},
            {"best", u.regionEmpty ? json(nullptr) : parametersJson(u.best)},
            {"best_probability", u.regionEmpty ? json(nullptr) : json(u.bestProbability)},
            {"answer_inside", u.answerInside},
            {"sensitivities", sensitivities},
            {"steps",
             {{"friction_deg", 1.0},
              {"E_relative", 0.1},
              {"poisson", 0.01},
              {"rolling_resistance", 0.01}}}};
}
}  // namespace

json calibrationAnswer(const optimizer::CalibrationResult& result, const CalibrationPlan& plan) {
    const auto& p = result.parameters;
    json answer = {{"status", statusName(result.status)},
                   {"parameters", parametersJson(p)},
                   {"verdict_level", result.verdictLevel},
                   {"runs_used", result.runsUsed},
                   {"runs_from_cache", result.runsFromCache},
                   {"iterations", result.iterations},
                   {"wall_seconds", result.wallSeconds},
                   {"explanation", result.explanation},
                   {"request", plan.canonical}};
    json predicted = json::object(), verified = json::object(), scatter = json::object(),
         error = json::object(), within = json::object(), reachable = json::object(),
         verdicts = json::object(), relaxed = json::array();
    for (const auto& target : result.targets) {
        const double scale = target.name == "E_MPa" ? 1e-6 : 1.0;
        predicted[target.name] = finiteOrNull(target.predicted * scale);
        verified[target.name] = finiteOrNull(target.verified * scale);
        scatter[target.name] = finiteOrNull(target.scatter * scale);
        error[target.name] = finiteOrNull(target.error);
        within[target.name] = target.withinTolerance;
        reachable[target.name] = target.reachable;
        verdicts[target.name] = verdictJson(target.verdict, target.name, target.target);
        if (target.relaxed) relaxed.push_back(target.name);
    }
    answer["stop_reason"] = std::string(optimizer::toString(result.stop));
    json monitored = json::array(), ranges = json::object(), remedies = json::object(),
         alone = json::object();
    for (const auto& target : result.targets) {
        const double scale = targetScale(target.name);
        if (!target.calibrated) monitored.push_back(target.name);
        ranges[target.name] = {{"min", finiteOrNull(target.reachableMin * scale)},
                               {"max", finiteOrNull(target.reachableMax * scale)}};
        if (target.remedy) {
            const auto& r = *target.remedy;
            remedies[target.name] = {
                {"field", r.field},
                {"end", std::string(optimizer::toString(r.end))},
                {"value", finiteOrNull(r.value * (r.field == "bounds.E_MPa" ? 1e-6 : 1.0))},
                {"predicted", finiteOrNull(r.predicted * scale)}};
        }
        if (target.alone) alone[target.name] = parametersJson(*target.alone);
    }
    // Weight 0: verified and reported, not calibrated.
    answer["monitored"] = monitored;
    // What the surrogate and the data span over the bounds at the reference stress.
    answer["reachable_range"] = ranges;
    // For a target out of reach: the bound that would take it there.
    answer["remedies"] = remedies;
    // For conflicting targets: what each alone would need, and the parameter they pull apart on.
    answer["alone"] = alone;
    answer["conflict"] =
        result.conflict
            ? json{{"parameter",
                    result.conflict->parameter
                        ? json(std::string(optimizer::toString(*result.conflict->parameter)))
                        : json(nullptr)},
                   {"targets", result.conflict->targets}}
            : json(nullptr);
    answer["predicted"] = predicted;
    answer["verified"] = verified;
    answer["scatter"] = scatter;
    answer["error"] = error;
    answer["within_tolerance"] = within;
    answer["reachable"] = reachable;
    answer["verdicts"] = verdicts;
    // The parameters' 90 % intervals beside them; how they were found in "uncertainty".
    answer["intervals"] = intervalsJson(result.uncertainty);
    answer["uncertainty"] = uncertaintyJson(result.uncertainty);
    json evidence = json::array();
    for (const auto& candidate : result.evidence) {
        json targets = json::object();
        for (std::size_t t = 0; t < result.targets.size(); ++t) {
            const auto& name = result.targets[t].name;
            json entry = verdictJson(candidate.verdicts[t], name, result.targets[t].target);
            entry["mean"] = finiteOrNull(candidate.mean[t] * targetScale(name));
            targets[name] = entry;
        }
        evidence.push_back({{"parameters", parametersJson(candidate.parameters)},
                            {"replicates", candidate.replicates},
                            {"targets", targets}});
    }
    // For an infeasible answer: the nearest verified candidates and how each target fares there.
    answer["evidence"] = evidence;
    // The targets given up because they conflict with the others (see the explanation).
    answer["relaxed"] = relaxed;
    // Each replicate's values under the request's definitions (friction_deg, E_MPa, poisson),
    // and under every definition beside them.
    const auto& targets = plan.request.targets;
    json verification = json::array();
    for (const auto& m : result.verification) {
        const auto& r = m.response;
        const double friction =
            targets.frictionDefinition == optimizer::FrictionDefinition::MeasuredPeak
                ? r.measuredPeakFrictionDeg
            : targets.frictionDefinition == optimizer::FrictionDefinition::Residual
                ? r.residualFrictionDeg
                : r.peakFrictionDeg;
        const double poisson =
            targets.poissonDefinition == optimizer::PoissonDefinition::Secant50 ? r.poissonSecant50
            : targets.poissonDefinition == optimizer::PoissonDefinition::UnloadReload
                ? r.poissonUnloadReload
                : r.poissonRatio;
        verification.push_back(
            {{"seed", m.request.seed},
             {"confining_kPa", m.request.confiningPa / 1e3},
             {"ok", r.ok},
             {"reason", r.reason},
             {"friction_deg", finiteOrNull(friction)},
             {"residual_friction_deg", finiteOrNull(r.residualFrictionDeg)},
             {"E_MPa", finiteOrNull(optimizer::modulusOf(r, targets.modulusDefinition) / 1e6)},
             {"E50_MPa", finiteOrNull(r.secantModulus50Pa / 1e6)},
             {"E_initial_MPa", finiteOrNull(r.initialModulusPa / 1e6)},
             {"E_ur_MPa", finiteOrNull(r.unloadReloadModulusPa / 1e6)},
             {"poisson", finiteOrNull(poisson)},
             {"definitions",
              {{"friction_deg",
                {{"measured_peak", finiteOrNull(r.measuredPeakFrictionDeg)},
                 {"fitted_peak", finiteOrNull(r.peakFrictionDeg)},
                 {"residual", finiteOrNull(r.residualFrictionDeg)}}},
               {"poisson",
                {{"initial", finiteOrNull(r.poissonRatio)},
                 {"secant50", finiteOrNull(r.poissonSecant50)},
                 {"unload_reload", finiteOrNull(r.poissonUnloadReload)}}}}},
             {"from_cache", m.fromCache}});
    }
    answer["verification"] = verification;
    return answer;
}

}  // namespace graincal::service
