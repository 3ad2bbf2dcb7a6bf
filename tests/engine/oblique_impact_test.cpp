// Oblique impact of a sphere on a wall (the tangential law; the impact-level benchmarks of
// Chung & Ooi, Granular Matter 13, 2011, test 6). Rigid-body impulse theory: while the contact
// slides throughout, i.e. v_t/v_n > 7μ(1+e)/2, the tangential impulse is μ times the normal one,
// so the rebound tangential velocity is v_t − μ(1+e)v_n and the spin 5μ(1+e)v_n/(2R). Below that
// ratio the contact point stops slipping during the impact and the spin is smaller.
#include "graincal/engine/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace graincal {
namespace {

constexpr double radius = 1e-3;

struct Rebound {
    double normalRestitution;
    double tangentialVelocity;
    double spin;  ///< magnitude
    bool stuckDuringImpact;
};

template <int D>
Rebound impact(double normalSpeed, double tangentialSpeed, double frictionDeg, double e) {
    using Vec = typename Space<D>::Vec;
    // The dashpot sees the half-step velocity, an O(dt) lag that leaves ~2 % of a damped impact's
    // normal impulse uncancelled at the default safety factor; a finer step shows the mechanics.
    SimulationSettings<D> settings;
    settings.timeStepSafety = 0.2;
    Simulation<D> sim(settings);
    Material m;
    m.frictionAngle = radians(frictionDeg);
    m.restitutionNormal = m.restitutionTangential = e;
    const int particle = sim.addMaterial(m);
    const int wall = sim.addMaterial(wallMaterialFor(m));
    sim.addWall(1, WallSide::Lower, 0.0, wall);
    Vec x = Vec::Zero(), v = Vec::Zero();
    x[1] = 1.001 * radius;
    v[0] = tangentialSpeed;
    v[1] = -normalSpeed;
    sim.addParticle(x, radius, particle, v);

    bool touched = false, stuck = false;
    for (int s = 0; s < 1'000'000; ++s) {
        sim.step();
        const auto& contacts = sim.wallContacts();
        const bool touching = !contacts.empty() && contacts[0].touching();
        if (touching) {
            // Sticking: the contact point of the sphere stops slipping over the wall.
            const auto& p = sim.particles();
            double spinZ;
            if constexpr (D == 2)
                spinZ = p.angularVelocity[0];
            else
                spinZ = p.angularVelocity[0][2];
            if (p.velocity[0][0] + radius * spinZ < 0.01 * tangentialSpeed) stuck = true;
        }
        if (touched && !touching) break;
        touched = touched || touching;
    }
    const auto& p = sim.particles();
    double spin;
    if constexpr (D == 2)
        spin = std::abs(p.angularVelocity[0]);
    else
        spin = p.angularVelocity[0].norm();
    return {p.velocity[0][1] / normalSpeed, p.velocity[0][0], spin, stuck};
}

template <int D>
void checkOblique(double e) {
    const double frictionDeg = 16.7, mu = std::tan(radians(frictionDeg));
    const double vn = 0.2;
    const double threshold = 3.5 * mu * (1 + e);

    // Steep: slides throughout.
    const double vt = 2.0 * threshold * vn;
    const auto steep = impact<D>(vn, vt, frictionDeg, e);
    const double en = steep.normalRestitution;
    EXPECT_NEAR(en, e, 0.005);
    EXPECT_FALSE(steep.stuckDuringImpact);
    EXPECT_NEAR(steep.tangentialVelocity / (vt - mu * (1 + en) * vn), 1.0, 0.02);
    EXPECT_NEAR(steep.spin / (5 * mu * (1 + en) * vn / (2 * radius)), 1.0, 0.02);

    // Shallow: sticks for part of the impact. Rigid-body stick theory: the contact point leaves
    // at v_c' = −β v_c (β the tangential restitution, |β| ≤ 1; the Mindlin spring rebounds
    // elastically, β ≠ 0), so ω'R = 5(1 + β) v_t / 7 (equivalently v_t' = v_t − 2/5 ω'R: the
    // wall's force acts at the contact point, so angular momentum about it is kept, to the
    // O(δ/R) of the lever arm R − δ/2), and the spin stays below the sliding value.
    const double vtShallow = 0.5 * threshold * vn;
    const auto shallow = impact<D>(vn, vtShallow, frictionDeg, e);
    EXPECT_TRUE(shallow.stuckDuringImpact);
    const double beta = -(shallow.tangentialVelocity - shallow.spin * radius) / vtShallow;
    EXPECT_GT(beta, -1.0);
    EXPECT_LE(beta, 1.0);
    EXPECT_NEAR(shallow.spin * radius / (5 * (1 + beta) * vtShallow / 7), 1.0, 1e-3);
    EXPECT_LT(shallow.spin, 5 * mu * (1 + shallow.normalRestitution) * vn / (2 * radius));
}

TEST(ObliqueImpact, SlidingReboundMatchesImpulseTheoryInPlaneStrain) {
    for (const double e : {0.5, 0.9})
        checkOblique<2>(e);
}
TEST(ObliqueImpact, SlidingReboundMatchesImpulseTheoryIn3D) {
    for (const double e : {0.5, 0.9})
        checkOblique<3>(e);
}

}  // namespace
}  // namespace graincal
