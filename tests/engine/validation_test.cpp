// Bad material or run parameters are refused with a message that names the field and its range.
#include "graincal/engine/simulation.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace graincal {
namespace {

void expectRefused(const std::function<void()>& action, const std::string& field,
                   const std::string& range) {
    try {
        action();
        ADD_FAILURE() << "accepted a bad " << field;
    } catch (const InvalidParameter& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find(field), std::string::npos) << message;
        EXPECT_NE(message.find(range), std::string::npos) << message;
        EXPECT_EQ(error.field().find(field) != std::string::npos, true);
    }
}

void expectMaterialRefused(const std::function<void(Material&)>& spoil, const std::string& field,
                           const std::string& range) {
    Material m;
    spoil(m);
    expectRefused([&] { Simulation<2>().addMaterial(m); }, field, range);
}

TEST(Validation, BadMaterialsAreRefusedNamingTheFieldAndRange) {
    expectMaterialRefused([](Material& m) { m.youngModulus = 0; }, "young_modulus", "(0, inf)");
    expectMaterialRefused([](Material& m) { m.youngModulus = -1e6; }, "young_modulus", "(0, inf)");
    expectMaterialRefused([](Material& m) { m.poissonRatio = 0.5; }, "poisson_ratio", "(-1, 0.5)");
    expectMaterialRefused([](Material& m) { m.poissonRatio = -1; }, "poisson_ratio", "(-1, 0.5)");
    expectMaterialRefused([](Material& m) { m.frictionAngle = radians(90); }, "friction_angle_deg",
                          "[0, 90)");
    expectMaterialRefused([](Material& m) { m.frictionAngle = radians(-1); }, "friction_angle_deg",
                          "[0, 90)");
    expectMaterialRefused([](Material& m) { m.restitutionNormal = 0; }, "restitution_normal",
                          "(0, 1]");
    expectMaterialRefused([](Material& m) { m.restitutionNormal = 1.01; }, "restitution_normal",
                          "(0, 1]");
    expectMaterialRefused([](Material& m) { m.restitutionTangential = 0; },
                          "restitution_tangential", "(0, 1]");
    expectMaterialRefused([](Material& m) { m.density = 0; }, "density", "(0, inf)");
    expectMaterialRefused([](Material& m) { m.rollingResistance = -0.1; }, "rolling_resistance",
                          "[0, inf)");
    expectMaterialRefused([](Material& m) { m.youngModulus = std::nan(""); }, "young_modulus",
                          "(0, inf)");
}

TEST(Validation, BadRadiusAndRunParametersAreRefusedNamingTheFieldAndRange) {
    expectRefused(
        [] {
            Simulation<3> sim;
            sim.addParticle(Eigen::Vector3d::Zero(), 0.0, sim.addMaterial(Material{}));
        },
        "radius", "(0, inf)");
    expectRefused(
        [] {
            Simulation<2> sim;
            sim.addParticle(Eigen::Vector2d::Zero(), -1e-3, sim.addMaterial(Material{}));
        },
        "radius", "(0, inf)");
    for (const double safety : {0.0, -0.5, 1.5}) {
        SimulationSettings<2> settings;
        settings.timeStepSafety = safety;
        expectRefused([&] { Simulation<2> sim(settings); }, "time_step_safety", "(0, 1]");
    }
    SimulationSettings<3> settings;
    settings.cundallDamping = 1.0;
    expectRefused([&] { Simulation<3> sim(settings); }, "cundall_damping", "[0, 1)");
    expectRefused(
        [] {
            Simulation<2> sim;
            const int m = sim.addMaterial(Material{});
            sim.setWallStressGoal(sim.addWall(1, WallSide::Upper, 0.1, m), -5.0);
        },
        "goal_stress", "[0, inf)");
}

}  // namespace
}  // namespace graincal
