#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "graincal/calibration/correlations.hpp"
#include "graincal/interpretation/janbu.hpp"
#include "synthetic_measurements.hpp"

namespace graincal::calibration {
namespace {

using testing::SyntheticModel;

const std::vector<double> kStudyFriction = {0, 5, 10, 15, 30, 45, 60, 75, 89};
const std::vector<double> kStudyStresses = {1e3, 5e3, 10e3, 50e3, 100e3, 500e3};

Measurement measurement(double frictionDeg, double youngModulusPa, double confiningPa,
                        std::uint64_t seed, const MacroResponse& response) {
    Measurement m;
    m.request.parameters.frictionDeg = frictionDeg;
    m.request.parameters.youngModulusPa = youngModulusPa;
    m.request.confiningPa = confiningPa;
    m.request.seed = seed;
    m.response = response;
    return m;
}

/// The study's sweep (E_p = 800 MPa) answered by the synthetic model.
std::vector<Measurement> studySweep(const SyntheticModel& model, std::vector<double> stresses) {
    std::vector<Measurement> out;
    for (double f : kStudyFriction) {
        for (double s : stresses) {
            Measurement m = measurement(f, 800e6, s, 1, {});
            m.response = model.respond(m.request);
            out.push_back(m);
        }
    }
    return out;
}

TEST(RationalSaturation, RecoversTheStudysPeakAndResidualFrictionLaws) {
    std::vector<double> peak;
    std::vector<double> residual;
    for (double f : kStudyFriction) {
        peak.push_back(4.97 + 17.49 * f / (10.756 + 0.37 * f));
        residual.push_back(5.00 + 270.404 * f / (91.5 + 21.41 * f));
    }
    const RationalSaturationFit p = fitRationalSaturation(kStudyFriction, peak);
    EXPECT_NEAR(p.a, 4.97, 1e-4);
    EXPECT_NEAR(p.b, 17.49 / 0.37, 1e-3);
    EXPECT_NEAR(p.c, 10.756 / 0.37, 1e-3);
    EXPECT_NEAR(p.quality.rSquared, 1.0, 1e-12);
    const RationalSaturationFit r = fitRationalSaturation(kStudyFriction, residual);
    EXPECT_NEAR(r.a, 5.00, 1e-4);
    EXPECT_NEAR(r.b, 270.404 / 21.41, 1e-3);
    EXPECT_NEAR(r.c, 91.5 / 21.41, 1e-3);
}

TEST(Correlations, PeakFrictionFromMeasurementsStatesItsDomain) {
    const std::vector<Measurement> sweep =
        studySweep(SyntheticModel::study(), {50e3, 100e3, 200e3});
    const Correlation c = correlatePeakFriction(sweep);
    ASSERT_TRUE(c.quality.ok) << c.quality.message;
    EXPECT_NEAR(c.parameter("a"), 4.97, 1e-3);
    EXPECT_NEAR(c.parameter("b"), 47.27, 1e-2);
    EXPECT_NEAR(c.parameter("c"), 29.07, 1e-2);
    EXPECT_EQ(c.quality.pointCount, 27u);
    EXPECT_EQ(c.validity,
              "valid for φ_μ in [0, 89] deg, σ_c in [50, 200] kPa; at E_p = 800 MPa, ν_p = 0.25, "
              "μ_r = 0");
    ASSERT_EQ(c.ranges.size(), 2u);
    EXPECT_EQ(c.ranges[0].name, "friction_deg");
    EXPECT_EQ(c.ranges[1].max, 200.0);
    EXPECT_THROW(c.parameter("d"), std::out_of_range);
}

TEST(Correlations, NoisyFrictionStillGivesTheLaw) {
    SyntheticModel noisy = SyntheticModel::study();
    noisy.frictionNoiseDeg = 0.3;
    std::vector<Measurement> sweep;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        for (double f : kStudyFriction) {
            Measurement m = measurement(f, 800e6, 100e3, seed, {});
            m.response = noisy.respond(m.request);
            sweep.push_back(m);
        }
    }
    const Correlation c = correlateResidualFriction(sweep);
    ASSERT_TRUE(c.quality.ok);
    EXPECT_GT(c.quality.rSquared, 0.98);
    const double at30 = c.parameter("a") + c.parameter("b") * 30.0 / (c.parameter("c") + 30.0);
    EXPECT_NEAR(at30, SyntheticModel::study().residualFriction({30.0, 800e6, 0.25, 0.0}), 0.5);
}

TEST(Correlations, JanbuLawAndItsDependenceOnParticleFriction) {
    // E_i = K p_a (σ/p_a)^n with K = 2 + 0.17 φ_μ and n = 0.88 − 0.1 ln(φ_μ + 1).
    std::vector<Measurement> data;
    for (double f : {5.0, 15.0, 30.0, 45.0, 60.0}) {
        const double k = 2.0 + 0.17 * f;
        const double n = 0.88 - 0.1 * std::log(f + 1.0);
        for (double s : kStudyStresses) {
            MacroResponse r;
            r.ok = true;
            r.initialModulusPa = k * interpretation::kAtmosphericPressurePa *
                                 std::pow(s / interpretation::kAtmosphericPressurePa, n);
            data.push_back(measurement(f, 800e6, s, 1, r));
        }
    }
    const std::vector<Correlation> janbu = correlateJanbu(data);
    ASSERT_EQ(janbu.size(), 5u + 2u);
    EXPECT_EQ(janbu[0].name, "janbu_initial_modulus");
    EXPECT_NEAR(janbu[0].parameter("K"), 2.0 + 0.17 * 5.0, 1e-9);
    EXPECT_NEAR(janbu[0].parameter("n"), 0.88 - 0.1 * std::log(6.0), 1e-12);
    EXPECT_NE(janbu[0].validity.find("σ_c in [1, 500] kPa"), std::string::npos)
        << janbu[0].validity;
    const Correlation& k = janbu[5];
    const Correlation& n = janbu[6];
    EXPECT_EQ(k.name, "janbu_K");
    EXPECT_NEAR(k.parameter("a"), 2.0, 1e-9);
    EXPECT_NEAR(k.parameter("b"), 0.17, 1e-11);
    EXPECT_EQ(n.name, "janbu_n");
    EXPECT_NEAR(n.parameter("a"), 0.88, 1e-11);
    EXPECT_NEAR(n.parameter("b"), 0.1, 1e-11);
    EXPECT_NE(n.validity.find("φ_μ in [5, 60] deg"), std::string::npos) << n.validity;
}

TEST(Correlations, PoissonRatioAgainstFrictionAndConfiningStress) {
    std::vector<Measurement> data;
    for (double f : {10.0, 20.0, 40.0, 60.0}) {
        for (double s : {50e3, 100e3, 200e3, 400e3}) {
            MacroResponse r;
            r.ok = true;
            r.poissonRatio =
                0.5 - 0.003 * f - 0.02 * std::log(s / interpretation::kAtmosphericPressurePa);
            data.push_back(measurement(f, 800e6, s, 1, r));
        }
    }
    const Correlation c = correlatePoisson(data);
    ASSERT_TRUE(c.quality.ok);
    EXPECT_NEAR(c.parameter("a"), 0.5, 1e-12);
    EXPECT_NEAR(c.parameter("b"), -0.003, 1e-14);
    EXPECT_NEAR(c.parameter("c"), -0.02, 1e-13);
    EXPECT_NEAR(c.quality.rSquared, 1.0, 1e-12);
}

TEST(Correlations, StiffnessScalingIsFittedAndCheckedOnAHeldOutParticleModulus) {
    const SyntheticModel model = SyntheticModel::study();  // E50 ∝ E_p^(2/3) σ_c^(1/3)
    std::vector<Measurement> data;
    for (double f : {20.0, 40.0}) {
        for (double e : {300e6, 1e9, 3e9, 10e9}) {
            Measurement m = measurement(f, e, 100e3, 1, {});
            m.response = model.respond(m.request);
            data.push_back(m);
        }
    }
    const Correlation c = correlateStiffnessScaling(data, ModulusDefinition::Secant50);
    ASSERT_TRUE(c.quality.ok) << c.quality.message;
    EXPECT_NEAR(c.parameter("m"), 1.0 / 3.0, 1e-9);
    ASSERT_EQ(c.checks.size(), 8u);  // each E_p left out, at both φ_μ
    for (const CorrelationCheck& check : c.checks) {
        EXPECT_NEAR(check.relativeError, 0.0, 1e-9) << check.description;
    }
    EXPECT_NE(c.checks.front().description.find("left out"), std::string::npos);

    // With noise the held-out predictions are as good as the noise.
    SyntheticModel noisy = SyntheticModel::study();
    noisy.modulusNoise = 0.03;
    for (Measurement& m : data)
        m.response = noisy.respond(m.request);
    const Correlation n = correlateStiffnessScaling(data, ModulusDefinition::Secant50);
    EXPECT_NEAR(n.parameter("m"), 1.0 / 3.0, 0.03);
    for (const CorrelationCheck& check : n.checks)
        EXPECT_LT(std::abs(check.relativeError), 0.15) << check.description;
}

TEST(Correlations, TooLittleDataIsSaidNotThrown) {
    std::vector<Measurement> one = {measurement(30.0, 800e6, 100e3, 1, {})};
    one[0].response = SyntheticModel::study().respond(one[0].request);
    const Correlation c = correlatePeakFriction(one);
    EXPECT_FALSE(c.quality.ok);
    EXPECT_FALSE(c.quality.message.empty());
    EXPECT_FALSE(correlateStiffnessScaling(one, ModulusDefinition::Initial).quality.ok);
    EXPECT_TRUE(fitCorrelations(one).empty());
}

TEST(Correlations, FitCorrelationsGivesEverythingTheSweepSupports) {
    std::vector<Measurement> data = studySweep(SyntheticModel::study(), {50e3, 100e3, 200e3});
    for (double f : {15.0, 45.0}) {
        Measurement m = measurement(f, 5e9, 100e3, 1, {});
        m.response = SyntheticModel::study().respond(m.request);
        data.push_back(m);
    }
    Measurement failed = measurement(60.0, 800e6, 100e3, 2, {});
    failed.response.reason = "a particle left the box";
    data.push_back(failed);
    const std::vector<Correlation> all = fitCorrelations(data);
    std::vector<std::string> names;
    for (const Correlation& c : all)
        names.push_back(c.name);
    for (const char* wanted :
         {"peak_friction", "residual_friction", "janbu_initial_modulus", "janbu_K", "janbu_n",
          "poisson", "stiffness_scaling_initial", "stiffness_scaling_secant50"}) {
        EXPECT_NE(std::find(names.begin(), names.end(), wanted), names.end()) << wanted;
    }
}

}  // namespace
}  // namespace graincal::calibration
