// Every definition a calibration target can name, as the result reports it, on a known synthetic
// curve whose values are computed by hand: a Duncan–Chang hyperbola q = ε/(1/E + ε/q_ult)
// (E = 30 MPa, q_ult = 200 kPa) to 10 % strain at σ_c = 100 kPa with σ3 measured at 101 kPa,
// ε_v = 0.6 ε − 20 ε² (plane strain), and an unload–reload loop.
#include "graincal/calibration/report_measurements.hpp"
#include "graincal/calibration/request_spec.hpp"
#include "graincal/lab/report.hpp"
#include "graincal/lab/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace graincal::lab {
namespace {

constexpr double E = 30e6, ult = 200e3;
double q(double e) {
    return e / (1 / E + e / ult);
}
double degrees(double sine) {
    return std::asin(sine) * 180 / std::numbers::pi;
}

lab::ShearRecord record(double e1, double ev, double deviator, double sigma3) {
    lab::ShearRecord r;
    r.axialStrain = e1;
    r.volumetricStrain = ev;
    r.lateralStrain = ev - e1;
    r.sigma3Pa = sigma3;
    r.sigma1Pa = sigma3 + deviator;
    r.deviatorPa = deviator;
    return r;
}

nlohmann::json syntheticStage(double volumetricSlope = 0.6) {
    lab::ShearStage stage;
    stage.confiningPa = 100e3;
    for (int k = 0; k <= 190; ++k) {
        const double e = k <= 100 ? 1e-4 * k : 0.01 + 1e-3 * (k - 100);
        stage.curve.push_back(record(e, volumetricSlope * e - 20 * e * e, q(e), 101e3));
    }
    lab::UnloadReloadLoop loop;
    loop.done = true;
    loop.peakFraction = 0.5;
    loop.peakDeviatorPa = q(0.1);
    loop.curve = {record(0.01, 0.004, 120e3, 100e3), record(0.0098, 0.0039, 100e3, 100e3),
                  record(0.0095, 0.0037, 60e3, 100e3), record(0.0099, 0.0039, 100e3, 100e3),
                  record(0.0101, 0.00405, 120e3, 100e3)};
    loop.bottom = 2;
    stage.unloadReload = loop;
    lab::ShearTestResult result;
    result.stages.push_back(stage);
    return detail::shearReport(result, true)["stages"][0];
}

TEST(ResultDefinitions, EachFrictionDefinitionMatchesItsHandValue) {
    const auto d = syntheticStage()["definitions"]["friction_deg"];
    // Fitted: the hyperbola's q at 10 %, 187.5 kPa, against σ_c: sin φ = 187.5/387.5.
    EXPECT_NEAR(d["fitted_peak"].get<double>(), degrees(187.5 / 387.5), 0.01);
    // The curve never softens: the residual (fitted, at the largest strain) is the same.
    EXPECT_NEAR(d["residual"].get<double>(), degrees(187.5 / 387.5), 0.01);
    // Measured: the last record's running mean over 9.8, 9.9 and 10 %, against the walls' 101 kPa.
    const double ratio = 1 + (q(0.098) + q(0.099) + q(0.1)) / 3 / 101e3;
    EXPECT_NEAR(d["measured_peak"].get<double>(), degrees((ratio - 1) / (ratio + 1)), 1e-9);
}

TEST(ResultDefinitions, EachPoissonAndModulusDefinitionMatchesItsHandValue) {
    const auto stage = syntheticStage();
    const auto nu = stage["definitions"]["poisson"];
    const auto modulus = stage["definitions"]["E_MPa"];
    // Initial: d ε_v/dε1 = 0.6 at the origin, ν = (1 − 0.6)/(2 − 0.6).
    EXPECT_NEAR(nu["initial"].get<double>(), 0.4 / 1.4, 1e-6);
    EXPECT_DOUBLE_EQ(stage["poisson_ratio"].get<double>(), nu["initial"].get<double>());
    // Secant at half the peak: q = 93.75 kPa at ε50 = 93.75/(30000 (1 − 93.75/200)) = 0.00588235,
    // ε_v/ε = 0.6 − 20 ε50 = 0.482353, ν = 0.517647/1.517647 = 0.341085.
    const double e50 = 93.75e3 / (E * (1 - 93.75 / 200));
    const double s50 = 0.6 - 20 * e50;
    const double nu50 = (1 - s50) / (2 - s50);
    EXPECT_NEAR(nu["secant50"].get<double>(), nu50, 1e-5);
    EXPECT_NEAR(nu50, 0.341085, 1e-6);
    // E50 = 93.75 kPa / ε50 = 15.9375 MPa in plane strain, the soil's E50 (1 − ν50²).
    EXPECT_NEAR(modulus["E50"].get<double>(), 15.9375 * (1 - nu50 * nu50), 1e-3);
    // Initial: the tangent a of q ≈ a ε + b ε² by least squares over the records up to 30 % of
    // the largest q (to ε = 0.0026, 56.25 kPa; the hyperbola's curvature there puts a 4 % below
    // E = 30 MPa), solved here from its normal equations, times (1 − ν_i²).
    double s2 = 0, s3 = 0, s4 = 0, s1y = 0, s2y = 0;
    for (int k = 1; k <= 26; ++k) {
        const double e = 1e-4 * k, y = q(e);
        s2 += e * e, s3 += e * e * e, s4 += e * e * e * e, s1y += e * y, s2y += e * e * y;
    }
    const double tangent = (s1y * s4 - s2y * s3) / (s2 * s4 - s3 * s3);
    EXPECT_NEAR(tangent / E, 0.9614, 5e-4);
    EXPECT_NEAR(modulus["initial"].get<double>(), tangent * (1 - 0.4 / 1.4 * 0.4 / 1.4) / 1e6,
                1e-6);
    // The loop's unloading, first half (q from 120 kPa down to 90 kPa): A (0.01, 0.004, 120 kPa)
    // and (0.0098, 0.0039, 100 kPa): M = 20 kPa / 0.0002 = 100 MPa, s = 0.5; its reloading's,
    // from B (0.0095, 0.0037, 60 kPa) to the next point (0.0099, 0.0039, 100 kPa): M = 40 kPa /
    // 0.0004 = 100 MPa, s = 0.5. Shared: ν_ur = 0.5/1.5, E_ur = 100 MPa (1 − ν_ur²) = 88.889 MPa.
    EXPECT_NEAR(nu["unload_reload"].get<double>(), 1.0 / 3.0, 1e-9);
    EXPECT_NEAR(modulus["E_ur"].get<double>(), 100.0 * (1 - 1.0 / 9.0), 1e-6);
    EXPECT_EQ(stage["unload_reload"]["status"], "ok");
    EXPECT_DOUBLE_EQ(stage["unload_reload"]["top_q_kPa"].get<double>(), 120.0);
    EXPECT_DOUBLE_EQ(stage["unload_reload"]["bottom_q_kPa"].get<double>(), 60.0);
    EXPECT_NEAR(stage["unload_reload"]["stiffness_mismatch"].get<double>(), 0.0, 1e-9);
    EXPECT_EQ(stage["unload_reload"]["reloading"]["start_index"], 2);
}

TEST(ResultDefinitions, ANu50OutsideTheElasticRangeSaysWhyItAndE50AreNull) {
    // ε_v = 0.1 ε − 20 ε²: at ε50 = 0.00588 the secant is 0.1 − 20 ε50 = −0.0176, which in plane
    // strain gives ν = (1 − s)/(2 − s) = 0.5044 — already dilating faster than an elastic solid.
    const auto stage = syntheticStage(0.1);
    const double e50 = 93.75e3 / (E * (1 - 93.75 / 200));
    const double s50 = 0.1 - 20 * e50;
    ASSERT_GT((1 - s50) / (2 - s50), 0.5);
    EXPECT_TRUE(stage["definitions"]["poisson"]["secant50"].is_null());
    EXPECT_TRUE(stage["definitions"]["E_MPa"]["E50"].is_null());
    EXPECT_EQ(stage["secant50"]["reason_code"], "secant50_not_isotropic");
    EXPECT_NE(stage["secant50"]["message"].get<std::string>().find("already dilates"),
              std::string::npos);
    EXPECT_NEAR(stage["secant50"]["volumetric_slope"].get<double>(), s50, 1e-5);
    // The dense default (0.6) is measured and carries no reason.
    EXPECT_FALSE(syntheticStage()["secant50"].contains("reason_code"));
}

TEST(ResultDefinitions, TheCalibrationReadsEveryDefinitionOfAResult) {
    const nlohmann::json result = {{"status", "ok"},
                                   {"spec", canonicalLabSpec({{"test", "biaxial"}})},
                                   {"stages", {syntheticStage()}}};
    const auto m = calibration::measurementsOf(result);
    ASSERT_EQ(m.size(), 1u);
    const auto& r = m[0].response;
    const auto& d = result["stages"][0]["definitions"];
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_DOUBLE_EQ(r.peakFrictionDeg, d["friction_deg"]["fitted_peak"].get<double>());
    EXPECT_DOUBLE_EQ(r.measuredPeakFrictionDeg, d["friction_deg"]["measured_peak"].get<double>());
    EXPECT_DOUBLE_EQ(r.residualFrictionDeg, d["friction_deg"]["residual"].get<double>());
    EXPECT_DOUBLE_EQ(r.poissonRatio, d["poisson"]["initial"].get<double>());
    EXPECT_DOUBLE_EQ(r.poissonSecant50, d["poisson"]["secant50"].get<double>());
    EXPECT_DOUBLE_EQ(r.poissonUnloadReload, d["poisson"]["unload_reload"].get<double>());
    EXPECT_NEAR(r.initialModulusPa, d["E_MPa"]["initial"].get<double>() * 1e6, 1e-6);
    EXPECT_NEAR(r.secantModulus50Pa, d["E_MPa"]["E50"].get<double>() * 1e6, 1e-6);
    EXPECT_NEAR(r.unloadReloadModulusPa, d["E_MPa"]["E_ur"].get<double>() * 1e6, 1e-6);
}

TEST(CalibrationRequestDefinitions, TargetsNameTheirDefinitionsAndBadOnesAreRefused) {
    using nlohmann::json;
    const auto plan =
        calibration::readCalibrationSpec({{"targets",
                                           {{"friction_deg", 32},
                                            {"friction_definition", "measured_peak"},
                                            {"E_MPa", 60},
                                            {"E_definition", "E_ur"},
                                            {"poisson", 0.25},
                                            {"poisson_definition", "unload_reload"}}}});
    const auto& t = plan.request.targets;
    EXPECT_EQ(t.frictionDefinition, calibration::FrictionDefinition::MeasuredPeak);
    EXPECT_EQ(t.modulusDefinition, calibration::ModulusDefinition::UnloadReload);
    EXPECT_EQ(t.poissonDefinition, calibration::PoissonDefinition::UnloadReload);
    EXPECT_EQ(plan.canonical["targets"]["poisson_definition"], "unload_reload");
    // Absent: the defaults, written into the canonical request.
    const auto defaults = calibration::readCalibrationSpec({{"targets", {{"friction_deg", 32}}}});
    EXPECT_TRUE(defaults.canonical["targets"]["friction_definition"].is_string());
    EXPECT_TRUE(defaults.canonical["targets"]["poisson_definition"].is_string());
    try {
        calibration::readCalibrationSpec(
            {{"targets", {{"poisson", 0.3}, {"poisson_definition", "tangent"}}}});
        ADD_FAILURE() << "an unknown definition was taken";
    } catch (const contract::SpecError& e) {
        EXPECT_EQ(e.field(), "/targets/poisson_definition");
    }
    try {
        calibration::readCalibrationSpec({{"targets",
                                           {{"friction_deg", 25},
                                            {"friction_definition", "residual"},
                                            {"residual_friction_deg", 25}}}});
        ADD_FAILURE() << "the residual was targeted twice";
    } catch (const contract::SpecError& e) {
        EXPECT_EQ(e.field(), "/targets/residual_friction_deg");
    }
}

}  // namespace
}  // namespace graincal::lab
