// A frictional plane-strain packing compressed by four stress-servo walls reaches the goal stress
// and static equilibrium, and its Love–Weber average stress σ = 1/V Σ f ⊗ l, gathered from the
// contacts alone, agrees with the stresses the walls measure. (Frictionless walls: with wall
// friction the stress inside varies along the sample and a volume average need not equal the
// mean of the boundary stresses.)
#include "graincal/engine/simulation.hpp"
#include "loose_lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace graincal {
namespace {

TEST(ServoPacking, ReachesGoalStressInEquilibriumAndLoveWeberStressAgrees) {
    Simulation<2> sim;
    Material grains;
    grains.frictionAngle = radians(30);
    Material walls = wallMaterialFor(grains);
    walls.frictionAngle = 0.0;
    const int grainMaterial = sim.addMaterial(grains);
    const int wallMaterial = sim.addMaterial(walls);

    const int columns = 14, rows = 28;
    const double pitch = 2.5e-3;
    for (const auto& g : testing::looseLattice(columns, rows, pitch, 3))
        sim.addParticle({g.x, g.y}, g.radius, grainMaterial);
    const double width = pitch * columns, height = pitch * rows;
    sim.addWall(0, WallSide::Lower, 0.0, wallMaterial);
    sim.addWall(0, WallSide::Upper, width, wallMaterial);
    sim.addWall(1, WallSide::Lower, 0.0, wallMaterial);
    sim.addWall(1, WallSide::Upper, height, wallMaterial);
    const double goal = 100e3;
    for (int w = 0; w < 4; ++w) {
        StressServo servo;
        servo.maxSpeed = w < 2 ? 0.05 : 0.1;  // both axes close in at the same strain rate
        sim.setWallStressGoal(w, goal, servo);
    }

    bool settled = false;
    StateSummary state;
    while (!settled && sim.steps() < 2'000'000 && !sim.failed()) {
        sim.run(1000);
        state = sim.summary();
        settled = state.unbalancedForce <= 0.01;
        for (int w = 0; w < 4; ++w)
            settled = settled && std::abs(sim.wallStress(w) / goal - 1) < 0.01;
    }
    ASSERT_FALSE(sim.failed()) << sim.failure()->message;
    ASSERT_TRUE(settled) << "no equilibrium at 100 kPa after " << sim.steps() << " steps";
    EXPECT_GT(state.coordinationNumber, 2.5);

    const auto stress = sim.averageStress();
    const double sideWalls = 0.5 * (sim.wallStress(0) + sim.wallStress(1));
    const double endWalls = 0.5 * (sim.wallStress(2) + sim.wallStress(3));
    EXPECT_NEAR(stress(0, 0) / sideWalls, 1.0, 0.03);
    EXPECT_NEAR(stress(1, 1) / endWalls, 1.0, 0.03);
    EXPECT_LT(std::abs(stress(0, 1)), 0.03 * goal);
}

}  // namespace
}  // namespace graincal
