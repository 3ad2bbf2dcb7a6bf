#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "graincal/interpretation/compression_indices.hpp"
#include "graincal/interpretation/pacheco_silva.hpp"
#include "synthetic_curves.hpp"

namespace graincal::interpretation {
namespace {

using testing::bentCompression;
using testing::oedometerStresses;

// Recompression 0.002 and virgin 0.05 per decade joined smoothly (0.15 decade) at 3 MPa.
std::vector<double> smoothStrain() {
    std::vector<double> strain;
    for (double s : oedometerStresses())
        strain.push_back(bentCompression(s, 0.002, 0.05, 3e6, 0.15));
    return strain;
}

TEST(PachecoSilva, RecoversPreconsolidationOnStrainCurve) {
    const auto stress = oedometerStresses();
    const auto strain = smoothStrain();
    const CompressionIndices indices = strainCompressionIndices(stress, strain);
    const PachecoSilvaResult result = pachecoSilvaFromStrain(stress, strain, indices.virginLine);
    ASSERT_TRUE(result.ok) << result.message;
    EXPECT_NEAR(result.preconsolidationStressPa, 3e6, 0.10 * 3e6);
    EXPECT_FALSE(result.beforeFirstStage);
}

TEST(PachecoSilva, RecoversPreconsolidationOnVoidRatioCurve) {
    const auto stress = oedometerStresses();
    std::vector<double> voidRatio;
    for (double e : smoothStrain())
        voidRatio.push_back(0.6 - 1.6 * e);
    const CompressionIndices indices = voidRatioCompressionIndices(stress, voidRatio);
    const PachecoSilvaResult result =
        pachecoSilvaFromVoidRatio(stress, voidRatio, indices.virginLine);
    ASSERT_TRUE(result.ok) << result.message;
    EXPECT_NEAR(result.preconsolidationStressPa, 3e6, 0.10 * 3e6);
    EXPECT_NEAR(result.a.value, 0.6, 1e-6);
}

// A curve drawn by hand at σ = 1, 10, 100, 1000, 10000 kPa (log10 σ/kPa = 0…4):
// ε = 0, 0.01, 0.02, 0.12, 0.22; virgin line ε = 0.02 + 0.1 (x − 2).
// A: ε = 0 → x = 1.8. B: the curve at x = 1.8 is 0.01 + 0.8 · 0.01 = 0.018.
// C: 0.018 = 0.02 + 0.1 (x − 2) → x = 1.98, σ_p = 10^1.98 kPa = 95 499.26 Pa.
TEST(PachecoSilva, FollowsHandConstructionStepByStep) {
    const std::vector<double> stress = {1e3, 10e3, 100e3, 1000e3, 10000e3};
    const std::vector<double> strain = {0.0, 0.01, 0.02, 0.12, 0.22};
    const SemiLogLine virgin{0.1, 100e3, 0.02};
    const PachecoSilvaResult result = pachecoSilvaFromStrain(stress, strain, virgin);
    ASSERT_TRUE(result.ok);
    EXPECT_NEAR(result.a.stressPa, 1e3 * std::pow(10.0, 1.8), 1e-6);
    EXPECT_NEAR(result.a.value, 0.0, 1e-15);
    EXPECT_NEAR(result.b.value, 0.018, 1e-12);
    EXPECT_NEAR(result.c.stressPa, 95499.26, 1e-2);
    EXPECT_NEAR(result.preconsolidationStressPa, 95499.26, 1e-2);

    // The same curve as void ratio e = 0.5 − ε: the construction mirrors.
    std::vector<double> voidRatio;
    for (double e : strain)
        voidRatio.push_back(0.5 - e);
    const SemiLogLine virginVoid{-0.1, 100e3, 0.48};
    const PachecoSilvaResult mirrored = pachecoSilvaFromVoidRatio(stress, voidRatio, virginVoid);
    EXPECT_NEAR(mirrored.preconsolidationStressPa, 95499.26, 1e-2);
    EXPECT_NEAR(mirrored.b.value, 0.482, 1e-12);
}

TEST(PachecoSilva, FlagsConstructionStartingBeforeFirstStage) {
    const std::vector<double> stress = {1e3, 10e3, 100e3, 1000e3};
    const std::vector<double> strain = {0.05, 0.06, 0.07, 0.17};
    // ε = 0.17 + 0.05 (log10 σ − 6) meets ε = 0 at σ = 10^2.6 Pa, below the first stage.
    const SemiLogLine virgin{0.05, 1000e3, 0.17};
    const PachecoSilvaResult result = pachecoSilvaFromStrain(stress, strain, virgin);
    ASSERT_TRUE(result.ok);
    EXPECT_TRUE(result.beforeFirstStage);
    EXPECT_NEAR(result.a.stressPa, std::pow(10.0, 2.6), 1e-9);
    EXPECT_NEAR(result.b.value, 0.05, 1e-12);
    EXPECT_NEAR(result.preconsolidationStressPa, std::pow(10.0, 3.6), 1e-6);
}

TEST(PachecoSilva, RejectsVirginLineThatDoesNotCompress) {
    const std::vector<double> stress = {1e3, 10e3, 100e3};
    const std::vector<double> strain = {0.0, 0.01, 0.02};
    const PachecoSilvaResult result = pachecoSilvaFromStrain(stress, strain, {-0.1, 10e3, 0.01});
    EXPECT_FALSE(result.ok);
    EXPECT_FALSE(result.message.empty());
}

}  // namespace
}  // namespace graincal::interpretation
