// graincal bench --lab: the two runs of the study at full size, through runLab as a client's
// spec would go, summarised by the declared result fields.
#include "graincal/bench/study_lab_bench.hpp"
#include "graincal/contract/result_fields.hpp"
#include "graincal/lab/progress_printer.hpp"
#include "graincal/lab/runner.hpp"
#include "graincal/lab/stored_packings.hpp"
#include "graincal/store/store.hpp"

namespace graincal::bench {

namespace {

using nlohmann::json;

json labRun(const json& spec, db::Store* store, bool quiet) {
    lab::LabHooks hooks;
    if (store) lab::usePackingStore(hooks, *store);
    lab::ProgressPrinter printer;
    if (!quiet) hooks.progress = [&](const lab::LabProgress& p) { printer(p); };
    const auto result = lab::runLab(lab::canonicalLabSpec(spec), hooks);
    printer.done();
    return result;
}

json biaxialSummary(const json& result) {
    namespace field = contract::result::stage;
    const auto& stage = contract::result::read(result, {contract::result::kStages}).at(0);
    auto read = [&](const contract::result::Field& f) {
        return contract::result::read(stage, f, "/stages/0");
    };
    return {{"status", result["status"]},
            {"wall_seconds", result["wall_seconds"]},
            {"particles", result["packing"]["particles"]},
            {"peak_friction_deg", read(field::peakFrictionDeg)},
            {"measured_peak_friction_deg", read(field::measuredPeakFrictionDeg)},
            {"E_initial_MPa", read(field::initialModulusMPa)},
            {"E50_MPa", read(field::secantModulus50MPa)},
            {"poisson_ratio", read(field::poissonRatio)},
            {"max_inertial_number", stage["max_inertial_number"]},
            {"strain_rate_per_s", stage["strain_rate_per_s"]},
            {"steps", stage["shear_steps"].get<std::int64_t>() +
                          stage["isotropic"]["steps"].get<std::int64_t>()}};
}

json oedometerSummary(const json& result) {
    namespace measured = contract::result::oedometer;
    return {{"status", result["status"]},
            {"reason", result["reason"]},
            {"wall_seconds", result["wall_seconds"]},
            {"stages", result["stages"].size()},
            {"kappa", contract::result::read(result, measured::kappa)},
            {"lambda", contract::result::read(result, measured::lambda)},
            {"preconsolidation_kPa", contract::result::read(result, measured::preconsolidationKPa)},
            {"preconsolidation_from_strain_kPa",
             contract::result::read(result, measured::preconsolidationFromStrainKPa)},
            {"void_ratio_1kPa", result["stages"][0]["void_ratio"]}};
}

}  // namespace

json studyLabBench(db::Store* store, bool quiet) {
    const json biaxial = {
        {"test", "biaxial"}, {"material", {{"friction_deg", 30}}}, {"confining_kPa", {100}}};
    const json oedometer = {{"test", "oedometer"}, {"material", {{"friction_deg", 30}}}};
    json out;
    out["biaxial"] = biaxialSummary(labRun(biaxial, store, quiet));
    out["biaxial"]["study"] =
        "phi_peak ~ 29 deg at phi_micro 30 deg (eq. 4.17); E_i 18.5 MPa at 100 kPa (Table 4.5)";
    out["oedometer"] = oedometerSummary(labRun(oedometer, store, quiet));
    out["oedometer"]["study"] =
        "kappa 0.0006-0.0022, lambda 0.02-0.08, sigma_p 2.6-7.1 MPa; Yade e = 0.193 at 1 kPa, "
        "0.067 at 4 MPa, -0.007 at 8 MPa";
    return out;
}

}  // namespace graincal::bench
