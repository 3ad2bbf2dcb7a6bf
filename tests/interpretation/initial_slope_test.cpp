// The tangent at the origin read from the first points of a curve.
#include "graincal/interpretation/initial_slope.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace graincal::interpretation {
namespace {

TEST(InitialSlope, RecoversTheTangentOfAKnownHyperbolaFromItsFirstPoints) {
    // Duncan–Chang q = ε / (1/E + ε/q_ult), E = 30 MPa, q_ult = 200 kPa, with 0.5 % noise.
    const double e = 30e6, ult = 200e3;
    std::mt19937_64 random(5);
    std::normal_distribution<double> noise(0.0, 0.005);
    std::vector<double> strain, q;
    for (int k = 0; k <= 100; ++k) {
        const double x = 0.0001 * k;
        strain.push_back(x);
        q.push_back(x / (1 / e + x / ult) * (1 + (k ? noise(random) : 0.0)));
    }
    const double upTo = strainAtFractionOfPeak(strain, q, 0.3);
    // q reaches 30 % of its largest value (at ε = 1 %, 120 kPa), 36 kPa, at
    // ε = 36e3 / (E (1 - 36e3 / q_ult)) = 0.00146.
    EXPECT_NEAR(upTo, 0.00146, 0.0002);
    const auto s = initialSlope(strain, q, upTo);
    EXPECT_NEAR(s.slope / e, 1.0, 0.03);
    EXPECT_NEAR(double(s.points), 14.0, 1.0);
    EXPECT_TRUE(s.quality.ok);
}

TEST(InitialSlope, OnePointGivesTheSecantAndNoneSaysSo) {
    const std::vector<double> x{0.0, 0.001, 0.01}, y{0.0, 5.0, 20.0};
    EXPECT_DOUBLE_EQ(initialSlope(x, y, 0.001).slope, 5000.0);
    EXPECT_FALSE(initialSlope(x, y, 0.0).quality.ok);
    EXPECT_THROW(initialSlope(x, std::vector<double>{1.0}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace graincal::interpretation
