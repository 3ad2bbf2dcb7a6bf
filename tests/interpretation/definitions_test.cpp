// The definitions a calibration target can name, each against values computed by hand: the
// secant ν at half the peak, the measured (smoothed) peak of σ1/σ3, and an unload–reload loop's
// E_ur and ν_ur.
#include "graincal/interpretation/initial_slope.hpp"
#include "graincal/interpretation/mobilised_friction.hpp"
#include "graincal/interpretation/unload_reload.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace graincal::optimizer {
namespace {

TEST(SecantSlope, InterpolatesBetweenTheRecordsAroundTheStrain) {
    // ε_v = 0.6 ε − 20 ε² sampled every 0.001: at ε = 0.0025, halfway between 0.002 (ε_v =
    // 0.00112) and 0.003 (0.00162), ε_v = 0.00137 and the secant 0.548 (the curve's own secant,
    // 0.55, differs by the chord's sag 20 · 0.0005²/0.0025).
    std::vector<double> e, v;
    for (int k = 0; k <= 10; ++k) {
        e.push_back(0.001 * k);
        v.push_back(0.6 * e.back() - 20 * e.back() * e.back());
    }
    EXPECT_NEAR(secantSlope(e, v, 0.0025), 0.548, 1e-12);
    EXPECT_NEAR(secantSlope(e, v, 0.004), 0.6 - 20 * 0.004, 1e-12);
    EXPECT_TRUE(std::isnan(secantSlope(e, v, 0.0)));
    EXPECT_TRUE(std::isnan(secantSlope(e, v, 0.02)));
    EXPECT_THROW(secantSlope(e, std::vector<double>{1.0}, 0.001), std::invalid_argument);
}

TEST(MeasuredPeak, IsTheLargestRunningMeanOfSigma1OverSigma3) {
    // σ3 on the walls 100 kPa but 90 kPa at one record; σ1 rises to 300 kPa with one spike
    // of 400 kPa at ε = 0.03. Records every 0.0025, window ±0.0025: three records each.
    const std::vector<double> e{0, 0.0025, 0.005, 0.0075, 0.01, 0.0125, 0.015};
    const std::vector<double> s1{100e3, 200e3, 280e3, 300e3, 400e3, 290e3, 280e3};
    const std::vector<double> s3{100e3, 100e3, 100e3, 100e3, 100e3, 90e3, 100e3};
    // Ratios 1, 2, 2.8, 3, 4, 3.2222, 2.8. Means of three: at 0.0075 (2.8 + 3 + 4)/3 = 3.2667;
    // at 0.01 (3 + 4 + 3.2222)/3 = 3.4074; at 0.0125 (4 + 3.2222 + 2.8)/3 = 3.3407.
    const auto peak = measuredPeakFriction(e, s1, s3, 0.0025 + 1e-12);
    ASSERT_TRUE(peak.ok);
    const double ratio = (3.0 + 4.0 + 290.0 / 90.0) / 3.0;
    EXPECT_NEAR(peak.stressRatio, ratio, 1e-12);
    EXPECT_EQ(peak.index, 4u);
    EXPECT_DOUBLE_EQ(peak.axialStrain, 0.01);
    EXPECT_NEAR(peak.frictionDeg, std::asin((ratio - 1) / (ratio + 1)) * 180 / std::numbers::pi,
                1e-12);
    EXPECT_NEAR(peak.frictionDeg, 33.11, 0.01);
    // No smoothing: the spike itself, sin φ = 3/5.
    EXPECT_NEAR(measuredPeakFriction(e, s1, s3, 0.0).frictionDeg, 36.8699, 1e-4);
    EXPECT_THROW(measuredPeakFriction(e, s1, std::vector<double>{1.0}, 0.0), std::invalid_argument);
}

TEST(UnloadReload, TheLoopsChordGivesPlaneStrainAndTriaxialElasticity) {
    // A (0.01, 0.004, 120 kPa) down to B (0.0095, 0.0037, 60 kPa) and back to C (0.0101,
    // 0.00405, 120 kPa), points between them ignored. Top = mean of A and C: Δε1 = 0.00055,
    // Δε_v = 0.000325, Δq = 60 kPa: M = 109.0909 MPa, s = 0.590909.
    const std::vector<double> e{0.01, 0.0098, 0.0095, 0.0099, 0.0101};
    const std::vector<double> v{0.004, 0.0039, 0.0037, 0.0039, 0.00405};
    const std::vector<double> q{120e3, 100e3, 60e3, 100e3, 120e3};
    const auto plane = unloadReloadElasticity(e, v, q, 2, true);
    ASSERT_TRUE(plane.ok) << plane.message;
    EXPECT_NEAR(plane.loadingSlopePa, 60e3 / 0.00055, 1e-3);
    EXPECT_NEAR(plane.volumetricSlope, 0.000325 / 0.00055, 1e-12);
    // Plane strain: ν = (1 − s)/(2 − s) = 0.290323, E = M (1 − ν²) = 99.8959 MPa.
    EXPECT_NEAR(plane.poissonRatio, 0.290323, 1e-6);
    EXPECT_NEAR(plane.youngModulusPa, 99.89594e6, 10.0);
    // Triaxial: ν = (1 − s)/2 = 0.204545, E = M.
    const auto triaxial = unloadReloadElasticity(e, v, q, 2, false);
    ASSERT_TRUE(triaxial.ok);
    EXPECT_NEAR(triaxial.poissonRatio, 0.204545, 1e-6);
    EXPECT_NEAR(triaxial.youngModulusPa, 109.0909e6, 100.0);
}

TEST(UnloadReload, ALoopThatDoesNotCloseUpwardIsNotOkAndBadIndicesThrow) {
    const std::vector<double> e{0.01, 0.0105, 0.01}, v{0.004, 0.004, 0.004}, q{120e3, 60e3, 120e3};
    EXPECT_FALSE(unloadReloadElasticity(e, v, q, 1, true).ok);
    // s = 3: ν = (1 − s)/(2 − s) = 2, no elastic solid.
    const std::vector<double> e2{0.01, 0.009, 0.01}, v2{0.004, 0.001, 0.004};
    EXPECT_FALSE(unloadReloadElasticity(e2, v2, q, 1, true).ok);
    EXPECT_THROW(unloadReloadElasticity(e, v, q, 0, true), std::invalid_argument);
    EXPECT_THROW(unloadReloadElasticity(e, v, q, 2, true), std::invalid_argument);
}

}  // namespace
}  // namespace graincal::optimizer
