#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "graincal/interpretation/janbu.hpp"

namespace graincal::interpretation {
namespace {

const std::vector<double> kConfiningPa = {1e3, 5e3, 10e3, 50e3, 100e3, 500e3};

std::vector<double> powerLaw(double k, double n, double pa) {
    std::vector<double> modulus;
    for (double s : kConfiningPa)
        modulus.push_back(k * pa * std::pow(s / pa, n));
    return modulus;
}

TEST(JanbuFit, RecoversExactParametersFromNoiselessPowerLaw) {
    const JanbuFit fit = fitJanbu(kConfiningPa, powerLaw(8.1, 0.45, 101325.0));
    ASSERT_TRUE(fit.quality.ok);
    EXPECT_NEAR(fit.modulusNumber, 8.1, 1e-9);
    EXPECT_NEAR(fit.stressExponent, 0.45, 1e-12);
    EXPECT_NEAR(fit.quality.rSquared, 1.0, 1e-12);
    EXPECT_NEAR(fit.rSquaredLinear, 1.0, 1e-12);
    EXPECT_EQ(fit.quality.pointCount, 6u);
}

TEST(JanbuFit, RecoversParametersApproximatelyFromNoisyModuli) {
    std::vector<double> modulus = powerLaw(200.0, 0.5, 101325.0);
    std::mt19937 generator(7);
    std::normal_distribution<double> noise(0.0, 0.05);
    for (double& e : modulus)
        e *= std::exp(noise(generator));
    const JanbuFit fit = fitJanbu(kConfiningPa, modulus);
    EXPECT_NEAR(fit.modulusNumber, 200.0, 0.10 * 200.0);
    EXPECT_NEAR(fit.stressExponent, 0.5, 0.03);
    EXPECT_GT(fit.quality.rSquared, 0.98);
    EXPECT_GT(fit.rSquaredLinear, 0.95);
}

// The study's Table 4.7 (oedometric moduli at the biaxial confining stresses, φμ = 30°) against
// its Table 4.4 (K̂ = 203.85, n̂ = 0.409), with p_a = 101.325 kPa.
TEST(JanbuFit, ReproducesStudyOedometricLawForThirtyDegrees) {
    const std::vector<double> modulusPa = {3123.39e3,  6032.60e3,  8009.88e3,
                                           15470.51e3, 20541.20e3, 39673.88e3};
    const JanbuFit fit = fitJanbu(kConfiningPa, modulusPa);
    EXPECT_NEAR(fit.modulusNumber, 203.85, 0.005 * 203.85);
    EXPECT_NEAR(fit.stressExponent, 0.409, 0.002);
}

// E = K p_a^(1−n) σ^n, so with p_a' the same data give K' = K (p_a/p_a')^(1−n).
TEST(JanbuFit, AtmosphericPressureCanBeOverridden) {
    const std::vector<double> modulus = powerLaw(8.1, 0.45, 101325.0);
    const JanbuFit fit = fitJanbu(kConfiningPa, modulus, 100e3);
    EXPECT_NEAR(fit.modulusNumber, 8.1 * std::pow(101325.0 / 100e3, 0.55), 1e-9);
    EXPECT_NEAR(fit.stressExponent, 0.45, 1e-12);
    EXPECT_DOUBLE_EQ(fit.atmosphericPressurePa, 100e3);
    EXPECT_NEAR(fit.modulusPa(100e3), 8.1 * 101325.0 * std::pow(100e3 / 101325.0, 0.45), 1e-3);
}

}  // namespace
}  // namespace graincal::interpretation
