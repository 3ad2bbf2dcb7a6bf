// The same input gives the same bytes: two runs of a dense, frictional, rolling packing (where
// any dependence on memory layout or uninitialised state would show) end bit-identical.
#include "graincal/engine/simulation.hpp"
#include "graincal/lab/shear_test.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace graincal {
namespace {

std::vector<double> finalState(int seed) {
    SimulationSettings<2> settings;
    settings.gravity = {0.0, -9.81};
    Simulation<2> sim(settings);
    Material m;
    m.rollingResistance = 0.1;
    const int mat = sim.addMaterial(m);
    const int wallMat = sim.addMaterial(wallMaterialFor(m));
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> size(0.4e-3, 0.8e-3), jitter(-0.1e-3, 0.1e-3);
    for (int k = 0; k < 300; ++k)
        sim.addParticle({2e-3 * (0.5 + k % 15) + jitter(random), 2e-3 * (0.5 + k / 15)},
                        size(random), mat);
    sim.addWall(0, WallSide::Lower, 0.0, wallMat);
    sim.addWall(0, WallSide::Upper, 0.03, wallMat);
    sim.addWall(1, WallSide::Lower, 0.0, wallMat);
    sim.run(20000);
    EXPECT_FALSE(sim.failed());
    std::vector<double> state;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        state.insert(state.end(), {p.position[i].x(), p.position[i].y(), p.velocity[i].x(),
                                   p.velocity[i].y(), p.angularVelocity[i]});
    }
    state.push_back(sim.time());
    return state;
}

TEST(Determinism, SameInputGivesIdenticalBytes) {
    const auto first = finalState(11), second = finalState(11);
    ASSERT_EQ(first.size(), second.size());
    EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(double)), 0);
    const auto other = finalState(12);
    EXPECT_NE(std::memcmp(first.data(), other.data(), first.size() * sizeof(double)), 0);
}

// The adaptive shear rate decides from the grains' energies and q: the same packing sheared
// twice slows at the same steps and gives the same bytes.
std::vector<double> shearCurve(const lab::Packing& packing) {
    lab::ShearTestSpec spec;
    spec.conditions.material.frictionAngle = radians(89);
    spec.axialStrainMax = 0.01;
    spec.kineticElasticMax = 1e-4;  // low enough that the rate control acts within 1 % strain
    const auto result = lab::runShearTest(packing, spec);
    EXPECT_TRUE(result.ok) << result.reason;
    const auto& stage = result.stages.at(0);
    EXPECT_GT(stage.slowdowns, 0);
    std::vector<double> curve;
    for (const auto& r : stage.curve)
        curve.insert(curve.end(), {r.axialStrain, r.deviatorPa, r.volumetricStrain, r.strainRate,
                                   r.nonAffineKineticElasticRatio});
    curve.push_back(double(stage.shearSteps));
    return curve;
}

TEST(Determinism, TheAdaptiveShearRepeatsItselfBitForBit) {
    lab::PackingSpec spec;
    spec.width = 0.01;
    spec.height = 0.02;
    spec.porosity = 0.20;  // inside what this grading packs to at 10 × 20 mm (0.19–0.22)
    const auto packing = lab::generatePacking(spec);
    const auto first = shearCurve(packing), second = shearCurve(packing);
    ASSERT_EQ(first.size(), second.size());
    EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace graincal
