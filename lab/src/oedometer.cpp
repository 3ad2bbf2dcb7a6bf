#include "graincal/lab/oedometer.hpp"

#include "graincal/lab/sample.hpp"

#include <cmath>
#include <sstream>

namespace graincal::lab {

std::vector<double> OedometerSpec::studyStages() {
    std::vector<double> stages;
    for (double s = 1e3; s <= 32768e3 * 1.0001; s *= 2)
        stages.push_back(s);
    return stages;
}

void OedometerSpec::addUnloadReload(double fromPa, double toPa) {
    if (!(toPa > 0 && toPa < fromPa))
        throw InvalidParameter("unload_reload.to_kPa", "(0, from_kPa)", toPa * 1e-3);
    std::vector<double> stages;
    bool inserted = false;
    for (const double s : stagesPa) {
        stages.push_back(s);
        if (inserted || std::abs(s / fromPa - 1) > 1e-9) continue;
        std::vector<double> down;
        for (double u = fromPa / 2; u > toPa * (1 + 1e-9); u /= 2)
            down.push_back(u);
        down.push_back(toPa);
        for (const double u : down)
            stages.push_back(u);
        for (auto it = down.rbegin() + 1; it != down.rend(); ++it)
            stages.push_back(*it);
        stages.push_back(fromPa);
        inserted = true;
    }
    if (!inserted)
        throw InvalidParameter("unload_reload.from_kPa", "one of the stages", fromPa * 1e-3);
    stagesPa = stages;
}

void OedometerSpec::validate() const {
    conditions.validate();
    validateStresses(stagesPa, "stages_kPa", "at least one stage");
}

namespace {

template <int D>
OedometerResult run(const Packing& packing, const OedometerSpec& spec, const RunControl& control,
                    const SnapshotSink& snapshots) {
    auto sample = buildSample<D>(packing, spec.conditions, Space<D>::zero());
    auto& sim = sample.sim;
    constexpr int axial = D - 1;
    for (int a = 0; a < D; ++a) {
        sim.fixWall(sample.lower[a]);
        sim.fixWall(sample.upper[a]);
    }
    const double meanDiameter = packing.meanDiameter();
    OedometerResult result;
    double firstHeight = 0.0, firstVoidRatio = 0.0, previousGoal = 0.0;
    const std::size_t count = spec.stagesPa.size();
    for (std::size_t k = 0; k < count && !sim.failed(); ++k) {
        const double goal = spec.stagesPa[k];
        sim.setWallStressGoal(sample.upper[axial], goal,
                              sample.servoFor(goal, spec.conditions, meanDiameter, axial));
        std::ostringstream phase;
        phase << "stage " << k + 1 << "/" << count << ": " << goal * 1e-3 << " kPa";
        control.report({phase.str(), double(k) / double(count)});
        const auto settled =
            settle(sample, spec.conditions.unbalancedForceLimit, spec.conditions.stressTolerance,
                   spec.conditions.maxStepsPerStage, control);
        if (sim.failed()) break;
        if (!settled.reached) {
            std::ostringstream out;
            out << "no equilibrium at the " << goal * 1e-3 << " kPa stage after " << settled.steps
                << " steps (unbalanced force " << settled.unbalancedForce
                << ", stress off its goal by " << settled.worstStressError * 100
                << " %); the stages before it are kept";
            sim.fail(FailureKind::NoEquilibrium, out.str());
            break;
        }
        const auto state = sim.summary();
        OedometerStage stage;
        stage.goalStressPa = goal;
        stage.verticalStressPa = sim.wallStress(sample.upper[axial]);
        stage.bottomStressPa = sim.wallStress(sample.lower[axial]);
        double lateral = 0.0;
        for (int a = 0; a < axial; ++a)
            lateral += 0.5 * (sim.wallStress(sample.lower[a]) + sim.wallStress(sample.upper[a]));
        stage.lateralStressPa = lateral / axial;
        const double height = sim.extent(axial);
        stage.porosity = sim.porosity();
        stage.voidRatio = stage.porosity / (1.0 - stage.porosity);
        if (k == 0) {
            firstHeight = height;
            firstVoidRatio = stage.voidRatio;
        }
        stage.strain = 1.0 - height / firstHeight;
        stage.voidRatioFromStrain = firstVoidRatio - (1.0 + firstVoidRatio) * stage.strain;
        stage.coordinationNumber = state.coordinationNumber;
        stage.mechanicalCoordinationNumber = state.mechanicalCoordinationNumber;
        stage.meanOverlapRatio = state.meanOverlap / sim.meanRadius();
        stage.unbalancedForce = state.unbalancedForce;
        stage.unloading = k > 0 && goal < previousGoal;
        stage.steps = settled.steps;
        result.stages.push_back(stage);
        previousGoal = goal;
        if (snapshots) {
            std::ostringstream label;
            label << "oedometer_" << k + 1 << "_" << goal * 1e-3 << "kPa";
            snapshots(takeSnapshot(sim, label.str()));
        }
    }
    result.steps = sim.steps();
    result.timeStep = sim.timeStep();
    if (sim.failed()) {
        result.ok = false;
        result.reason = sim.failure()->message;
    }
    control.report({"done", 1.0});
    return result;
}

}  // namespace

OedometerResult runOedometer(const Packing& packing, const OedometerSpec& spec,
                             const RunControl& control, const SnapshotSink& snapshots) {
    spec.validate();
    return packing.mode == Mode::PlaneStrain ? run<2>(packing, spec, control, snapshots)
                                             : run<3>(packing, spec, control, snapshots);
}

}  // namespace graincal::lab
