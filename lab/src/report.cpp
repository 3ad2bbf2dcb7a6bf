#include "graincal/lab/report.hpp"

#include "graincal/contract/result_fields.hpp"
#include "graincal/interpretation/curve_interpretation.hpp"

#include <cmath>
#include <sstream>

namespace graincal::lab::detail {

namespace interp = graincal::interpretation;
using nlohmann::json;
using namespace graincal::contract::result;

namespace {

constexpr double kPa = 1e3, MPa = 1e6;

/// A number, or null when it is not finite (JSON has no NaN).
json finite(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}

json quality(const interp::FitQuality& q) {
    json out = {{"ok", q.ok}, {"r2", finite(q.rSquared)}, {"points", q.pointCount}};
    if (!q.message.empty()) out["message"] = q.message;
    return out;
}

json deviatorFit(const interp::DeviatorFit& fit) {
    const auto& m = fit.model;
    return {{"model", fit.pulseKept ? "softening" : "hyperbola"},
            {"equation", "q = e / (1/E_h + e/sigma_res) + c e exp(-(e/b)^a)"},
            {"E_h_kPa", m.hyperbolaSlope / kPa},
            {"sigma_res_kPa", m.hyperbolaAsymptote / kPa},
            {"c_kPa", m.pulseAmplitude / kPa},
            {"a", m.pulseExponent},
            {"b", m.pulseStrain},
            {"initial_tangent_modulus_MPa", m.initialSlope() / MPa},
            {"r2", finite(fit.quality.rSquared)},
            {"quality", quality(fit.quality)}};
}

json volumetricFit(const interp::VolumetricFit& fit, bool planeStrain) {
    const auto& m = fit.model;
    const double nu = planeStrain ? fit.features.poissonPlaneStrain : fit.features.poissonTriaxial;
    return {{"model", fit.pulseKept ? "transient" : "hyperbola"},
            {"equation", "ev = e / (1/s + e/ev_res) + h e exp(-(e/g)^f)"},
            {"s", m.hyperbolaSlope},
            {"ev_res", m.hyperbolaAsymptote},
            {"h", m.pulseAmplitude},
            {"g", m.pulseStrain},
            {"f", m.pulseExponent},
            {"initial_slope", m.initialSlope()},
            {"poisson_ratio", finite(nu)},
            {"r2", finite(fit.quality.rSquared)},
            {"quality", quality(fit.quality)}};
}

/// Half the strain window of the measured peak's running mean: the records' spacing.
constexpr double kMeasuredPeakHalfWindow = 0.0025;

constexpr const char* kDefinitionsNote =
    "each quantity under each definition a calibration target can name: friction measured_peak "
    "(largest sigma1/sigma3 of the lightly smoothed records), fitted_peak (of the fitted deviator "
    "curve), residual (fitted curve at the largest strain); poisson initial (tangent at the "
    "origin), secant50 (volumetric secant at the strain of half the fitted peak), unload_reload "
    "(the loop's elastic branches: the first half of the unloading and of the reloading, each "
    "from where the strain reverses, which must agree); E initial, E50, E_ur likewise. Plane "
    "strain: the soil's nu from "
    "(1 - 2 nu)/(1 - nu) = d ev / d e1, and the soil's E = slope (1 - nu^2) with the nu of the "
    "same definition";

json unloadReloadReport(const lab::UnloadReloadLoop& loop, bool planeStrain) {
    std::vector<double> e1, e3, ev, q;
    for (const auto& r : loop.curve) {
        e1.push_back(r.axialStrain);
        e3.push_back(r.lateralStrain);
        ev.push_back(r.volumetricStrain);
        q.push_back(r.deviatorPa / kPa);
    }
    json out = {
        {"status", loop.done ? "ok" : "failed"},
        {"reason", loop.reason},
        {"peak_fraction", loop.peakFraction},
        {"peak_q_kPa", loop.peakDeviatorPa / kPa},
        {"steps", loop.steps},
        {"curve",
         {{"axial_strain", e1}, {"lateral_strain", e3}, {"volumetric_strain", ev}, {"q_kPa", q}}},
        {"bottom_index", loop.bottom}};
    if (!loop.done) {
        out["reason_code"] = "loop_not_completed";
        return out;
    }
    std::vector<double> qPa(q.size());
    for (std::size_t k = 0; k < q.size(); ++k)
        qPa[k] = q[k] * kPa;
    const auto e = interp::unloadReloadElasticity(e1, ev, qPa, loop.bottom, planeStrain);
    out["top_q_kPa"] = q.front();
    out["bottom_q_kPa"] = q[loop.bottom];
    out["loading_slope_MPa"] = finite(e.loadingSlopePa / MPa);
    out["volumetric_slope"] = finite(e.volumetricSlope);
    out["elastic_points"] = e.points;
    out["unloading"] = {{"start_index", e.unloadingStart},
                        {"points", e.unloadingPoints},
                        {"slope_MPa", finite(e.unloadingSlopePa / MPa)},
                        {"volumetric_slope", finite(e.unloadingVolumetricSlope)}};
    out["reloading"] = {{"start_index", e.reloadingStart},
                        {"points", e.reloadingPoints},
                        {"slope_MPa", finite(e.reloadingSlopePa / MPa)},
                        {"volumetric_slope", finite(e.reloadingVolumetricSlope)}};
    out["stiffness_mismatch"] = finite(e.mismatch);
    out["chord_slope_MPa"] = finite(e.chordSlopePa / MPa);
    out["chord_volumetric_slope"] = finite(e.chordVolumetricSlope);
    out["E_ur_MPa"] = e.ok ? finite(e.youngModulusPa / MPa) : json(nullptr);
    out["poisson_ratio"] = e.ok ? finite(e.poissonRatio) : json(nullptr);
    if (!e.ok) {
        out["message"] = e.message;
        out["reason_code"] = e.code;
    }
    return out;
}

struct StageReading {
    bool ok = false;
    double confiningPa = 0, peakPa = 0, residualPa = 0, initialModulusPa = 0;
};

json peakRate(const std::optional<lab::PeakRatePart>& part) {
    if (!part) return nullptr;
    return {{"strain_rate_per_s", part->strainRate},
            {"to_axial_strain", part->toStrain ? json(*part->toStrain) : json()},
            {"ended_because", part->endedBecause.empty() ? json() : json(part->endedBecause)}};
}

json shearStage(const lab::ShearStage& stage, bool planeStrain, StageReading& reading) {
    std::vector<double> e1, e3, ev, s1, s3, q, n, z, unb, inertial, rate, kinetic, agitation;
    for (const auto& r : stage.curve) {
        e1.push_back(r.axialStrain);
        e3.push_back(r.lateralStrain);
        ev.push_back(r.volumetricStrain);
        s1.push_back(r.sigma1Pa / kPa);
        s3.push_back(r.sigma3Pa / kPa);
        q.push_back(r.deviatorPa / kPa);
        n.push_back(r.porosity);
        z.push_back(r.coordinationNumber);
        unb.push_back(r.unbalancedForce);
        inertial.push_back(r.inertialNumber);
        rate.push_back(r.strainRate);
        kinetic.push_back(r.kineticElasticRatio);
        agitation.push_back(r.nonAffineKineticElasticRatio);
    }
    json out = {
        {kConfiningKPa, stage.confiningPa / kPa},
        {kStatus, stage.ok ? "ok" : "failed"},
        {kReason, stage.reason},
        {"strain_rate_per_s", stage.strainRate},
        {"min_strain_rate_per_s", stage.minStrainRate},
        {"rate_slowdowns", stage.slowdowns},
        {"peak_rate", peakRate(stage.peakRate)},
        {"max_inertial_number", stage.maxInertialNumber},
        {"max_kinetic_elastic_ratio", stage.maxKineticElasticRatio},
        {kIsotropic,
         {{kPorosity, stage.isotropicPorosity},
          {"coordination_number", stage.isotropicCoordinationNumber},
          {"steps", stage.isotropicSteps}}},
        {"shear_steps", stage.shearSteps},
        {"time_step_s", stage.timeStep},
        {"curve",
         {{"axial_strain", e1},
          {"lateral_strain", e3},
          {"volumetric_strain", ev},
          {"sigma1_kPa", s1},
          {"sigma3_kPa", s3},
          {"q_kPa", q},
          {"porosity", n},
          {"coordination_number", z},
          {"unbalanced_force", unb},
          {"inertial_number", inertial},
          {"strain_rate_per_s", rate},
          {"kinetic_elastic_ratio", kinetic},
          {"non_affine_kinetic_elastic_ratio", agitation}}},
    };
    // The measured peak, whatever the fits do: of σ1/σ3 with σ3 as the walls measure it (the
    // servo holds it within its tolerance, not exactly at σ_c), lightly smoothed.
    const auto measured = interp::measuredPeakFriction(e1, s1, s3, kMeasuredPeakHalfWindow);
    out[kMeasuredPeak] = nullptr;
    if (measured.ok)
        out[kMeasuredPeak] = {{"q_kPa", q[measured.index]},
                              {"axial_strain", measured.axialStrain},
                              {"stress_ratio", measured.stressRatio},
                              {kFrictionAngleDeg, measured.frictionDeg},
                              {"from",
                               "largest sigma1/sigma3 of the records, each the mean of the "
                               "records within +-0.25 % axial strain"}};
    json definitions = {
        {"friction_deg",
         {{"measured_peak", measured.ok ? json(measured.frictionDeg) : json(nullptr)},
          {"fitted_peak", nullptr},
          {"residual", nullptr}}},
        {"poisson", {{"initial", nullptr}, {"secant50", nullptr}, {"unload_reload", nullptr}}},
        {"E_MPa", {{"initial", nullptr}, {"E50", nullptr}, {"E_ur", nullptr}}}};
    if (stage.unloadReload) {
        const auto loop = unloadReloadReport(*stage.unloadReload, planeStrain);
        definitions["poisson"]["unload_reload"] = loop.value("poisson_ratio", json());
        definitions["E_MPa"]["E_ur"] = loop.value("E_ur_MPa", json());
        out["unload_reload"] = loop;
    }
    definitions["note"] = kDefinitionsNote;
    out["definitions"] = definitions;
    // What the readers read (result_fields.hpp) is always written: null until the curve gives it.
    for (const char* key :
         {kPeak, kResidual, kElasticity, kInitialModulusMPa, kSecantModulus50MPa, kPoissonRatio})
        out[key] = nullptr;
    if (stage.curve.size() < 6 || e1.back() <= 0) {
        out["interpretation_note"] = "too few points on the curve to fit the models";
        return out;
    }
    std::vector<double> qPa(q.size());
    for (std::size_t k = 0; k < q.size(); ++k)
        qPa[k] = q[k] * kPa;
    const auto deviator = interp::fitDeviatorCurve(e1, qPa);
    const auto volumetric = interp::fitVolumetricCurve(e1, ev);
    out["fits"] = {{"deviator", deviatorFit(deviator)},
                   {"volumetric", volumetricFit(volumetric, planeStrain)}};
    const auto& f = deviator.features;
    const double sigma3 = stage.confiningPa;
    // The initial tangent and dilatancy slope, read from the start of the curve itself.
    const double initialRange = interp::strainAtFractionOfPeak(e1, qPa, 0.3);
    const auto initialQ = interp::initialSlope(e1, qPa, initialRange);
    const auto initialV = interp::initialSlope(e1, ev, initialRange);
    const bool initialOk = initialQ.quality.ok && initialQ.slope > 0 && initialV.quality.ok;
    const double initialModulus = initialQ.slope;
    const double poisson = planeStrain ? interp::poissonRatioFromPlaneStrainSlope(initialV.slope)
                                       : interp::poissonRatioFromTriaxialSlope(initialV.slope);
    out["initial_slopes"] = {
        {"axial_strain_up_to", initialRange},
        {"points", initialQ.points},
        {"r2_q", finite(initialQ.quality.rSquared)},
        {"r2_volumetric", finite(initialV.quality.rSquared)},
        {"volumetric_slope", initialV.slope},
        {"note",
         "E_initial_MPa and poisson_ratio: tangents at the origin of q and of the "
         "volumetric strain, fitted (quadratic through the origin) over the points up "
         "to 30 % of the peak; the fitted models' own initial tangents are under fits"}};
    // E50: the secant of the records at half the fitted peak (the strain where they first reach
    // it, interpolated between the two around it). The fitted model's own secant is reported
    // beside it: fitted to the whole test, its start follows the records badly (at φ_μ 60°, 3 GPa
    // it read 22 % below them, over six study packings).
    const double strain50 = deviator.quality.ok && f.peakDeviatorPa > 0
                                ? interp::firstCrossing(e1, qPa, 0.5 * f.peakDeviatorPa)
                                : NAN;
    const double secant50Pa = strain50 > 0 ? 0.5 * f.peakDeviatorPa / strain50 : NAN;
    if (deviator.quality.ok && f.peakDeviatorPa > 0) {
        const auto friction = interp::mobilisedFriction(f, sigma3);
        out["definitions"]["friction_deg"]["fitted_peak"] = friction.peakDeg;
        out["definitions"]["friction_deg"]["residual"] = friction.residualDeg;
        out[kPeak] = {{"q_kPa", f.peakDeviatorPa / kPa},
                      {"axial_strain", f.strainAtPeak},
                      {kFrictionAngleDeg, friction.peakDeg},
                      {"from", "fitted deviator curve"}};
        out[kResidual] = {{"q_kPa", f.residualDeviatorPa / kPa},
                          {"axial_strain", e1.back()},
                          {"asymptote_q_kPa", f.asymptoticResidualPa / kPa},
                          {kFrictionAngleDeg, friction.residualDeg},
                          {"from", "fitted deviator curve at the largest strain"}};
        out[kInitialModulusMPa] = initialOk ? json(initialModulus / MPa) : json(nullptr);
        out[kSecantModulus50MPa] = finite(secant50Pa / MPa);
        reading = {true, sigma3, f.peakDeviatorPa, f.residualDeviatorPa,
                   initialOk ? initialModulus : f.initialTangentModulusPa};
    }
    const auto& v = volumetric.features;
    out[kPoissonRatio] = initialOk ? finite(poisson) : json(nullptr);
    out["dilates"] = volumetric.quality.ok && v.dilates;
    out[kDilatancyAngleDeg] =
        volumetric.quality.ok ? json(v.dilates ? v.dilatancyAngleDeg : 0.0) : json(nullptr);
    // ν_50: the volumetric secant at the strain of half the (fitted) peak, where E50 is read.
    if (deviator.quality.ok && f.peakDeviatorPa > 0) {
        const double slope50 = interp::secantSlope(e1, ev, strain50);
        const double poisson50 = planeStrain ? interp::poissonRatioFromPlaneStrainSlope(slope50)
                                             : interp::poissonRatioFromTriaxialSlope(slope50);
        const bool ok50 = poisson50 > -1 && poisson50 < 0.5;
        out["definitions"]["poisson"]["secant50"] = ok50 ? json(poisson50) : json(nullptr);
        out["secant50"] = {{"axial_strain", finite(strain50)},
                           {"modulus_MPa", finite(secant50Pa / MPa)},
                           {"fitted_curve_axial_strain", f.strainAtHalfPeak},
                           {"fitted_curve_modulus_MPa", f.secantModulus50Pa / MPa},
                           {"volumetric_slope", finite(slope50)},
                           {"poisson_ratio", ok50 ? json(poisson50) : json(nullptr)}};
        // ν50 and E50 (converted with it) are null together; a calibration or a scatter table
        // that meets the null must be able to say why (on dense rough grains the sample already
        // dilates at half the peak faster than an isotropic elastic solid can).
        if (!(strain50 > 0)) {
            out["secant50"]["reason_code"] = "secant50_not_reached";
            out["secant50"]["message"] = "the records never reach half the fitted peak";
        } else if (!ok50) {
            std::ostringstream why;
            why << "the volumetric secant " << slope50
                << " at half the peak gives nu = " << poisson50
                << ", outside (-1, 0.5): the sample "
                << (poisson50 >= 0.5 ? "already dilates" : "contracts") << " there faster than "
                << "an isotropic elastic solid can";
            out["secant50"]["reason_code"] = "secant50_not_isotropic";
            out["secant50"]["message"] = why.str();
        }
        const double nu = ok50 ? poisson50 : NAN;
        out["definitions"]["E_MPa"]["E50"] =
            finite(secant50Pa * (planeStrain ? 1 - nu * nu : 1.0) / MPa);
    }
    if (initialOk) out["definitions"]["poisson"]["initial"] = finite(poisson);
    if (initialOk) {
        json elasticity;
        if (planeStrain) {
            const auto soil =
                interp::elasticityFromBiaxialSlopes(initialModulus, -poisson / (1 - poisson));
            const double e50 = deviator.quality.ok ? secant50Pa * (1 - poisson * poisson) : NAN;
            out["definitions"]["E_MPa"]["initial"] = finite(soil.youngModulusPa / MPa);
            elasticity = {{kYoungModulusMPa, finite(soil.youngModulusPa / MPa)},
                          {kYoungModulus50MPa, finite(e50 / MPa)},
                          {kPoissonRatio, finite(soil.poissonRatio)},
                          {"plane_strain_modulus_MPa", initialModulus / MPa},
                          {"oedometric_modulus_MPa", finite(soil.oedometricModulusPa / MPa)},
                          {"ok", soil.ok},
                          {"note",
                           "E_initial_MPa and E50_MPa are slopes of q against e1 in plane "
                           "strain, E/(1 - nu^2) for an elastic soil; young_modulus_MPa and "
                           "young_modulus_50_MPa are the soil's E (initial tangent and secant at "
                           "half the peak), with nu from de3/de1 = -nu/(1 - nu), the initial "
                           "slope (1 - 2 nu)/(1 - nu) of the volumetric curve"}};
            if (!soil.ok) elasticity["message"] = soil.message;
        } else {
            out["definitions"]["E_MPa"]["initial"] = initialModulus / MPa;
            elasticity = {
                {kYoungModulusMPa, initialModulus / MPa},
                {kYoungModulus50MPa, deviator.quality.ok ? finite(secant50Pa / MPa) : json()},
                {kPoissonRatio, finite(poisson)},
                {"note",
                 "triaxial: E is the initial slope dq/de1, nu from the initial "
                 "slope 1 - 2 nu of the volumetric curve"}};
        }
        out[kElasticity] = elasticity;
    }
    return out;
}

json envelope(const std::vector<double>& sigma3, const std::vector<double>& sigma1) {
    if (sigma3.empty()) return nullptr;
    const auto e = interp::fitMohrCoulomb(sigma3, sigma1);
    return {{kFrictionAngleDeg, finite(e.frictionAngleDeg)},
            {"cohesion_kPa", finite(e.cohesionPa / kPa)},
            {"r2", finite(e.quality.rSquared)},
            {"tests", sigma3.size()},
            {"from_single_test", e.fromSingleTest},
            {"cohesion_assumed_zero", e.cohesionAssumedZero},
            {"quality", quality(e.quality)}};
}

}  // namespace

json packingReport(const lab::Packing& packing, const std::string& source) {
    const int dim = packing.mode == lab::Mode::PlaneStrain ? 2 : 3;
    json box = json::array();
    for (int a = 0; a < dim; ++a)
        box.push_back(packing.box.extent(a) * 1e3);
    json trials = json::array();
    for (const auto& t : packing.trials)
        trials.push_back(
            {{"generation_friction_deg", degrees(t.friction)}, {"porosity", t.porosity}});
    return {{"particles", packing.size()},
            {"porosity", packing.porosity},
            {"target_porosity", finite(packing.targetPorosity)},
            {"target_relative_density", finite(packing.targetRelativeDensity)},
            {"relative_density", finite(packing.relativeDensity())},
            {"densest_porosity", finite(packing.densestPorosity)},
            {"loosest_porosity", finite(packing.loosestPorosity)},
            {"porosity_tolerance", finite(packing.porosityTolerance)},
            {"generation_friction_deg", finite(degrees(packing.generationFriction))},
            {"generation_friction_searched", packing.frictionSearched},
            {"generation_trials", trials},
            {"coordination_number", finite(packing.coordinationNumber)},
            {"stress_kPa", packing.stressPa / kPa},
            {"mean_diameter_mm", packing.meanDiameter() * 1e3},
            {"box_mm", box},
            {"source", source}};
}

json oedometerReport(const lab::OedometerResult& result) {
    json stages = json::array();
    std::vector<double> stress, strain, voidRatio, lateral, overlap;
    double highest = 0;
    std::vector<std::size_t> loading;  // the virgin / loading envelope, strictly increasing
    for (std::size_t k = 0; k < result.stages.size(); ++k) {
        const auto& s = result.stages[k];
        stages.push_back({{"stress_kPa", s.verticalStressPa / kPa},
                          {"goal_kPa", s.goalStressPa / kPa},
                          {"strain", s.strain},
                          {kVoidRatio, s.voidRatio},
                          {"void_ratio_from_strain", s.voidRatioFromStrain},
                          {"lateral_stress_kPa", s.lateralStressPa / kPa},
                          {"K0", s.lateralStressPa / s.verticalStressPa},
                          {"porosity", s.porosity},
                          {"coordination_number", s.coordinationNumber},
                          {"mechanical_coordination_number", s.mechanicalCoordinationNumber},
                          {"mean_overlap_ratio", s.meanOverlapRatio},
                          {"unbalanced_force", s.unbalancedForce},
                          {"unloading", s.unloading},
                          {"steps", s.steps},
                          {"soft_grains", false}});
        if (s.goalStressPa > highest * (1 + 1e-9)) {
            highest = s.goalStressPa;
            loading.push_back(k);
        }
    }
    for (const auto k : loading) {
        const auto& s = result.stages[k];
        stress.push_back(s.verticalStressPa);
        strain.push_back(s.strain);
        voidRatio.push_back(s.voidRatio);
        lateral.push_back(s.lateralStressPa);
        overlap.push_back(s.meanOverlapRatio);
    }
    json out = {{kStages, stages}};
    for (const char* key : {kKappa, kLambda, kPreconsolidationKPa, kPreconsolidationFromStrainKPa})
        out[key] = nullptr;
    // Every stage flagged where the void ratio is ≤ 0 or the overlap beyond 1 % of the radius.
    std::vector<double> allStress, allVoid, allOverlap;
    for (const auto& s : result.stages) {
        allStress.push_back(s.verticalStressPa);
        allVoid.push_back(s.voidRatio);
        allOverlap.push_back(s.meanOverlapRatio);
    }
    json warnings = json::array();
    if (!allStress.empty()) {
        for (const auto& flag : interp::flagSoftGrains(allStress, allVoid, allOverlap)) {
            out[kStages][flag.stage]["soft_grains"] = true;
            warnings.push_back(flag.message);
        }
    }
    out["soft_grain_warnings"] = warnings;
    const bool increasing = [&] {
        for (std::size_t k = 1; k < stress.size(); ++k)
            if (!(stress[k] > stress[k - 1])) return false;
        return true;
    }();
    if (stress.size() < 5 || !increasing) {
        out["interpretation_note"] = "too few loading stages to read compression indices";
        return out;
    }
    const auto r = interp::interpretOedometer({stress, strain, voidRatio, lateral, overlap});
    auto index = [](double v) { return finite(v); };
    out[kKappa] = index(r.voidRatioIndices.recompressionIndex);
    out[kLambda] = index(r.voidRatioIndices.virginCompressionIndex);
    out["kappa_strain"] = index(r.strainIndices.recompressionIndex);
    out["lambda_strain"] = index(r.strainIndices.virginCompressionIndex);
    out["indices_note"] =
        "kappa and lambda per log10 of stress, from the nominal void ratio while it is positive; "
        "the _strain indices from the vertical strain (reliable with soft grains)";
    out[kPreconsolidationKPa] =
        r.preconsolidationFromVoidRatio.ok
            ? finite(r.preconsolidationFromVoidRatio.preconsolidationStressPa / kPa)
            : json(nullptr);
    out[kPreconsolidationFromStrainKPa] =
        r.preconsolidationFromStrain.ok
            ? finite(r.preconsolidationFromStrain.preconsolidationStressPa / kPa)
            : json(nullptr);
    json moduli = json::array();
    for (const auto& m : r.moduli)
        moduli.push_back({{"stress_kPa", m.stressPa / kPa}, {"E_oed_MPa", m.modulusPa / MPa}});
    out["E_oed"] = moduli;
    out["janbu"] = {{"K", finite(r.modulusLaw.modulusNumber)},
                    {"n", finite(r.modulusLaw.stressExponent)},
                    {"r2", finite(r.modulusLaw.quality.rSquared)},
                    {"p_a_kPa", r.modulusLaw.atmosphericPressurePa / kPa},
                    {"law", "E_oed / p_a = K (sigma / p_a)^n"}};
    // Unload–reload: κ from the first branch back down (the loop's top and the stages after it).
    std::vector<double> logStress, unloadVoid;
    for (std::size_t k = 1; k < result.stages.size(); ++k) {
        if (!result.stages[k].unloading) {
            if (!logStress.empty()) break;
            continue;
        }
        if (logStress.empty()) {
            logStress.push_back(std::log10(result.stages[k - 1].verticalStressPa));
            unloadVoid.push_back(result.stages[k - 1].voidRatio);
        }
        logStress.push_back(std::log10(result.stages[k].verticalStressPa));
        unloadVoid.push_back(result.stages[k].voidRatio);
    }
    if (logStress.size() >= 2) {
        const auto line = interp::fitLine(logStress, unloadVoid);
        out["kappa_unload"] = finite(-line.slope);
    }
    return out;
}

json shearReport(const lab::ShearTestResult& result, bool planeStrain) {
    json stages = json::array();
    std::vector<double> peakS3, peakS1, residualS1, residualS3, stresses, moduli;
    for (const auto& stage : result.stages) {
        StageReading reading;
        stages.push_back(shearStage(stage, planeStrain, reading));
        if (!reading.ok) continue;
        peakS3.push_back(reading.confiningPa);
        peakS1.push_back(reading.confiningPa + reading.peakPa);
        residualS3.push_back(reading.confiningPa);
        residualS1.push_back(reading.confiningPa + std::max(reading.residualPa, 0.0));
        stresses.push_back(reading.confiningPa);
        moduli.push_back(reading.initialModulusPa);
    }
    json out = {
        {kStages, stages},
        {"envelope",
         {{"peak", envelope(peakS3, peakS1)}, {"residual", envelope(residualS3, residualS1)}}}};
    if (stresses.size() >= 2) {
        const auto j = interp::fitJanbu(stresses, moduli);
        out["janbu"] = {{"K", finite(j.modulusNumber)},
                        {"n", finite(j.stressExponent)},
                        {"r2", finite(j.quality.rSquared)},
                        {"p_a_kPa", j.atmosphericPressurePa / kPa},
                        {"law", "E_initial / p_a = K (sigma_c / p_a)^n"}};
    } else {
        out["janbu"] = nullptr;
    }
    return out;
}

}  // namespace graincal::lab::detail
