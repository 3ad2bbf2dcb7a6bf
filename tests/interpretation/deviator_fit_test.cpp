#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "graincal/interpretation/deviator_fit.hpp"
#include "synthetic_curves.hpp"

namespace graincal::interpretation {
namespace {

using testing::biaxialStrains;
using testing::bruteForceMaximum;
using testing::deviatorCurve;
using testing::sample;
using testing::withNoise;

struct Case {
    double modulus, residual, softening, exponent, strainScale;
};

/// Fits noisy synthetic curves (three seeds) and checks what a laboratory reads from them
/// against the true curve: initial modulus within 5 %, peak within 2 %, strain at peak within
/// 10 %. Noise is Gaussian with a standard deviation of `noiseFraction` × the true peak.
std::vector<DeviatorFit> fitAndCheckAgainstTruth(const Case& c, double noiseFraction) {
    const auto truth = deviatorCurve(c.modulus, c.residual, c.softening, c.exponent, c.strainScale);
    const auto strain = biaxialStrains();
    const auto [truePeakStrain, truePeak] = bruteForceMaximum(truth, 0.0, 0.25);
    std::vector<DeviatorFit> fits;
    for (unsigned seed : {1u, 2u, 3u}) {
        const auto q = withNoise(sample(truth, strain), noiseFraction * truePeak, seed);
        const DeviatorFit fit = fitDeviatorCurve(strain, q);
        EXPECT_TRUE(fit.quality.ok) << fit.quality.message;
        EXPECT_GT(fit.quality.rSquared, 0.97);
        EXPECT_EQ(fit.quality.pointCount, strain.size());
        EXPECT_NEAR(fit.features.initialTangentModulusPa, c.modulus + c.softening,
                    0.05 * (c.modulus + c.softening))
            << "seed " << seed;
        EXPECT_NEAR(fit.features.peakDeviatorPa, truePeak, 0.02 * truePeak) << "seed " << seed;
        EXPECT_NEAR(fit.features.strainAtPeak, truePeakStrain, 0.10 * truePeakStrain)
            << "seed " << seed;
        fits.push_back(fit);
    }
    return fits;
}

// Dense sample: peak near 2 % strain, softening to the hyperbola's 139.5 kPa.
const Case kSoftening{8e6, 150e3, 12e6, 1.5, 0.03};

TEST(DeviatorFit, RecoversSofteningCurveFromNoisyData) {
    for (const DeviatorFit& fit : fitAndCheckAgainstTruth(kSoftening, 0.01)) {
        EXPECT_EQ(fit.choice(), DeviatorModelChoice::Softening);
        EXPECT_TRUE(fit.features.softens);
        // Residual: at 25 % the pulse has decayed and the true curve is the hyperbola alone,
        // 0.25 / (1/8e6 + 0.25/150e3) = 139 535 Pa.
        EXPECT_NEAR(fit.features.residualDeviatorPa, 139535.0, 0.03 * 139535.0);
    }
}

TEST(DeviatorFit, RecoversSofteningCurveAtTwoPercentNoise) {
    fitAndCheckAgainstTruth(kSoftening, 0.02);
}

TEST(DeviatorFit, ChoosesHyperbolaWhenCurveDoesNotSoften) {
    const Case c{10e6, 300e3, 0.0, 1.0, 1.0};
    for (const DeviatorFit& fit : fitAndCheckAgainstTruth(c, 0.01)) {
        EXPECT_EQ(fit.choice(), DeviatorModelChoice::Hyperbola);
        EXPECT_FALSE(fit.features.softens);
        EXPECT_NEAR(fit.features.asymptoticResidualPa, 300e3, 0.10 * 300e3);
    }
}

// Brittle: a = 10, the deviator drops from ≈ 190 kPa to 120 kPa within 2 % strain.
TEST(DeviatorFit, RecoversBrittleHighExponentPeak) {
    const Case c{6e6, 120e3, 8e6, 10.0, 0.04};
    for (const DeviatorFit& fit : fitAndCheckAgainstTruth(c, 0.01)) {
        EXPECT_EQ(fit.choice(), DeviatorModelChoice::Softening);
        EXPECT_GT(fit.withPulse.pulseExponent, 5.0);
    }
}

// A particle shooting off a wall: one record five times the peak. The fit must leave it out and
// read the curve as if it were not there.
TEST(DeviatorFit, LeavesOutSingleSpike) {
    const auto truth = deviatorCurve(8e6, 150e3, 12e6, 1.5, 0.03);
    const auto strain = biaxialStrains();
    const auto [truePeakStrain, truePeak] = bruteForceMaximum(truth, 0.0, 0.25);
    auto q = withNoise(sample(truth, strain), 0.01 * truePeak, 4);
    q[40] = 5.0 * truePeak;
    const DeviatorFit fit = fitDeviatorCurve(strain, q);
    ASSERT_EQ(fit.excludedPoints, std::vector<std::size_t>{40});
    EXPECT_EQ(fit.quality.pointCount, strain.size() - 1);
    EXPECT_EQ(fit.choice(), DeviatorModelChoice::Softening);
    EXPECT_NEAR(fit.features.peakDeviatorPa, truePeak, 0.02 * truePeak);
    EXPECT_NEAR(fit.features.initialTangentModulusPa, 20e6, 0.05 * 20e6);
    EXPECT_DOUBLE_EQ(fit.rawPeakDeviatorPa, 5.0 * truePeak);
}

TEST(DeviatorFit, KeepsEveryPointOfCleanRecord) {
    const auto strain = biaxialStrains();
    const auto q = withNoise(sample(deviatorCurve(8e6, 150e3, 12e6, 1.5, 0.03), strain), 2000, 9);
    EXPECT_TRUE(fitDeviatorCurve(strain, q).excludedPoints.empty());
}

TEST(DeviatorFit, RecoversParametersFromNoiselessCurve) {
    const auto truth = deviatorCurve(8e6, 150e3, 12e6, 1.5, 0.03);
    const auto strain = biaxialStrains();
    const DeviatorFit fit = fitDeviatorCurve(strain, sample(truth, strain));
    EXPECT_GT(fit.quality.rSquared, 0.999999);
    EXPECT_NEAR(fit.model.hyperbolaSlope, 8e6, 0.01 * 8e6);
    EXPECT_NEAR(fit.model.hyperbolaAsymptote, 150e3, 0.01 * 150e3);
    EXPECT_NEAR(fit.model.pulseAmplitude, 12e6, 0.01 * 12e6);
    EXPECT_NEAR(fit.model.pulseExponent, 1.5, 0.01 * 1.5);
    EXPECT_NEAR(fit.model.pulseStrain, 0.03, 0.01 * 0.03);
}

// E50 of a hyperbola by hand: the secant modulus at q is 1/(1/E + ε/σ_res) = E (1 − q/σ_res).
// E = 20 MPa, σ_res = 300 kPa, tested to 25 %: q_peak = q(0.25) = 0.25/(5e-8 + 0.25/3e5)
// = 283 018.9 Pa, q50 = 141 509.4 Pa, E50 = 20e6 · (1 − 141509.4/300000) = 10.566 MPa.
TEST(DeviatorFit, SecantModulusAtHalfPeakMatchesHandValue) {
    DeviatorModel model;
    model.hyperbolaSlope = 20e6;
    model.hyperbolaAsymptote = 300e3;
    const DeviatorCurveFeatures exact = describeDeviatorCurve(model, 0.25);
    EXPECT_NEAR(exact.peakDeviatorPa, 283018.9, 0.1);
    EXPECT_NEAR(exact.secantModulus50Pa, 10.5660e6, 1e3);
    EXPECT_NEAR(exact.strainAtHalfPeak, 141509.4 / 10.5660e6, 1e-6);

    const auto strain = biaxialStrains();
    const auto q = withNoise(sample(deviatorCurve(20e6, 300e3, 0.0, 1.0, 1.0), strain), 4000.0, 5);
    const DeviatorFit fit = fitDeviatorCurve(strain, q);
    EXPECT_NEAR(fit.features.secantModulus50Pa, 10.566e6, 0.05 * 10.566e6);
}

TEST(DeviatorFit, ReportsRawPeakBesideFittedPeak) {
    const std::vector<double> strain = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07};
    const std::vector<double> q = {0.0, 50e3, 90e3, 120e3, 100e3, 95e3, 93e3, 92e3};
    const DeviatorFit fit = fitDeviatorCurve(strain, q);
    EXPECT_DOUBLE_EQ(fit.rawPeakDeviatorPa, 120e3);
    EXPECT_DOUBLE_EQ(fit.rawStrainAtPeak, 0.03);
}

TEST(DeviatorFit, FlagsCurveThatNeverRises) {
    const std::vector<double> strain = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06};
    const std::vector<double> q = {0.0, -1.0, -2.0, -1.5, -3.0, -2.0, -2.5};
    const DeviatorFit fit = fitDeviatorCurve(strain, q);
    EXPECT_FALSE(fit.quality.ok);
    EXPECT_FALSE(fit.quality.message.empty());
}

}  // namespace
}  // namespace graincal::interpretation
