// A frictional plane-strain packing compressed by four stress-servo walls reaches the goal stress
// and static equilibrium, and its Love–Weber average stress σ = 1/V Σ f ⊗ l, gathered from the
// contacts alone, agrees with the stresses the walls measure. (Frictionless walls: with wall
// friction the stress inside varies along the sample and a volume average need not equal the
// mean of the boundary stresses.)
#include "graincal/engine/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

    // The study's grading (SPEC §2) by number, on a loose lattice.
    const double diameters[] = {0.6e-3, 0.9e-3, 1.2e-3, 1.5e-3, 1.8e-3, 2.1e-3, 2.4e-3};
    const double byNumber[] = {0.011, 0.224, 0.447, 0.239, 0.065, 0.012, 0.002};
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> uniform(0, 1);
    const int columns = 14, rows = 28;
    const double pitch = 2.5e-3;
    for (int k = 0; k < columns * rows; ++k) {
        double u = uniform(random), cumulative = byNumber[0];
        int size = 0;
        while (u > cumulative && size < 6)
            cumulative += byNumber[++size];
        sim.addParticle({pitch * (0.5 + k % columns), pitch * (0.5 + k / columns)},
                        0.5 * diameters[size], grainMaterial);
    }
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
