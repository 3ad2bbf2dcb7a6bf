#include <gtest/gtest.h>

#include <cmath>

#include "graincal/interpretation/dilatancy.hpp"
#include "graincal/interpretation/volumetric_fit.hpp"

namespace graincal::interpretation {
namespace {

// Principal plastic strain increments written down by hand from the Mohr–Coulomb flow rule
// (compression positive, multiplier 1): plane strain dε1 = 1 − sin ψ, dε3 = −(1 + sin ψ);
// triaxial dε1 = 2(1 − sin ψ), dε2 = dε3 = −(1 + sin ψ). The angle read back from dε_v/dε1
// with each test's own ε_v must be ψ.
TEST(Dilatancy, PlaneStrainAngleMatchesFlowRuleIncrements) {
    // ψ = 30°: dε1 = 0.5, dε3 = −1.5, dε_v = −1, slope −2.
    EXPECT_NEAR(dilatancyAngleDeg((0.5 - 1.5) / 0.5), 30.0, 1e-9);
    // ψ = 10°: sin ψ = 0.173648; dε1 = 0.826352, dε3 = −1.173648.
    EXPECT_NEAR(dilatancyAngleDeg((0.826352 - 1.173648) / 0.826352), 10.0, 1e-4);
}

TEST(Dilatancy, TriaxialAngleMatchesFlowRuleIncrements) {
    // ψ = 30°: dε1 = 1, dε3 = −1.5 twice, dε_v = 1 − 3 = −2, slope −2.
    EXPECT_NEAR(dilatancyAngleDeg((1.0 - 2.0 * 1.5) / 1.0), 30.0, 1e-9);
    // ψ = 10°: dε1 = 1.652704, dε3 = −1.173648 twice.
    EXPECT_NEAR(dilatancyAngleDeg((1.652704 - 2.0 * 1.173648) / 1.652704), 10.0, 1e-4);
}

TEST(Dilatancy, IsochoricShearHasZeroAngleAndContractionIsNegative) {
    EXPECT_DOUBLE_EQ(dilatancyAngleDeg(0.0), 0.0);
    // slope 0.5: sin ψ = −0.5/1.5, ψ = −19.471°.
    EXPECT_NEAR(dilatancyAngleDeg(0.5), -19.4712, 1e-4);
}

TEST(Dilatancy, LateralContractionHasNoAngle) {
    EXPECT_TRUE(std::isnan(dilatancyAngleDeg(1.5)));
}

// A dilative hyperbola (s = −0.5, ε_res = −0.1, no transient) is steepest at the origin:
// slope −0.5, ψ = asin(0.5/2.5) = 11.537°.
TEST(Dilatancy, FittedCurveAngleIsReadAtSteepestDilation) {
    VolumetricModel model;
    model.hyperbolaSlope = -0.5;
    model.hyperbolaAsymptote = -0.1;
    const VolumetricCurveFeatures features = describeVolumetricCurve(model, 0.25);
    EXPECT_NEAR(features.steepestDilativeSlope, -0.5, 1e-9);
    EXPECT_NEAR(features.strainAtSteepestDilation, 0.0, 1e-9);
    EXPECT_NEAR(features.dilatancyAngleDeg, 11.5370, 1e-4);
    EXPECT_TRUE(features.dilates);
}

}  // namespace
}  // namespace graincal::interpretation
