#include "command_files.hpp"
#include "commands.hpp"
#include "graincal/lab/outputs.hpp"
#include "graincal/lab/progress_printer.hpp"
#include "graincal/lab/runner.hpp"
#include "graincal/lab/stored_packings.hpp"
#include "graincal/store/store.hpp"
#include "subcommand.hpp"

#include <iostream>

namespace graincal::cli {

namespace {

struct RunOptions {
    std::string spec;
    std::string out;
    std::string csv;
    std::string vtk;
    std::vector<double> vtkStrains;
    std::string database = "data/graincal.sqlite";
    bool noCache = false;
};

int run(const RunOptions& options) {
    nlohmann::json given, canonical;
    try {
        given = readJsonFile(options.spec);
        canonical = lab::canonicalLabSpec(given);
    } catch (const contract::SpecError& e) {
        std::cerr << "graincal run: bad spec at " << e.field() << ": " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "graincal run: " << e.what() << "\n";
        return 2;
    }

    lab::LabHooks hooks;
    lab::ProgressPrinter printer;
    hooks.progress = [&](const lab::LabProgress& p) { printer(p); };
    std::unique_ptr<db::Store> store;
    if (!options.noCache) {
        store = std::make_unique<db::Store>(options.database);
        lab::usePackingStore(hooks, *store);
    }
    std::vector<std::filesystem::path> files;
    if (!options.vtk.empty()) {
        hooks.snapshot = [&](const lab::Snapshot& s) {
            for (auto& f : lab::writeVtkSnapshot(s, options.vtk))
                files.push_back(f);
        };
        hooks.snapshotStrains = options.vtkStrains;
        if (hooks.snapshotStrains.empty() && canonical.contains("axial_strain_max")) {
            const double max = canonical["axial_strain_max"];
            hooks.snapshotStrains = {0.0, 0.5 * max, max};
        }
    }

    // The spec as given: its numerics.threads, which the canonical form leaves out.
    const auto result = lab::runLab(given, hooks);
    printer.done();
    if (!options.csv.empty())
        for (auto& f : lab::writeCurvesCsv(result, options.csv))
            files.push_back(f);
    if (!writeJsonFile(options.out, result)) {
        std::cerr << "graincal run: cannot write " << options.out << "\n";
        return 1;
    }
    if (!options.out.empty()) files.insert(files.begin(), options.out);
    for (const auto& f : files)
        std::cerr << "wrote " << f.string() << "\n";
    const std::string status = result["status"];
    std::cerr << "graincal run: " << status << " in " << result["wall_seconds"].get<double>()
              << " s";
    if (status != "ok") std::cerr << ": " << result["reason"].get<std::string>();
    std::cerr << "\n";
    return status == "ok" ? 0 : 1;
}

}  // namespace

void addRunCommand(CLI::App& app, int& exitCode) {
    const auto [command, options] = addSubcommand<RunOptions>(
        app, exitCode, "run",
        "Run a virtual laboratory test from a JSON spec (packing, oedometer, biaxial, "
        "triaxial); the result is JSON on stdout or --out",
        run);
    command->add_option("spec", options->spec, "The spec file (JSON), or - for stdin")->required();
    command->add_option("--out", options->out, "Write the result JSON here");
    command->add_option("--csv", options->csv, "Write the curves as CSV files into this folder");
    command->add_option("--vtk", options->vtk,
                        "Write grain snapshots (VTK, for ParaView) into this folder");
    command
        ->add_option("--vtk-strains", options->vtkStrains,
                     "Axial strains of the shear snapshots (default: 0, half and full)")
        ->delimiter(',');
    command->add_option("--db", options->database, "SQLite store that caches packings")
        ->capture_default_str();
    command->add_flag("--no-cache", options->noCache, "Always generate the packing");
}

}  // namespace graincal::cli
