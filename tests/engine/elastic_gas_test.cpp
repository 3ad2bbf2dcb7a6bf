// An elastic, frictionless gas in a closed box conserves energy: with e_n = 1 and μ = 0 nothing
// dissipates, so kinetic plus Hertz spring energy must stay constant over 10⁵ steps of the
// symplectic leapfrog (its error oscillates, it does not accumulate).
#include "graincal/engine/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace graincal {
namespace {

template <int D>
double energyDrift(int particles, double box, double radius) {
    using Vec = typename Space<D>::Vec;
    Simulation<D> sim;
    Material m;
    m.frictionAngle = 0.0;
    m.restitutionNormal = m.restitutionTangential = 1.0;
    const int mat = sim.addMaterial(m);
    const int wallMat = sim.addMaterial(wallMaterialFor(m));
    for (int a = 0; a < D; ++a) {
        sim.addWall(a, WallSide::Lower, 0.0, wallMat);
        sim.addWall(a, WallSide::Upper, box, wallMat);
    }
    // Non-overlapping sites on a lattice, random velocities of ~0.5 m/s.
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> speed(-0.5, 0.5);
    const double pitch = 2.4 * radius;
    const int perRow = int((box - pitch) / pitch);
    int placed = 0;
    for (int k = 0; placed < particles; ++k) {
        Vec x, v;
        int rest = k;
        for (int a = 0; a < D; ++a) {
            x[a] = pitch * (1 + rest % perRow);
            rest /= perRow;
            v[a] = speed(random);
        }
        sim.addParticle(x, radius, mat, v);
        ++placed;
    }
    auto total = [&] { return sim.kineticEnergy() + sim.elasticEnergy(); };
    auto average = [&](int samples) {
        double sum = 0;
        for (int s = 0; s < samples; ++s) {
            sim.run(10);
            sum += total();
        }
        return sum / samples;
    };
    const double before = average(100);  // 10³ steps
    sim.run(98'000);
    const double after = average(100);
    EXPECT_FALSE(sim.failed());
    EXPECT_GT(sim.steps(), 99'999);
    return std::abs(after / before - 1.0);
}

TEST(ElasticGas, EnergyDriftsLessThanHalfAPercentInPlaneStrain) {
    EXPECT_LT(energyDrift<2>(300, 0.05, 1e-3), 0.005);
}

TEST(ElasticGas, EnergyDriftsLessThanHalfAPercentIn3D) {
    EXPECT_LT(energyDrift<3>(300, 0.02, 1e-3), 0.005);
}

}  // namespace
}  // namespace graincal
