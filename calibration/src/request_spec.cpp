#include "graincal/calibration/request_spec.hpp"

#include "graincal/contract/calibration_request_table.hpp"
#include "graincal/contract/lab_spec_table.hpp"
#include "graincal/lab/runner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace graincal::calibration {

using nlohmann::json;

namespace {

std::string pointerOf(const std::string& dotted) {
    std::string pointer = "/" + dotted;
    for (auto& c : pointer)
        if (c == '.') c = '/';
    return pointer;
}

/// The variant the request asks for; the first one when its test is missing or unknown (the
/// table's own check then refuses an unknown one).
std::optional<double> optionalNumber(const json& value, double scale = 1.0) {
    if (value.is_null()) return std::nullopt;
    return value.get<double>() * scale;
}

void readPair(const json& value, double scale, double (&out)[2]) {
    out[0] = value[0].get<double>() * scale;
    out[1] = value[1].get<double>() * scale;
}

// The definition a canonical request names (the table has checked it is one of them).
template <class Definition, std::size_t N>
Definition definitionNamed(const std::string& name, const Definition (&all)[N]) {
    for (const Definition d : all)
        if (calibration::toString(d) == name) return d;
    throw std::logic_error("no definition is named " + name);
}

/// The canonical request (every field the table declares, checked) in calibration's structs,
/// SI units.
calibration::CalibrationRequest bindRequest(const json& c) {
    calibration::CalibrationRequest request;
    const json& targets = c["targets"];
    auto& t = request.targets;
    t.peakFrictionDeg = optionalNumber(targets["friction_deg"]);
    t.residualFrictionDeg = optionalNumber(targets["residual_friction_deg"]);
    t.youngModulusPa = optionalNumber(targets["E_MPa"], 1e6);
    t.modulusDefinition = definitionNamed(targets["E_definition"].get<std::string>(),
                                          calibration::kModulusDefinitions);
    t.frictionDefinition = definitionNamed(targets["friction_definition"].get<std::string>(),
                                           calibration::kFrictionDefinitions);
    t.poissonRatio = optionalNumber(targets["poisson"]);
    t.poissonDefinition = definitionNamed(targets["poisson_definition"].get<std::string>(),
                                          calibration::kPoissonDefinitions);
    t.dilatancyDeg = optionalNumber(targets["psi_deg"]);
    t.referenceConfiningPa = targets["reference_confining_kPa"].get<double>() * 1e3;
    t.stressExponent = optionalNumber(targets["m"]);
    t.secondConfiningPa = optionalNumber(targets["second_confining_kPa"], 1e3);
    t.oedometerModulusPa = optionalNumber(targets["E_oed_MPa"], 1e6);
    if (!targets["oedometer_stages_kPa"].is_null()) {
        for (const json& kPa : targets["oedometer_stages_kPa"])
            t.oedometerStagesPa.push_back(kPa.get<double>() * 1e3);
    }

    auto& tol = request.tolerances;
    tol.frictionDeg = c["tolerances"]["friction_deg"];
    tol.modulusRelative = c["tolerances"]["E_relative"];
    tol.poisson = c["tolerances"]["poisson"];
    tol.dilatancyDeg = c["tolerances"]["psi_deg"];
    tol.stressExponent = c["tolerances"]["m"];
    tol.oedometerModulusRelative = c["tolerances"]["E_oed_relative"];
    tol.frictionWeight = c["weights"]["friction"];
    tol.modulusWeight = c["weights"]["E"];
    tol.poissonWeight = c["weights"]["poisson"];
    tol.dilatancyWeight = c["weights"]["psi"];
    tol.stressExponentWeight = c["weights"]["m"];
    tol.oedometerModulusWeight = c["weights"]["E_oed"];

    auto& b = request.bounds;
    readPair(c["bounds"]["friction_deg"], 1.0, b.frictionDeg);
    readPair(c["bounds"]["E_MPa"], 1e6, b.youngModulusPa);
    readPair(c["bounds"]["poisson"], 1.0, b.poissonRatio);
    readPair(c["bounds"]["rolling_resistance"], 1.0, b.rollingResistance);

    auto& money = request.budget;
    money.maxRuns = c["budget"]["max_runs"];
    money.maxSeconds = 60 * c["budget"]["max_minutes"].get<double>();
    money.replicates = c["budget"]["replicates"];
    money.lowFidelity = c["budget"]["low_fidelity"].get<std::string>() == "auto";
    return request;
}

/// What the table cannot say field by field: the targets taken together.
void checkTargets(const calibration::CalibrationTargets& t) {
    if (t.residualFrictionDeg && t.peakFrictionDeg &&
        t.frictionDefinition == calibration::FrictionDefinition::Residual)
        throw contract::SpecError("/targets/residual_friction_deg",
                                  "friction_deg under friction_definition residual is already the "
                                  "residual friction: give one of them");
    if (!t.peakFrictionDeg && !t.residualFrictionDeg && !t.youngModulusPa && !t.poissonRatio &&
        !t.dilatancyDeg && !t.stressExponent && !t.oedometerModulusPa)
        throw contract::SpecError("/targets",
                                  "names no target: give friction_deg, residual_friction_deg, "
                                  "E_MPa, E_oed_MPa, poisson, psi_deg or m");
}

}  // namespace

CalibrationPlan readCalibrationSpec(const json& spec) {
    const auto& table = contract::detail::calibrationRequestTable();
    if (!spec.is_object())
        throw contract::SpecError("/", "a calibration request must be a JSON object");
    CalibrationPlan plan;
    plan.canonical =
        contract::detail::canonicalise(table, contract::detail::withOneDensity(spec),
                                       contract::detail::chosenVariant(table, spec, "test"));
    plan.request = bindRequest(plan.canonical);
    checkTargets(plan.request.targets);

    // The lab spec of every run: the calibration's test and sample, at the reference stress.
    const json& c = plan.canonical;
    const bool residualTarget = plan.request.targets.residualFrictionDeg.has_value();
    const double strain = c["axial_strain_max"].is_null() ? (residualTarget ? 0.25 : 0.10)
                                                          : c["axial_strain_max"].get<double>();
    json lab = {{"test", c["test"]},
                {"confining_kPa", {c["targets"]["reference_confining_kPa"]}},
                {"axial_strain_max", strain},
                {"material", c["material"]}};
    for (const char* key : {"sample", "numerics", "walls"})
        lab[key] = c[key];
    plan.baseSpec = lab::canonicalLabSpec(lab);
    for (const char* key : {"sample", "numerics", "walls"})
        plan.canonical[key] = plan.baseSpec[key];

    try {
        calibration::validateCalibrationRequest(plan.request);
    } catch (const std::invalid_argument& e) {
        const std::string message = e.what();
        const auto colon = message.find(':');
        const auto space = message.find(' ');
        const std::string field = message.substr(0, std::min(colon, space));
        // The pointer names the field: the struct's "field: " would say it twice.
        const bool dotted = field.find('.') != std::string::npos;
        const bool named = dotted && colon != std::string::npos && colon < space;
        throw contract::SpecError(
            dotted ? pointerOf(field) : "/",
            named ? message.substr(message.find_first_not_of(' ', colon + 1)) : message);
    }
    return plan;
}

namespace {

json finiteOrNull(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}

/// The moduli: a relative tolerance, MPa in the API.
bool isModulusTarget(const std::string& name) {
    return name == "E_MPa" || name == "E_oed_MPa";
}
/// The API's unit per SI unit of a target (MPa for E) or of a parameter (MPa for E_p).
double targetScale(const std::string& name) {
    return isModulusTarget(name) ? 1e-6 : 1.0;
}
double parameterScale(calibration::Parameter p) {
    return p == calibration::Parameter::Modulus ? 1e-6 : 1.0;
}
const char* targetUnit(const std::string& name) {
    return isModulusTarget(name) ? "MPa" : name == "poisson" || name == "m" ? "1" : "deg";
}
const char* parameterUnit(calibration::Parameter p) {
    switch (p) {
        case calibration::Parameter::Friction:
            return "deg";
        case calibration::Parameter::Modulus:
            return "MPa";
        default:
            return "1";
    }
}

json parametersJson(const calibration::ParticleParameters& p) {
    return {{"friction_deg", p.frictionDeg},
            {"E_MPa", p.youngModulusPa / 1e6},
            {"poisson", p.poissonRatio},
            {"rolling_resistance", p.rollingResistance}};
}

/// A target's verdict; the model's estimate and its standard error in the target's unit (MPa
/// for E, the relative standard error times the target).
json verdictJson(const calibration::TargetVerdict& v, const std::string& name, double target) {
    const double unit = isModulusTarget(name) ? target * 1e-6 : 1.0;
    return {{"settled", std::string(calibration::toString(v.settled))},
            {"expected", finiteOrNull(v.expected * targetScale(name))},
            {"standard_error", finiteOrNull(v.standardError * unit)},
            {"degrees_of_freedom", v.degreesOfFreedom},
            {"replicates_to_settle",
             v.replicatesToSettle >= 0 ? json(v.replicatesToSettle) : json(nullptr)},
            {"grains_factor_to_settle", finiteOrNull(v.grainsFactorToSettle)}};
}

/// Per parameter, the region's projection (in the API's units).
json intervalsJson(const calibration::CalibrationUncertainty& u) {
    json intervals = json::object();
    for (const auto& i : u.intervals) {
        const double scale = parameterScale(i.parameter);
        intervals[std::string(calibration::toString(i.parameter))] = {
            {"free", i.free},
            {"lower", finiteOrNull(i.lower * scale)},
            {"upper", finiteOrNull(i.upper * scale)},
            {"at_lower_bound", i.atLowerBound},
            {"at_upper_bound", i.atUpperBound},
            {"pinned_by", i.pinnedBy.empty() ? json(nullptr) : json(i.pinnedBy)},
            {"width", finiteOrNull(i.width * scale)},
            {"ratio", finiteOrNull(i.ratio)},
            {"most_probable", finiteOrNull(i.mostProbable * scale)},
            {"identified", i.identified},
            {"would_pin", i.wouldPin}};
    }
    return intervals;
}

json uncertaintyJson(const calibration::CalibrationUncertainty& u) {
    json sensitivities = json::object();
    for (const auto& s : u.sensitivities) {
        const std::string parameter(calibration::toString(s.parameter));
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
/// The runs and seconds each sample size cost (the study size's, the small one's with its size).
json fidelitiesJson(const calibration::CalibrationResult& result, const CalibrationPlan& plan) {
    const json& sample = plan.baseSpec["sample"];
    auto size = [&](double factor) {
        json out = json::object();
        for (const char* key : {"width_mm", "height_mm"}) {
            if (sample.contains(key) && sample[key].is_number())
                out[key] = sample[key].get<double>() * factor;
        }
        return out;
    };
    auto spend = [&](const calibration::CalibrationResult::FidelitySpend& s, double factor) {
        json out = {{"runs", s.runs}, {"seconds", s.seconds}, {"known_runs", s.known}};
        out.update(size(factor));
        return out;
    };
    return {{"study", spend(result.study, 1.0)},
            {"small", spend(result.small, 0.5)},
            {"study_run_equivalents", result.studyRunEquivalents}};
}
}  // namespace

json calibrationAnswer(const calibration::CalibrationResult& result, const CalibrationPlan& plan) {
    const auto& p = result.parameters;
    json answer = {{"status", std::string(calibration::toString(result.status))},
                   {"parameters", parametersJson(p)},
                   {"verdict_level", result.verdictLevel},
                   {"runs_used", result.runsUsed},
                   {"runs_from_cache", result.runsFromCache},
                   {"oedometer_runs", result.oedometerRuns},
                   {"fidelities", fidelitiesJson(result, plan)},
                   {"iterations", result.iterations},
                   {"wall_seconds", result.wallSeconds},
                   {"explanation", result.explanation},
                   {"request", plan.canonical}};
    json predicted = json::object(), verified = json::object(), scatter = json::object(),
         error = json::object(), within = json::object(), reachable = json::object(),
         verdicts = json::object(), relaxed = json::array();
    for (const auto& target : result.targets) {
        const double scale = targetScale(target.name);
        predicted[target.name] = finiteOrNull(target.predicted * scale);
        verified[target.name] = finiteOrNull(target.verified * scale);
        scatter[target.name] = finiteOrNull(target.scatter * scale);
        error[target.name] = finiteOrNull(target.error);
        within[target.name] = target.withinTolerance;
        reachable[target.name] = target.reachable;
        verdicts[target.name] = verdictJson(target.verdict, target.name, target.target);
        if (target.relaxed) relaxed.push_back(target.name);
    }
    answer["stop_reason"] = std::string(calibration::toString(result.stop));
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
                {"end", std::string(calibration::toString(r.end))},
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
                        ? json(std::string(calibration::toString(*result.conflict->parameter)))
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
    // Each replicate's values under the request's definitions (friction_deg, E_MPa, poisson;
    // psi_deg; m with its twin at the second stress, null without an m target; E_oed_MPa from
    // its oedometer twin, null without an E_oed target), and under every definition beside them.
    const auto& targets = plan.request.targets;
    json verification = json::array();
    for (const auto& m : result.verification) {
        const auto& r = m.response;
        const double friction = calibration::frictionOf(r, targets.frictionDefinition);
        const double poisson = calibration::poissonOf(r, targets.poissonDefinition);
        verification.push_back(
            {{"seed", m.request.seed},
             {"confining_kPa", m.request.confiningPa / 1e3},
             {"ok", r.ok},
             {"reason", r.reason},
             {"friction_deg", finiteOrNull(friction)},
             {"residual_friction_deg", finiteOrNull(r.residualFrictionDeg)},
             {"E_MPa", finiteOrNull(calibration::modulusOf(r, targets.modulusDefinition) / 1e6)},
             {"E50_MPa", finiteOrNull(r.secantModulus50Pa / 1e6)},
             {"E_initial_MPa", finiteOrNull(r.initialModulusPa / 1e6)},
             {"E_ur_MPa", finiteOrNull(r.unloadReloadModulusPa / 1e6)},
             {"poisson", finiteOrNull(poisson)},
             {"psi_deg", finiteOrNull(r.dilatancyAngleDeg)},
             {"m", finiteOrNull(r.stressExponent)},
             {"E_oed_MPa", finiteOrNull(r.oedometerModulusPa / 1e6)},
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

}  // namespace graincal::calibration
