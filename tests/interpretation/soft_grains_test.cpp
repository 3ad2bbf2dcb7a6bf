#include <gtest/gtest.h>

#include <vector>

#include "graincal/interpretation/soft_grains.hpp"

namespace graincal::interpretation {
namespace {

// Stage 1 sits exactly on the overlap limit (not flagged), stage 2 exactly on e = 0 (flagged)
// and just over the overlap limit, stage 3 below e = 0, stage 4 over the overlap limit only.
TEST(SoftGrains, FlagsExactlyTheStagesThatCrossTheLimits) {
    const std::vector<double> stress = {1e6, 2e6, 4e6, 8e6, 16e6, 32e6};
    const std::vector<double> voidRatio = {0.2, 0.1, 0.0, -0.01, 0.05, 0.1};
    const std::vector<double> overlap = {0.005, 0.01, 0.0101, 0.002, 0.02, 0.009};
    const auto flags = flagSoftGrains(stress, voidRatio, overlap);
    ASSERT_EQ(flags.size(), 3u);
    EXPECT_EQ(flags[0].stage, 2u);
    EXPECT_TRUE(flags[0].voidRatioNonPositive);
    EXPECT_TRUE(flags[0].overlapTooLarge);
    EXPECT_EQ(flags[1].stage, 3u);
    EXPECT_TRUE(flags[1].voidRatioNonPositive);
    EXPECT_FALSE(flags[1].overlapTooLarge);
    EXPECT_EQ(flags[2].stage, 4u);
    EXPECT_FALSE(flags[2].voidRatioNonPositive);
    EXPECT_TRUE(flags[2].overlapTooLarge);
    for (const SoftGrainFlag& flag : flags) {
        EXPECT_NE(flag.message.find("too soft"), std::string::npos) << flag.message;
        EXPECT_NE(flag.message.find("raise E_p"), std::string::npos) << flag.message;
    }
    EXPECT_DOUBLE_EQ(flags[1].verticalStressPa, 8e6);
}

TEST(SoftGrains, ChecksOnlyVoidRatioWhenOverlapsAreNotRecorded) {
    const std::vector<double> stress = {1e6, 2e6, 4e6};
    const std::vector<double> voidRatio = {0.1, 0.01, -0.02};
    const auto flags = flagSoftGrains(stress, voidRatio, {});
    ASSERT_EQ(flags.size(), 1u);
    EXPECT_EQ(flags[0].stage, 2u);
}

TEST(SoftGrains, HonoursACustomOverlapLimit) {
    const std::vector<double> stress = {1e6, 2e6};
    const std::vector<double> voidRatio = {0.1, 0.1};
    const std::vector<double> overlap = {0.004, 0.006};
    const auto flags = flagSoftGrains(stress, voidRatio, overlap, 0.005);
    ASSERT_EQ(flags.size(), 1u);
    EXPECT_EQ(flags[0].stage, 1u);
}

}  // namespace
}  // namespace graincal::interpretation
