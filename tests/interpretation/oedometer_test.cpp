#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "graincal/interpretation/oedometer_curve.hpp"
#include "synthetic_curves.hpp"

namespace graincal::interpretation {
namespace {

using testing::bentCompression;
using testing::oedometerStresses;

TEST(OedometricModulus, IsTheStageDifferenceAtTheGeometricMeanStress) {
    const std::vector<double> stress = {100e3, 200e3, 400e3};
    const std::vector<double> strain = {0.0, 0.001, 0.0015};
    const auto moduli = oedometricModuli(stress, strain);
    ASSERT_EQ(moduli.size(), 2u);
    EXPECT_NEAR(moduli[0].stressPa, 141421.356, 1e-3);
    EXPECT_NEAR(moduli[0].modulusPa, 1e8, 1e-3);
    EXPECT_NEAR(moduli[1].stressPa, 282842.712, 1e-3);
    EXPECT_NEAR(moduli[1].modulusPa, 4e8, 1e-3);
    EXPECT_EQ(moduli[1].fromStage, 1u);
    EXPECT_EQ(moduli[1].toStage, 2u);
}

TEST(OedometricModulus, SkipsIntervalsWhereStrainDoesNotIncrease) {
    const std::vector<double> stress = {100e3, 200e3, 400e3, 800e3};
    const std::vector<double> strain = {0.0, 0.001, 0.001, 0.002};
    const auto moduli = oedometricModuli(stress, strain);
    ASSERT_EQ(moduli.size(), 2u);
    EXPECT_EQ(moduli[1].fromStage, 2u);
}

// If dσ/dε = K p_a (σ/p_a)^n exactly, ε(σ) = σ^(1−n) p_a^(n−1) / (K (1−n)). For stages that
// double, the stage difference at the geometric mean is the tangent times the constant
// (1−n)(r−1) / ((r^(1−n) − 1) r^(n/2)), r = 2: for n = 0.5 that is 1.015052, so the fit
// returns n exactly and K = 1.015052 K.
TEST(OedometricModulus, JanbuFitOfPowerLawStiffnessIsExactUpToTheSecantFactor) {
    const double k = 200.0;
    const double n = 0.5;
    const double pa = kAtmosphericPressurePa;
    OedometerCurve curve;
    curve.verticalStressPa = oedometerStresses();
    for (double s : curve.verticalStressPa) {
        const double strain = std::pow(s, 1.0 - n) * std::pow(pa, n - 1.0) / (k * (1.0 - n));
        curve.verticalStrain.push_back(strain);
        curve.voidRatio.push_back(0.2);
    }
    const OedometerInterpretation result = interpretOedometer(curve);
    ASSERT_TRUE(result.modulusLaw.quality.ok);
    EXPECT_EQ(result.moduli.size(), 15u);
    EXPECT_NEAR(result.modulusLaw.stressExponent, 0.5, 1e-9);
    EXPECT_NEAR(result.modulusLaw.modulusNumber, 1.0150518 * k, 1e-6 * k);
    EXPECT_NEAR(result.modulusLaw.rSquaredLinear, 1.0, 1e-9);
}

TEST(EarthPressureAtRest, IsLateralOverVerticalStressPerStage) {
    const std::vector<double> vertical = {100e3, 200e3};
    const std::vector<double> lateral = {45e3, 80e3};
    const auto k0 = earthPressureCoefficients(vertical, lateral);
    ASSERT_EQ(k0.size(), 2u);
    EXPECT_DOUBLE_EQ(k0[0], 0.45);
    EXPECT_DOUBLE_EQ(k0[1], 0.4);
}

// A full record: κ_ε = 0.0015, λ_ε = 0.2, σ_p = 2 MPa (sharp corner), e from the strain as
// e = e0 − (1 + e0) ε with e0 = 0.193 (SPEC §2), so e goes negative in the last two stages and
// those are flagged; lateral stress at K0 = 0.45.
TEST(OedometerInterpretation, ReadsIndicesPreconsolidationAndFlagsFromOneRecord) {
    OedometerCurve curve;
    curve.verticalStressPa = oedometerStresses();
    const double e0 = 0.193;
    for (double s : curve.verticalStressPa) {
        const double strain = bentCompression(s, 0.0015, 0.2, 2e6, 1e-4);
        curve.verticalStrain.push_back(strain);
        curve.voidRatio.push_back(e0 - (1.0 + e0) * strain);
        curve.lateralStressPa.push_back(0.45 * s);
    }
    const OedometerInterpretation result = interpretOedometer(curve);
    ASSERT_TRUE(result.strainIndices.ok) << result.strainIndices.message;
    EXPECT_NEAR(result.strainIndices.virginCompressionIndex, 0.2, 0.01 * 0.2);
    EXPECT_NEAR(result.strainIndices.recompressionIndex, 0.0015, 0.01 * 0.0015);
    ASSERT_TRUE(result.preconsolidationFromStrain.ok);
    EXPECT_NEAR(result.preconsolidationFromStrain.preconsolidationStressPa, 2e6, 0.10 * 2e6);
    ASSERT_EQ(result.earthPressureCoefficient.size(), 16u);
    EXPECT_NEAR(result.earthPressureCoefficient[7], 0.45, 1e-12);

    std::size_t nonPositive = 0;
    for (double e : curve.voidRatio)
        nonPositive += e <= 0.0 ? 1 : 0;
    ASSERT_GT(nonPositive, 0u);
    ASSERT_EQ(result.softGrainFlags.size(), nonPositive);
    for (const SoftGrainFlag& flag : result.softGrainFlags) {
        EXPECT_LE(curve.voidRatio[flag.stage], 0.0);
        EXPECT_TRUE(flag.voidRatioNonPositive);
    }
    EXPECT_NE(result.voidRatioIndices.message.find("left out"), std::string::npos);
}

}  // namespace
}  // namespace graincal::interpretation
