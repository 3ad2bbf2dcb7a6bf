#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "graincal/interpretation/volumetric_fit.hpp"
#include "synthetic_curves.hpp"

namespace graincal::interpretation {
namespace {

using testing::biaxialStrains;
using testing::bruteForceMaximum;
using testing::sample;
using testing::volumetricCurve;
using testing::withNoise;

constexpr double kDegree = 180.0 / std::numbers::pi;

struct Case {
    double slope, residual, transient, strainScale, exponent;
};

std::vector<double> noisyCurve(const Case& c, double noiseFraction, unsigned seed) {
    const auto truth = volumetricCurve(c.slope, c.residual, c.transient, c.strainScale, c.exponent);
    const auto strain = biaxialStrains();
    const auto clean = sample(truth, strain);
    double largest = 0.0;
    for (double v : clean)
        largest = std::max(largest, std::abs(v));
    return withNoise(clean, noiseFraction * largest, seed);
}

// Dense sample that dilates from the first increment (s, ε_res, h all negative), as the study's
// low-confinement plane-strain curves do. By hand: both terms' slopes are steepest at ε = 0, so
// the steepest dilative slope is s + h = −0.8, plane-strain ν = 1.8/2.8 = 0.642857 and
// ψ = asin(0.8/2.8) = 16.602°; at 25 % the transient has decayed and ε_v = 0.25/(1/−0.3 +
// 0.25/−0.08) = −0.038710.
TEST(VolumetricFit, RecoversDenseDilativeCurveWithNegativeTransient) {
    const Case c{-0.3, -0.08, -0.5, 0.05, 1.5};
    for (unsigned seed : {1u, 2u, 3u}) {
        const VolumetricFit fit = fitVolumetricCurve(biaxialStrains(), noisyCurve(c, 0.01, seed));
        ASSERT_TRUE(fit.quality.ok) << fit.quality.message;
        EXPECT_GT(fit.quality.rSquared, 0.99);
        EXPECT_EQ(fit.choice(), VolumetricModelChoice::Transient);
        EXPECT_NEAR(fit.features.initialSlope, -0.8, 0.06) << "seed " << seed;
        EXPECT_NEAR(fit.features.poissonPlaneStrain, 0.642857, 0.01) << "seed " << seed;
        EXPECT_TRUE(fit.features.dilates);
        EXPECT_NEAR(fit.features.dilatancyAngleDeg, 16.602, 1.0) << "seed " << seed;
        EXPECT_NEAR(fit.features.finalVolumetricStrain, -0.038710, 0.05 * 0.038710);
    }
}

// The textbook dense curve: contraction first (initial slope s + h = 0.5), then dilation.
// By hand ν_triaxial = (1 − 0.5)/2 = 0.25 and ν_plane-strain = 0.5/1.5 = 0.3333; the largest
// contraction and the steepest dilation are located by brute force on the true curve.
TEST(VolumetricFit, RecoversDenseCurveThatContractsThenDilates) {
    const Case c{-0.3, -0.06, 0.8, 0.06, 1.5};
    const auto truth = volumetricCurve(c.slope, c.residual, c.transient, c.strainScale, c.exponent);
    const auto [contractionStrain, contraction] = bruteForceMaximum(truth, 0.0, 0.25);
    const auto [steepestStrain, negativeSlope] = bruteForceMaximum(
        [&truth](double e) { return -(truth(e + 1e-7) - truth(e)) / 1e-7; }, 0.0, 0.25);
    const double trueAngle = std::asin(negativeSlope / (2.0 + negativeSlope)) * kDegree;
    for (unsigned seed : {1u, 2u, 3u}) {
        const VolumetricFit fit = fitVolumetricCurve(biaxialStrains(), noisyCurve(c, 0.01, seed));
        ASSERT_TRUE(fit.quality.ok) << fit.quality.message;
        EXPECT_EQ(fit.choice(), VolumetricModelChoice::Transient);
        EXPECT_NEAR(fit.features.initialSlope, 0.5, 0.05) << "seed " << seed;
        EXPECT_NEAR(fit.features.poissonTriaxial, 0.25, 0.03);
        EXPECT_NEAR(fit.features.poissonPlaneStrain, 1.0 / 3.0, 0.03);
        EXPECT_NEAR(fit.features.maximumContraction, contraction, 0.05 * contraction);
        EXPECT_NEAR(fit.features.strainAtMaximumContraction, contractionStrain,
                    0.10 * contractionStrain);
        EXPECT_NEAR(fit.features.strainAtSteepestDilation, steepestStrain, 0.10 * steepestStrain);
        EXPECT_NEAR(fit.features.dilatancyAngleDeg, trueAngle, 0.5) << "seed " << seed;
    }
}

// Loose sample: the hyperbola alone (h = 0), contracting throughout. Initial slope 0.6 gives
// ν_triaxial = (1 − 0.6)/2 = 0.2 and ν_plane-strain = (1 − 0.6)/(2 − 0.6) = 0.285714.
TEST(VolumetricFit, ChoosesHyperbolaForLooseContractiveCurve) {
    const Case c{0.6, 0.04, 0.0, 1.0, 1.0};
    for (unsigned seed : {1u, 2u, 3u}) {
        const VolumetricFit fit = fitVolumetricCurve(biaxialStrains(), noisyCurve(c, 0.01, seed));
        ASSERT_TRUE(fit.quality.ok) << fit.quality.message;
        EXPECT_EQ(fit.choice(), VolumetricModelChoice::Hyperbola) << "seed " << seed;
        EXPECT_NEAR(fit.features.initialSlope, 0.6, 0.02);
        EXPECT_NEAR(fit.features.poissonTriaxial, 0.2, 0.01);
        EXPECT_NEAR(fit.features.poissonPlaneStrain, 0.285714, 0.01);
        EXPECT_FALSE(fit.features.dilates);
        EXPECT_LT(fit.features.dilatancyAngleDeg, 0.0);
        EXPECT_NEAR(fit.model.hyperbolaAsymptote, 0.04, 0.1 * 0.04);
    }
}

TEST(VolumetricFit, LeavesOutSingleSpike) {
    const Case c{-0.3, -0.06, 0.8, 0.06, 1.5};
    auto v = noisyCurve(c, 0.01, 1);
    v[60] += 0.05;
    const VolumetricFit fit = fitVolumetricCurve(biaxialStrains(), v);
    ASSERT_EQ(fit.excludedPoints, std::vector<std::size_t>{60});
    EXPECT_NEAR(fit.features.initialSlope, 0.5, 0.05);
}

TEST(VolumetricFit, RecoversParametersFromNoiselessCurve) {
    const Case c{-0.3, -0.06, 0.8, 0.06, 1.5};
    const VolumetricFit fit = fitVolumetricCurve(biaxialStrains(), noisyCurve(c, 0.0, 1));
    EXPECT_GT(fit.quality.rSquared, 0.999999);
    EXPECT_NEAR(fit.model.hyperbolaSlope, -0.3, 0.01 * 0.3);
    EXPECT_NEAR(fit.model.hyperbolaAsymptote, -0.06, 0.01 * 0.06);
    EXPECT_NEAR(fit.model.pulseAmplitude, 0.8, 0.01 * 0.8);
    EXPECT_NEAR(fit.model.pulseStrain, 0.06, 0.01 * 0.06);
    EXPECT_NEAR(fit.model.pulseExponent, 1.5, 0.01 * 1.5);
}

// Hand values of the two readings of an initial slope: slope 0.4 means ν = 0.3 in a triaxial
// test and ν = 0.6/1.6 = 0.375 in plane strain; ν = 0.3 in plane strain gives slope 0.4/0.7.
TEST(VolumetricFit, PoissonReadingsDifferByTestGeometry) {
    EXPECT_NEAR(poissonRatioFromTriaxialSlope(0.4), 0.3, 1e-12);
    EXPECT_NEAR(poissonRatioFromPlaneStrainSlope(0.4), 0.375, 1e-12);
    EXPECT_NEAR(poissonRatioFromPlaneStrainSlope(0.4 / 0.7), 0.3, 1e-12);
}

}  // namespace
}  // namespace graincal::interpretation
