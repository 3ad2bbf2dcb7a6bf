// graincal bench: the engine's speed on the beds people time, and the laboratory's full-size runs.
//  - default: a ~3200-grain plane-strain packing of the study's grading at 100 kPa, and ~3200
//    spheres of 1.2 mm settled under gravity in a 30 x 30 mm box (the bed a LIGGGHTS user would
//    time); a fixed number of steps after a warm-up, on one thread.
//  - --lab: the study-sized biaxial test (phi 30 deg, 100 kPa, 25 % strain, I <= 1e-3) and the
//    oedometer to 32768 kPa, timed, with the friction angle and moduli they give.
//  - --quasi-static: the adaptive shear's peak against a run four times slower at φ_μ 30°, 60°,
//    89° over packings (quasi_static_bench.cpp).
//  - --calibration: calibrate study-sized samples to phi 32 deg, E50 20 MPa at 100 kPa, nu 0.3
//    with a cold cache (a new store), then again with the warm one.
//  - --recovery: calibrations to targets made by one DEM test at known parameters
//    (recovery_bench.cpp).
//  - --scatter: each target quantity's scatter between packings under each definition
//    (scatter_bench.cpp).
//  - --scheduling: what the worker pool costs per run, on threads or under mpirun on ranks
//    (scheduling_bench.cpp).
// It prints figures and asserts nothing about speed.
#include "graincal/bench/bench_command.hpp"
#include "graincal/contract/result_fields.hpp"
#include "graincal/jobs/laboratory.hpp"
#include "graincal/jobs/studies.hpp"
#include "graincal/lab/progress_printer.hpp"
#include "graincal/lab/runner.hpp"
#include "graincal/lab/sample.hpp"
#include "graincal/lab/shear_test_setup.hpp"
#include "graincal/lab/stored_packings.hpp"
#include "graincal/store/store.hpp"
#include "quasi_static_bench.hpp"
#include "recovery_bench.hpp"
#include "scatter_bench.hpp"
#include "scheduling_bench.hpp"

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>
#include <thread>

namespace graincal::cli {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct BenchOptions {
    bool json = false;
    bool lab = false;
    bool quasiStatic = false;
    bool calibration = false;
    bool recovery = false;
    bool scatter = false;
    int seeds = 4;
    std::string points = "30/800,45/800,60/3000";
    int workers = 1;
    QuasiStaticBenchOptions quasiStaticRuns;
    std::string frictions = "30,60,89";
    bool scheduling = false;
    int runs = 500;
    std::int64_t steps = 20000;
    std::int64_t warmup = 2000;
    std::string only;
    std::string database = "data/graincal.sqlite";
};

double peakResidentMegabytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0;
}

template <int D>
json timeSteps(Simulation<D>& sim, std::int64_t warmup, std::int64_t steps) {
    sim.run(warmup);
    const auto rebuildsBefore = sim.verletRebuilds();
    double contactSum = 0.0;
    std::int64_t samples = 0;
    const std::int64_t chunk = std::max<std::int64_t>(1, steps / 20);
    const auto start = Clock::now();
    for (std::int64_t done = 0; done < steps; done += chunk) {
        sim.run(std::min(chunk, steps - done));
        std::size_t touching = 0;
        for (const auto& c : sim.pairContacts())
            touching += c.touching();
        for (const auto& c : sim.wallContacts())
            touching += c.touching();
        contactSum += double(touching);
        ++samples;
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    const double contacts = contactSum / double(samples);
    const double n = double(sim.particleCount());
    const auto state = sim.summary();
    return {{"particles", sim.particleCount()},
            {"steps", steps},
            {"wall_seconds", seconds},
            {"particle_steps_per_s", n * double(steps) / seconds},
            {"ns_per_contact", seconds * 1e9 / (contacts * double(steps))},
            {"contacts_per_particle", state.coordinationNumber},
            {"verlet_entries_per_particle", double(sim.pairContacts().size()) / n},
            {"verlet_rebuilds", sim.verletRebuilds() - rebuildsBefore},
            {"dt_s", sim.timeStep()},
            {"failed", sim.failed()},
            {"peak_rss_mb", peakResidentMegabytes()}};
}

service::LabHooks packingCache(db::Store* store) {
    service::LabHooks hooks;
    if (store) service::usePackingStore(hooks, *store);
    return hooks;
}

json planeStrainBench(const BenchOptions& options, db::Store* store) {
    const auto setup = service::shearTestSetup({{"test", "biaxial"}}, packingCache(store));
    auto sample = lab::buildSample<2>(setup.packing, setup.conditions, Eigen::Vector2d::Zero());
    for (int a = 0; a < 2; ++a) {
        sample.sim.setWallStressGoal(sample.lower[a], 100e3);
        sample.sim.setWallStressGoal(sample.upper[a], 100e3);
    }
    const auto settled = lab::settle(sample, 0.01, 0.01, 2'000'000, {});
    json figures = timeSteps(sample.sim, options.warmup, options.steps);
    figures["setup"] = "study grading, n = 0.16, phi 30 deg, E 800 MPa, 100 kPa isotropic";
    figures["packing"] = setup.packingSource;
    figures["settled_at_100kPa"] = settled.reached;
    return figures;
}

json threeDBench(const BenchOptions& options) {
    SimulationSettings<3> settings;
    settings.gravity = {0, 0, -9.81};
    Simulation<3> sim(settings);
    Material grains;  // E 800 MPa, ν 0.25, e 0.5, ρ 2600
    grains.frictionAngle = radians(30);
    const int mat = sim.addMaterial(grains);
    const int wallMat = sim.addMaterial(grains);
    const double side = 0.03, d = 1.2e-3, pitch = 1.3e-3;
    const int perRow = int(side / pitch);
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> jitter(-0.04e-3, 0.04e-3);
    for (int k = 0; k < 3200; ++k) {
        const int layer = k / (perRow * perRow), inLayer = k % (perRow * perRow);
        sim.addParticle({pitch * (0.5 + inLayer % perRow) + jitter(random),
                         pitch * (0.5 + inLayer / perRow) + jitter(random), pitch * (0.5 + layer)},
                        0.5 * d, mat);
    }
    for (int a = 0; a < 2; ++a) {
        sim.addWall(a, WallSide::Lower, 0.0, wallMat);
        sim.addWall(a, WallSide::Upper, side, wallMat);
    }
    sim.addWall(2, WallSide::Lower, 0.0, wallMat);
    // Settle: until the bed is still (kinetic energy below a millionth of its weight x height).
    const double weight = 3200 * grains.density * M_PI / 6 * d * d * d * 9.81;
    for (int k = 0; k < 400; ++k) {
        sim.run(1000);
        if (sim.kineticEnergy() < 1e-6 * weight * d) break;
    }
    json figures = timeSteps(sim, options.warmup, options.steps);
    figures["setup"] =
        "3200 spheres of 1.2 mm settled under gravity in a 30 x 30 mm box, E 800 MPa, nu 0.25, "
        "e 0.5, phi 30 deg";
    return figures;
}

json labRun(const json& spec, db::Store* store, bool quiet) {
    auto hooks = packingCache(store);
    ProgressPrinter printer;
    if (!quiet) hooks.progress = [&](const service::LabProgress& p) { printer(p); };
    const auto result = service::runLab(service::canonicalLabSpec(spec), hooks);
    printer.done();
    return result;
}

json biaxialSummary(const json& result) {
    namespace field = service::result::stage;
    const auto& stage = service::result::read(result, {service::result::kStages}).at(0);
    auto read = [&](const service::result::Field& f) {
        return service::result::read(stage, f, "/stages/0");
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

json calibrationBench(const BenchOptions& options) {
    const json request = {
        {"targets",
         {{"friction_deg", 32},
          {"E_MPa", 20},
          {"E_definition", "E50"},
          {"reference_confining_kPa", 100},
          {"poisson", 0.3}}},
        {"tolerances", {{"friction_deg", 1}, {"E_relative", 0.1}, {"poisson", 0.05}}},
        {"sample", {{"width_mm", 50}, {"height_mm", 100}, {"porosity", 0.16}}},
        {"bounds", {{"friction_deg", {0, 89}}, {"E_MPa", {10, 100000}}}},
        {"budget", {{"max_runs", 60}, {"max_minutes", 15}, {"replicates", 3}}}};
    const auto plan = service::readCalibrationSpec(request);
    const auto folder = std::filesystem::temp_directory_path() /
                        ("graincal-bench-" + std::to_string(std::random_device{}()));
    json out;
    {
        db::Store store(folder / "store.sqlite");
        const auto laboratory = server::serviceLaboratory();
        const int workers = int(std::max(1u, std::thread::hardware_concurrency()));
        auto broker = server::RunBroker::withOwnWorkers(store, laboratory, workers);
        server::StudyHooks hooks;
        if (!options.json)
            hooks.progress = [](const json& p) { std::cerr << "  " << p.dump() << "\n"; };
        for (const char* cache : {"cold", "warm"}) {
            const auto start = Clock::now();
            const auto record = store.createCalibration(plan.canonical.dump());
            const auto answer = server::runCalibration(*broker, record.id, plan, hooks);
            const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
            out[cache] = {{"wall_seconds", seconds},
                          {"status", answer["status"]},
                          {"runs_used", answer["runs_used"]},
                          {"runs_from_cache", answer["runs_from_cache"]},
                          {"parameters", answer["parameters"]},
                          {"verified", answer["verified"]},
                          {"scatter", answer["scatter"]},
                          {"within_tolerance", answer["within_tolerance"]},
                          {"verdicts", answer["verdicts"]},
                          {"intervals", answer["intervals"]},
                          {"explanation", answer["explanation"]}};
        }
        out["workers"] = workers;
    }
    std::filesystem::remove_all(folder);
    return out;
}

int bench(const BenchOptions& options) {
    if (options.scheduling) {
        const auto figures = schedulingBench(options.runs, options.workers);
        if (figures) std::cout << (options.json ? figures->dump(2) : figures->dump()) << "\n";
        return 0;
    }
    std::unique_ptr<db::Store> store;
    if (!options.database.empty()) store = std::make_unique<db::Store>(options.database);
    json out = json::object();
    const bool quiet = options.json;
    if (options.lab) {
        const json biaxial = {
            {"test", "biaxial"}, {"material", {{"friction_deg", 30}}}, {"confining_kPa", {100}}};
        const json oedometer = {{"test", "oedometer"}, {"material", {{"friction_deg", 30}}}};
        const auto b = labRun(biaxial, store.get(), quiet);
        out["biaxial"] = biaxialSummary(b);
        out["biaxial"]["study"] =
            "phi_peak ~ 29 deg at phi_micro 30 deg (eq. 4.17); E_i 18.5 MPa "
            "at 100 kPa (Table 4.5)";
        const auto o = labRun(oedometer, store.get(), quiet);
        namespace measured = service::result::oedometer;
        out["oedometer"] = {
            {"status", o["status"]},
            {"reason", o["reason"]},
            {"wall_seconds", o["wall_seconds"]},
            {"stages", o["stages"].size()},
            {"kappa", service::result::read(o, measured::kappa)},
            {"lambda", service::result::read(o, measured::lambda)},
            {"preconsolidation_kPa", service::result::read(o, measured::preconsolidationKPa)},
            {"preconsolidation_from_strain_kPa",
             service::result::read(o, measured::preconsolidationFromStrainKPa)},
            {"void_ratio_1kPa", o["stages"][0]["void_ratio"]},
            {"study",
             "kappa 0.0006-0.0022, lambda 0.02-0.08, sigma_p 2.6-7.1 MPa; "
             "Yade e = 0.193 at 1 kPa, 0.067 at 4 MPa, -0.007 at 8 MPa"}};
    } else if (options.calibration) {
        out["calibration"] = calibrationBench(options);
    } else if (options.recovery) {
        out["recovery"] = recoveryBench(options.json);
    } else if (options.scatter) {
        out["scatter"] = scatterBench(
            {options.seeds, parseScatterPoints(options.points), options.workers, options.json},
            store.get());
    } else if (options.quasiStatic) {
        auto qs = options.quasiStaticRuns;
        qs.frictionsDeg = parseFrictions(options.frictions);
        qs.quiet = quiet;
        out["quasi_static"] = quasiStaticBench(qs, store.get());
    } else {
        if (options.only.empty() || options.only == "plane_strain")
            out["plane_strain"] = planeStrainBench(options, store.get());
        if (options.only.empty() || options.only == "3d") out["3d"] = threeDBench(options);
    }
    out["engine_version"] = service::engineVersion();
    out["interpretation_version"] = service::interpretationVersion();
    if (options.json) {
        std::cout << out.dump(2) << "\n";
        return 0;
    }
    for (const auto& [name, figures] : out.items()) {
        if (!figures.is_object()) {
            std::cout << name << ": " << figures << "\n";
            continue;
        }
        std::cout << name << "\n";
        for (const auto& [key, value] : figures.items())
            std::cout << "  " << std::left << std::setw(28) << key << " " << value << "\n";
    }
    return 0;
}

}  // namespace

void addBenchCommand(CLI::App& app, int& exitCode) {
    auto options = std::make_shared<BenchOptions>();
    auto* command = app.add_subcommand(
        "bench",
        "Time the engine (particle-steps per second, ns per contact) and the full-size "
        "laboratory runs; prints figures, asserts nothing");
    command->add_flag("--json", options->json, "Print the figures as one JSON object");
    command->add_flag("--lab", options->lab,
                      "Time the study-sized biaxial test and the oedometer instead");
    command->add_flag("--quasi-static", options->quasiStatic,
                      "The adaptive shear's peak friction against a run four times slower, per "
                      "phi_mu, over packings");
    command->add_option("--frictions", options->frictions, "--quasi-static: phi_mu, deg")
        ->capture_default_str();
    command
        ->add_option("--packings", options->quasiStaticRuns.packings,
                     "--quasi-static: packings (seeds 1..N) per phi_mu")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    command->add_option("--width-mm", options->quasiStaticRuns.widthMm, "--quasi-static: sample")
        ->capture_default_str();
    command->add_option("--height-mm", options->quasiStaticRuns.heightMm, "--quasi-static: sample")
        ->capture_default_str();
    command
        ->add_option("--strain", options->quasiStaticRuns.axialStrainMax,
                     "--quasi-static: axial strain to shear to")
        ->check(CLI::Range(0.01, 0.6))
        ->capture_default_str();
    command->add_option("--porosity", options->quasiStaticRuns.porosity, "--quasi-static: sample")
        ->capture_default_str();
    command
        ->add_option("--kinetic-elastic-max", options->quasiStaticRuns.kineticElasticMax,
                     "--quasi-static: the adaptive runs' kinetic_elastic_max (0: null)")
        ->capture_default_str();
    command
        ->add_option("--stress-drop-max", options->quasiStaticRuns.stressDropMax,
                     "--quasi-static: the adaptive runs' stress_drop_max (0: null)")
        ->capture_default_str();
    command->add_flag("--calibration", options->calibration,
                      "Calibrate study-sized samples to phi 32, E50 20 MPa, nu 0.3: cold, then "
                      "warm cache");
    command->add_flag("--recovery", options->recovery,
                      "Calibrate from cold stores to targets made by one DEM test at six known "
                      "(phi_mu, E_p); is each truth inside its 90 % interval?");
    command->add_flag("--scheduling", options->scheduling,
                      "The worker pool's cost per run, with runs that do nothing (under mpirun: "
                      "on the ranks)");
    command->add_option("--runs", options->runs, "--scheduling: how many runs")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    command->add_flag("--scatter", options->scatter,
                      "Scatter between packings (seeds) of each target quantity under each "
                      "definition, at study size");
    command->add_option("--seeds", options->seeds, "--scatter: packings per point")
        ->check(CLI::Range(2, 100))
        ->capture_default_str();
    command->add_option("--points", options->points, "--scatter: phi_deg/E_MPa, comma separated")
        ->capture_default_str();
    command
        ->add_option("--workers", options->workers,
                     "--scatter: runs at a time; --scheduling: workers per rank")
        ->check(CLI::Range(1, 64))
        ->capture_default_str();
    command->add_option("--steps", options->steps, "Timed steps")->capture_default_str();
    command->add_option("--warmup", options->warmup, "Steps before timing")->capture_default_str();
    command->add_option("--only", options->only, "plane_strain or 3d")
        ->check(CLI::IsMember({"plane_strain", "3d"}));
    command
        ->add_option("--db", options->database, "SQLite store that caches packings (empty: none)")
        ->capture_default_str();
    command->callback([options, &exitCode] { exitCode = bench(*options); });
}

}  // namespace graincal::cli
