#include "graincal/calibration/sweep_spec.hpp"

#include "graincal/calibration/design.hpp"
#include "graincal/calibration/report_measurements.hpp"
#include "graincal/contract/fields.hpp"
#include "graincal/lab/runner.hpp"

namespace graincal::service {

using nlohmann::json;

SweepPlan readSweepSpec(const json& spec) {
    if (!spec.is_object()) throw SpecError("/", "a sweep request must be a JSON object");
    if (!spec.contains("design")) throw SpecError("/design", "is required");
    json lab = spec;
    lab.erase("design");
    const std::string test = lab.value("test", "biaxial");
    if (test != "biaxial" && test != "triaxial")
        throw SpecError("/test", "a sweep runs \"biaxial\" or \"triaxial\" tests");
    lab["test"] = test;
    SweepPlan plan;
    const json canonicalLab = canonicalLabSpec(lab);
    std::vector<double> confining;
    for (const auto& s : canonicalLab["confining_kPa"])
        confining.push_back(s.get<double>() * 1e3);

    detail::Fields design(&spec["design"], "/design");
    const std::string kind = design.choice("kind", "grid", {"grid", "lhs"});
    std::vector<optimizer::ParticleParameters> points;
    const auto base = particleParametersOf(canonicalLab);
    try {
        if (kind == "grid") {
            optimizer::ParameterLists lists;
            lists.frictionDeg =
                design.numbers("friction_deg", {base.frictionDeg}, {0, 90, false, true}, "deg");
            for (const double e :
                 design.numbers("E_MPa", {base.youngModulusPa / 1e6}, {0, 1e7, true}, "MPa"))
                lists.youngModulusPa.push_back(e * 1e6);
            lists.poissonRatio =
                design.numbers("poisson", {base.poissonRatio}, {-1, 0.5, true, true});
            lists.rollingResistance =
                design.numbers("rolling_resistance", {base.rollingResistance}, {0, 1});
            points = optimizer::gridDesign(lists);
        } else {
            optimizer::ParameterBounds bounds;
            auto pair = [&](const char* key, double value, const detail::Range& range,
                            double(&out)[2], double scale) {
                const auto v = design.numbers(key, {value, value}, range);
                if (v.size() != 2 || v[0] > v[1])
                    throw SpecError(design.pointerTo(key), "must be [lower, upper]");
                out[0] = v[0] * scale;
                out[1] = v[1] * scale;
            };
            pair("friction_deg", base.frictionDeg, {0, 90, false, true}, bounds.frictionDeg, 1);
            pair("E_MPa", base.youngModulusPa / 1e6, {0, 1e7, true}, bounds.youngModulusPa, 1e6);
            pair("poisson", base.poissonRatio, {-1, 0.5, true, true}, bounds.poissonRatio, 1);
            pair("rolling_resistance", base.rollingResistance, {0, 1}, bounds.rollingResistance, 1);
            const int runs = int(design.integer("runs", 20, 1, 10000));
            const auto seed = std::uint64_t(design.integer("seed", 1, 0, std::int64_t(1) << 53));
            points = optimizer::latinHypercube(runs, bounds, seed);
        }
    } catch (const std::invalid_argument& e) {
        if (dynamic_cast<const SpecError*>(&e)) throw;
        throw SpecError("/design", e.what());
    }
    std::vector<std::uint64_t> seeds;
    for (const double s : design.numbers("seeds", {double(canonicalLab["sample"]["seed"])},
                                         {0, double(std::int64_t(1) << 53)}))
        seeds.push_back(std::uint64_t(s));
    json canonicalDesign = design.finish();
    if (points.size() * seeds.size() * confining.size() > 5000)
        throw SpecError("/design", "asks for more than 5000 runs");
    plan.requests = optimizer::sweepRequests(points, confining, seeds);
    plan.baseSpec = canonicalLab;
    plan.canonical = canonicalLab;
    plan.canonical["design"] = canonicalDesign;
    return plan;
}

json sweepRunSpec(const SweepPlan& plan, const optimizer::MeasurementRequest& request) {
    return canonicalLabSpec(withParticleParameters(plan.baseSpec, request.parameters, request.seed,
                                                   {request.confiningPa / 1e3}));
}

json requestParameters(const optimizer::MeasurementRequest& r) {
    return {{"friction_deg", r.parameters.frictionDeg},
            {"E_MPa", r.parameters.youngModulusPa / 1e6},
            {"poisson", r.parameters.poissonRatio},
            {"rolling_resistance", r.parameters.rollingResistance},
            {"seed", r.seed},
            {"confining_kPa", r.confiningPa / 1e3}};
}

}  // namespace graincal::service
