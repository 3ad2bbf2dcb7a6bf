#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "graincal/interpretation/mobilised_friction.hpp"
#include "graincal/interpretation/mohr_coulomb.hpp"

namespace graincal::interpretation {
namespace {

// φ = 30°, c = 10 kPa: σ1 = σ3 tan²(60°) + 2c tan(60°) = 3 σ3 + 34 641.016 Pa.
TEST(MohrCoulomb, RecoversFrictionAndCohesionFromThreeTests) {
    const std::vector<double> sigma3 = {50e3, 100e3, 200e3};
    const std::vector<double> sigma1 = {184641.016, 334641.016, 634641.016};
    const MohrCoulombEnvelope envelope = fitMohrCoulomb(sigma3, sigma1);
    ASSERT_TRUE(envelope.quality.ok) << envelope.quality.message;
    EXPECT_NEAR(envelope.frictionAngleDeg, 30.0, 1e-6);
    EXPECT_NEAR(envelope.cohesionPa, 10e3, 1e-2);
    EXPECT_NEAR(envelope.quality.rSquared, 1.0, 1e-12);
    EXPECT_EQ(envelope.quality.pointCount, 3u);
    EXPECT_FALSE(envelope.fromSingleTest);
    EXPECT_FALSE(envelope.cohesionAssumedZero);
}

// φ = 35°, c = 0: σ1 = σ3 tan²(62.5°) = 3.690172 σ3.
TEST(MohrCoulomb, FitThroughOriginRecoversFrictionOfCohesionlessSoil) {
    const std::vector<double> sigma3 = {10e3, 50e3, 100e3, 500e3};
    std::vector<double> sigma1;
    for (double s3 : sigma3)
        sigma1.push_back(3.690172 * s3);
    const MohrCoulombEnvelope envelope = fitMohrCoulomb(sigma3, sigma1, {.throughOrigin = true});
    ASSERT_TRUE(envelope.quality.ok);
    EXPECT_NEAR(envelope.frictionAngleDeg, 35.0, 1e-5);
    EXPECT_DOUBLE_EQ(envelope.cohesionPa, 0.0);
    EXPECT_TRUE(envelope.cohesionAssumedZero);
}

TEST(MohrCoulomb, SingleTestGivesMobilisedFrictionWithoutCohesion) {
    const std::vector<double> sigma3 = {100e3};
    const std::vector<double> sigma1 = {300e3};
    const MohrCoulombEnvelope envelope = fitMohrCoulomb(sigma3, sigma1);
    EXPECT_TRUE(envelope.fromSingleTest);
    EXPECT_TRUE(envelope.cohesionAssumedZero);
    EXPECT_NEAR(envelope.frictionAngleDeg, 30.0, 1e-9);  // sin φ = 200/400
    EXPECT_DOUBLE_EQ(envelope.cohesionPa, 0.0);
    EXPECT_FALSE(envelope.quality.message.empty());
}

TEST(MohrCoulomb, SlopeThatIsNoSineIsFlaggedNotThrown) {
    const std::vector<double> sigma3 = {100e3, 50e3};
    const std::vector<double> sigma1 = {300e3, 400e3};  // t rises 3× faster than s
    const MohrCoulombEnvelope envelope = fitMohrCoulomb(sigma3, sigma1);
    EXPECT_FALSE(envelope.quality.ok);
    EXPECT_FALSE(envelope.quality.message.empty());
}

TEST(MobilisedFriction, MatchesHandValues) {
    EXPECT_NEAR(mobilisedFrictionAngleDeg(300e3, 100e3), 30.0, 1e-9);       // 200/400
    EXPECT_NEAR(mobilisedFrictionAngleDeg(400e3, 100e3), 36.869898, 1e-6);  // 300/500
    EXPECT_NEAR(mobilisedFrictionAngleFromDeviatorDeg(200e3, 100e3), 30.0, 1e-9);
    EXPECT_DOUBLE_EQ(mobilisedFrictionAngleFromDeviatorDeg(0.0, 100e3), 0.0);
}

TEST(MobilisedFriction, PeakAndResidualComeFromTheFittedCurve) {
    DeviatorCurveFeatures features;
    features.peakDeviatorPa = 200e3;
    features.residualDeviatorPa = 100e3;
    const MobilisedFriction friction = mobilisedFriction(features, 100e3);
    EXPECT_NEAR(friction.peakDeg, 30.0, 1e-9);
    EXPECT_NEAR(friction.residualDeg, 19.471221, 1e-6);  // asin(100/300)
}

}  // namespace
}  // namespace graincal::interpretation
