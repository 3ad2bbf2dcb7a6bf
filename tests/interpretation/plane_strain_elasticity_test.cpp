#include <gtest/gtest.h>

#include "graincal/interpretation/plane_strain_elasticity.hpp"

namespace graincal::interpretation {
namespace {

// E = 50 MPa, ν = 0.3 by hand: E_biax = 50/0.91 = 54.945055 MPa, dε_x/dε_y = −0.3/0.7 =
// −0.428571, E_oed = 50 · 0.7/(1.3 · 0.4) = 67.307692 MPa.
TEST(PlaneStrainElasticity, ForwardSlopesMatchHandValues) {
    const SoilElasticity e = elasticityFromYoungAndPoisson(50e6, 0.3);
    EXPECT_NEAR(e.planeStrainModulusPa, 54.945055e6, 1.0);
    EXPECT_NEAR(e.lateralStrainRatio, -0.428571, 1e-6);
    EXPECT_NEAR(e.oedometricModulusPa, 67.307692e6, 1.0);
}

TEST(PlaneStrainElasticity, BiaxialSlopesGiveBackYoungAndPoisson) {
    const SoilElasticity e = elasticityFromBiaxialSlopes(54.945055e6, -0.3 / 0.7);
    ASSERT_TRUE(e.ok) << e.message;
    EXPECT_NEAR(e.poissonRatio, 0.3, 1e-9);
    EXPECT_NEAR(e.youngModulusPa, 50e6, 1.0);
    EXPECT_NEAR(e.planeStrainModulusPa, 54.945055e6, 1e-6);
}

TEST(PlaneStrainElasticity, ModulusRatioGivesBackYoungAndPoisson) {
    const SoilElasticity e = elasticityFromModulusRatio(54.945055e6, 67.307692e6);
    ASSERT_TRUE(e.ok) << e.message;
    EXPECT_NEAR(e.poissonRatio, 0.3, 1e-7);
    EXPECT_NEAR(e.youngModulusPa, 50e6, 5.0);
}

// The study's Table 4.8 computed ν from its Tables 4.5 (E_i) and 4.7 (E_oed) by eq. 4.21.
TEST(PlaneStrainElasticity, ModulusRatioReproducesStudyTable) {
    EXPECT_NEAR(elasticityFromModulusRatio(18463.87e3, 20541.20e3).poissonRatio, 0.241, 6e-4);
    EXPECT_NEAR(elasticityFromModulusRatio(518.75e3, 3123.39e3).poissonRatio, 0.477, 6e-4);
    EXPECT_NEAR(elasticityFromModulusRatio(9.50e3, 594.22e3).poissonRatio, 0.498, 6e-4);
    EXPECT_NEAR(elasticityFromModulusRatio(37259.58e3, 39673.88e3).poissonRatio, 0.198, 6e-4);
}

TEST(PlaneStrainElasticity, InadmissibleSlopesAreFlaggedNotThrown) {
    const SoilElasticity stiffBiaxial = elasticityFromModulusRatio(2e6, 1e6);
    EXPECT_FALSE(stiffBiaxial.ok);
    EXPECT_FALSE(stiffBiaxial.message.empty());
    // dε_x/dε_y = −1.2 means ν = 1.2/2.2 = 0.545 > 0.5: a dilating sample, not an elastic one.
    const SoilElasticity dilating = elasticityFromBiaxialSlopes(10e6, -1.2);
    EXPECT_FALSE(dilating.ok);
    EXPECT_NEAR(dilating.poissonRatio, 1.2 / 2.2, 1e-12);
}

}  // namespace
}  // namespace graincal::interpretation
