// A sphere resting on a wall under gravity tilted by θ (the wall stays put), against rigid-body
// mechanics: it sticks while tan θ < μ (rotation blocked), slides at g(sin θ − μ cos θ) above,
// rolls without slip at 5/7 g sin θ when free to turn and tan θ < 7μ/2, and with rolling
// resistance μ_r stays put while tan θ < μ_r and otherwise rolls at 5/7 g (sin θ − μ_r cos θ).
#include "graincal/engine/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace graincal {
namespace {

constexpr double g = 9.81;
constexpr double radius = 1e-3;

struct SlopeRun {
    double displacement;  ///< down the slope over the measured interval
    double speed;         ///< at its end
    double acceleration;  ///< least-squares fit of x(t) = x0 + v0 t + a t²/2
};

template <int D>
SlopeRun onSlope(double slopeDeg, double frictionDeg, bool rotationBlocked,
                 double rollingResistance = 0.0) {
    using Vec = typename Space<D>::Vec;
    Simulation<D> sim;
    Material m;
    m.frictionAngle = radians(frictionDeg);
    m.rollingResistance = rollingResistance;
    const int particleMaterial = sim.addMaterial(m);
    const int wallMaterial = sim.addMaterial(wallMaterialFor(m));
    sim.addWall(1, WallSide::Lower, 0.0, wallMaterial);
    Vec x = Vec::Zero();
    x[1] = radius;
    sim.addParticle(x, radius, particleMaterial);
    if (rotationBlocked) sim.blockDofs(0, dof::allRotations);

    // Settle on the wall under upright gravity, then tilt it.
    Vec down = Vec::Zero();
    down[1] = -g;
    sim.setGravity(down);
    sim.setCundallDamping(0.5);
    sim.run(20000);
    sim.setCundallDamping(0.0);
    const double theta = radians(slopeDeg);
    Vec tilted = Vec::Zero();
    tilted[0] = g * std::sin(theta);
    tilted[1] = -g * std::cos(theta);
    sim.setGravity(tilted);
    sim.run(2000);  // let the contact take up the new tangential load

    // Fit x(t) over the next 0.02 s.
    const double x0 = sim.particles().position[0][0], t0 = sim.time();
    double s[5] = {0, 0, 0, 0, 0}, r[3] = {0, 0, 0};
    while (sim.time() - t0 < 0.02) {
        sim.step();
        const double t = sim.time() - t0, u = sim.particles().position[0][0] - x0;
        const double basis[3] = {1.0, t, 0.5 * t * t};
        for (int k = 0; k < 5; ++k)
            s[k] += std::pow(t, k);
        for (int k = 0; k < 3; ++k)
            r[k] += basis[k] * u;
    }
    EXPECT_FALSE(sim.failed()) << sim.failure()->message;
    // Normal equations of the quadratic fit, in the basis {1, t, t²/2}.
    Eigen::Matrix3d a;
    a << s[0], s[1], 0.5 * s[2], s[1], s[2], 0.5 * s[3], 0.5 * s[2], 0.5 * s[3], 0.25 * s[4];
    const Eigen::Vector3d c = a.ldlt().solve(Eigen::Vector3d(r[0], r[1], r[2]));
    return {sim.particles().position[0][0] - x0, std::abs(sim.particles().velocity[0][0]), c[2]};
}

template <int D>
void checkSlope() {
    // μ = tan 20° = 0.364.
    const auto stuck = onSlope<D>(15, 20, true);
    EXPECT_LT(std::abs(stuck.displacement), 1e-3 * radius);
    EXPECT_LT(stuck.speed, 1e-4);

    const auto sliding = onSlope<D>(30, 20, true);
    const double slide =
        g * (std::sin(radians(30)) - std::tan(radians(20)) * std::cos(radians(30)));
    EXPECT_NEAR(sliding.acceleration / slide, 1.0, 0.01);

    const auto rolling = onSlope<D>(30, 20, false);  // tan 30° = 0.58 < 7μ/2 = 1.27
    EXPECT_NEAR(rolling.acceleration / (5.0 / 7.0 * g * std::sin(radians(30))), 1.0, 0.01);
}

TEST(Slope, SticksSlidesAndRollsAsRigidBodyMechanicsInPlaneStrain) {
    checkSlope<2>();
}
TEST(Slope, SticksSlidesAndRollsAsRigidBodyMechanicsIn3D) {
    checkSlope<3>();
}

template <int D>
void checkRollingResistance() {
    // μ_r = 0.3 (threshold 16.7°), μ = tan 35° so nothing slides.
    const auto held = onSlope<D>(10, 35, false, 0.3);
    EXPECT_LT(std::abs(held.displacement), 1e-3 * radius);
    EXPECT_LT(held.speed, 1e-4);

    const auto rolling = onSlope<D>(25, 35, false, 0.3);
    const double expected = 5.0 / 7.0 * g * (std::sin(radians(25)) - 0.3 * std::cos(radians(25)));
    EXPECT_NEAR(rolling.acceleration / expected, 1.0, 0.02);

    const auto free = onSlope<D>(10, 35, false, 0.0);
    EXPECT_NEAR(free.acceleration / (5.0 / 7.0 * g * std::sin(radians(10))), 1.0, 0.01);
}

TEST(RollingResistance, HoldsBelowThresholdAndResistsAboveInPlaneStrain) {
    checkRollingResistance<2>();
}
TEST(RollingResistance, HoldsBelowThresholdAndResistsAboveIn3D) {
    checkRollingResistance<3>();
}

}  // namespace
}  // namespace graincal
