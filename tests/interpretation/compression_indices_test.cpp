#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "graincal/interpretation/compression_indices.hpp"
#include "synthetic_curves.hpp"

namespace graincal::interpretation {
namespace {

using testing::bentCompression;
using testing::oedometerStresses;
using testing::withNoise;

std::vector<double> strainCurve(double width) {
    std::vector<double> strain;
    for (double s : oedometerStresses()) {
        strain.push_back(bentCompression(s, 0.002, 0.05, 3e6, width));
    }
    return strain;
}

TEST(CompressionIndices, RecoversStrainIndicesFromBilinearCurve) {
    const auto stress = oedometerStresses();
    const CompressionIndices indices = strainCompressionIndices(stress, strainCurve(1e-4));
    ASSERT_TRUE(indices.ok) << indices.message;
    EXPECT_NEAR(indices.recompressionIndex, 0.002, 0.01 * 0.002);
    EXPECT_NEAR(indices.virginCompressionIndex, 0.05, 0.01 * 0.05);
    // Only stages 12 (4.1 MPa) and beyond lie on the virgin line.
    EXPECT_GE(indices.virginFirstStage, 12u);
    EXPECT_NEAR(indices.breakStressPa, 3e6, 0.05 * 3e6);
    // The virgin line passes through the corner, where the recompression line has reached
    // 0.002 · log10(3 MPa / 1 kPa).
    EXPECT_NEAR(indices.virginLine.valueAt(3e6), 0.002 * std::log10(3e3), 1e-9);
}

TEST(CompressionIndices, RecoversVoidRatioIndicesFromBilinearCurve) {
    const auto stress = oedometerStresses();
    std::vector<double> voidRatio;
    for (double strain : strainCurve(1e-4))
        voidRatio.push_back(0.6 - strain);
    const CompressionIndices indices = voidRatioCompressionIndices(stress, voidRatio);
    ASSERT_TRUE(indices.ok) << indices.message;
    EXPECT_NEAR(indices.recompressionIndex, 0.002, 0.01 * 0.002);
    EXPECT_NEAR(indices.virginCompressionIndex, 0.05, 0.01 * 0.05);
    EXPECT_LT(indices.virginLine.slopePerDecade, 0.0);
}

TEST(CompressionIndices, ToleratesSmoothBendBetweenTheLines) {
    const CompressionIndices indices =
        strainCompressionIndices(oedometerStresses(), strainCurve(0.15));
    ASSERT_TRUE(indices.ok);
    EXPECT_NEAR(indices.recompressionIndex, 0.002, 0.05 * 0.002);
    EXPECT_NEAR(indices.virginCompressionIndex, 0.05, 0.03 * 0.05);
}

TEST(CompressionIndices, ToleratesStrainNoise) {
    const auto strain = withNoise(strainCurve(0.15), 2e-4, 3);
    const CompressionIndices indices = strainCompressionIndices(oedometerStresses(), strain);
    ASSERT_TRUE(indices.ok);
    EXPECT_NEAR(indices.recompressionIndex, 0.002, 0.25 * 0.002);
    EXPECT_NEAR(indices.virginCompressionIndex, 0.05, 0.05 * 0.05);
}

// e0 = 0.04 with λ = 0.05: e falls to zero near 14 MPa, so the last two stages are left out.
TEST(CompressionIndices, VoidRatioIndicesUseOnlyStagesWithPositiveVoidRatio) {
    const auto stress = oedometerStresses();
    std::vector<double> voidRatio;
    std::size_t firstNonPositive = stress.size();
    for (std::size_t i = 0; i < stress.size(); ++i) {
        voidRatio.push_back(0.04 - bentCompression(stress[i], 0.002, 0.05, 3e6, 1e-4));
        if (voidRatio.back() <= 0.0 && firstNonPositive == stress.size()) firstNonPositive = i;
    }
    ASSERT_LT(firstNonPositive, stress.size());
    const CompressionIndices indices = voidRatioCompressionIndices(stress, voidRatio);
    EXPECT_LT(indices.virginLastStage, firstNonPositive);
    EXPECT_NE(indices.message.find("e <= 0 left out"), std::string::npos);
}

TEST(CompressionIndices, FlagsCurveSteepestAtItsStart) {
    const auto stress = oedometerStresses();
    std::vector<double> strain;
    for (double s : stress)
        strain.push_back(0.05 * std::log10(s / 1e3) / (1.0 + std::log10(s / 1e3)));
    const CompressionIndices indices = strainCompressionIndices(stress, strain);
    EXPECT_FALSE(indices.ok);
    EXPECT_NE(indices.message.find("steepest at its start"), std::string::npos) << indices.message;
}

TEST(CompressionIndices, FlagsCurveThatNeverCompresses) {
    const auto stress = oedometerStresses();
    const std::vector<double> strain(stress.size(), 0.01);
    const CompressionIndices indices = strainCompressionIndices(stress, strain);
    EXPECT_FALSE(indices.ok);
    EXPECT_FALSE(indices.message.empty());
}

}  // namespace
}  // namespace graincal::interpretation
