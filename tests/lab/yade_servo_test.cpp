// numerics.servo "yade": the walls follow Yade's TriaxialStressController
// (controlExternalStress, Yade 2023.02): each step a wall moves by (1 - stressDamping) = 3 % of
// the force error over its contacts' normal stiffness, that error clipped at max_vel dt (a wall
// without contacts moves by max_vel dt), plus 0.8 of the step before; max_vel (1 m/s) is shared
// between the axes as 3 L_axis / (sum of the sides, the slab's thickness one of them). Checked
// against that law step by step, then to equilibrium on a plane-strain bed.
#include "graincal/lab/sample.hpp"
#include "loose_lattice.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace graincal::lab {
namespace {

// A loose bed of the study's grading with its four walls under Yade's servo toward 100 kPa.
struct YadeServoBed {
    TestConditions conditions;
    Packing packing;
    Sample<2> sample;
    static constexpr double goal = 100e3;

    static TestConditions yadeConditions() {
        TestConditions conditions;
        conditions.material.frictionAngle = radians(30);
        conditions.yadeServo = true;
        return conditions;
    }
    static Packing lattice() {
        Packing packing;
        packing.mode = Mode::PlaneStrain;
        const int columns = 10, rows = 20;
        const double pitch = 2.45e-3;
        for (const auto& g : testing::looseLattice(columns, rows, pitch, 5)) {
            packing.centres.push_back({g.x, g.y, 0});
            packing.radii.push_back(g.radius);
        }
        packing.box.upper = {pitch * columns, pitch * rows, 0};
        return packing;
    }
    YadeServoBed()
        : conditions(yadeConditions()),
          packing(lattice()),
          sample(buildSample<2>(packing, conditions, Space<2>::Vec::Zero())) {
        for (int a = 0; a < 2; ++a)
            for (const int w : {sample.lower[a], sample.upper[a]})
                sample.sim.setWallStressGoal(
                    w, goal, sample.servoFor(goal, conditions, packing.meanDiameter(), a));
    }
};

TEST(YadeServo, EachStepMovesAWallByThreePercentOfTheCorrectionPlusFourFifthsOfTheLast) {
    YadeServoBed bed;
    auto& sim = bed.sample.sim;
    const double goal = bed.goal;

    // Yade's controller, like graincal's servo, runs after this step's contact forces and before
    // the integrator: the error is the one those forces give.
    const int top = bed.sample.upper[1];
    const double maxVelocity =
        3.0 * sim.extent(1) / (sim.extent(0) + sim.extent(1) + sim.thickness()) * 1.0;
    int clipped = 0, touching = 0;
    while ((touching < 2000 || clipped == touching) && sim.steps() < 200'000 && !sim.failed()) {
        const double dt = sim.timeStep(), area = sim.wallArea(top);
        const Wall<2> before = sim.wall(top);
        sim.run(1);
        const Wall<2>& after = sim.wall(top);
        const double most = maxVelocity * dt;
        double translation = most;  // no contact: max_vel dt toward the goal
        if (after.contactStiffness > 0.0) {
            const double error = (goal * area - after.normalForce) / after.contactStiffness;
            translation = std::clamp(error, -most, most);
            clipped += std::abs(error) > most;
            ++touching;
        }
        // The upper wall closes in along -y: its inward step is minus its position's change.
        const double inwardStep = -(after.position - before.position);
        const double yade = 0.03 * translation + 0.8 * (-before.velocity * dt);
        ASSERT_NEAR(inwardStep, yade, 1e-9 * std::abs(yade) + 1e-20) << "step " << sim.steps();
    }
    ASSERT_FALSE(sim.failed()) << sim.failure()->message;
    EXPECT_GE(touching, 2000);
    EXPECT_GT(clipped, 0);  // both branches of the clip were taken
    EXPECT_LT(clipped, touching);
}

TEST(YadeServo, BringsALooseBedToTheGoalStressInEquilibrium) {
    YadeServoBed bed;
    auto& sample = bed.sample;
    const double goal = bed.goal;
    const auto settled = settle(sample, 0.01, 0.01, 2'000'000, RunControl{});
    ASSERT_FALSE(sample.sim.failed()) << sample.sim.failure()->message;
    EXPECT_TRUE(settled.reached) << "after " << settled.steps << " steps, unbalanced "
                                 << settled.unbalancedForce << ", a wall off by "
                                 << settled.worstStressError * 100 << " %";
    for (int a = 0; a < 2; ++a)
        EXPECT_NEAR(sample.stress(a) / goal, 1.0, 0.01);
}

}  // namespace
}  // namespace graincal::lab
