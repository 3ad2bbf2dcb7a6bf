#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "graincal/calibration/request_spec.hpp"
#include "graincal/contract/calibration_request_table.hpp"
#include "graincal/contract/spec_error.hpp"
#include "request_refusals.hpp"
#include "synthetic_measurements.hpp"

namespace graincal::calibration {
namespace {

CalibrationRequest validRequest() {
    CalibrationRequest r;
    r.targets.peakFrictionDeg = 30.0;
    r.targets.youngModulusPa = 50e6;
    r.targets.poissonRatio = 0.3;
    return r;
}

std::string refusal(const std::function<void(CalibrationRequest&)>& change) {
    return testing::refusalOf(validRequest(), change);
}

TEST(CalibrationRequest, AcceptsTheDefaultsWithATarget) {
    EXPECT_NO_THROW(validateCalibrationRequest(validRequest()));
}

TEST(CalibrationRequest, RefusesBadTargetsNamingTheField) {
    EXPECT_REFUSED_NAMING("targets", [](CalibrationRequest& r) { r.targets = {}; });
    EXPECT_REFUSED_NAMING("targets.friction_deg",
                          [](CalibrationRequest& r) { r.targets.peakFrictionDeg = 90.0; });
    EXPECT_REFUSED_NAMING("targets.friction_deg",
                          [](CalibrationRequest& r) { r.targets.peakFrictionDeg = -1.0; });
    EXPECT_REFUSED_NAMING("targets.residual_friction_deg",
                          [](CalibrationRequest& r) { r.targets.residualFrictionDeg = NAN; });
    EXPECT_REFUSED_NAMING("targets.E_MPa",
                          [](CalibrationRequest& r) { r.targets.youngModulusPa = 0.0; });
    EXPECT_REFUSED_NAMING("targets.poisson",
                          [](CalibrationRequest& r) { r.targets.poissonRatio = 0.5; });
    EXPECT_REFUSED_NAMING("targets.poisson",
                          [](CalibrationRequest& r) { r.targets.poissonRatio = -1.0; });
    EXPECT_REFUSED_NAMING("targets.reference_confining_kPa",
                          [](CalibrationRequest& r) { r.targets.referenceConfiningPa = 0.0; });
}

TEST(CalibrationRequest, RefusesBadTolerancesNamingTheField) {
    EXPECT_REFUSED_NAMING("tolerances.friction_deg",
                          [](CalibrationRequest& r) { r.tolerances.frictionDeg = 0.0; });
    EXPECT_REFUSED_NAMING("tolerances.E_relative",
                          [](CalibrationRequest& r) { r.tolerances.modulusRelative = -0.1; });
    EXPECT_REFUSED_NAMING("tolerances.poisson",
                          [](CalibrationRequest& r) { r.tolerances.poisson = 0.0; });
    EXPECT_REFUSED_NAMING("weights.E",
                          [](CalibrationRequest& r) { r.tolerances.modulusWeight = -1.0; });
    EXPECT_REFUSED_NAMING("weights", [](CalibrationRequest& r) {
        r.tolerances.frictionWeight = r.tolerances.modulusWeight = r.tolerances.poissonWeight = 0;
    });
    // A weight of 0 is allowed while another target carries weight: it is reported only.
    EXPECT_EQ(refusal([](CalibrationRequest& r) { r.tolerances.poissonWeight = 0.0; }),
              "(accepted)");
}

TEST(CalibrationRequest, RefusesABadStressExponentTargetNamingTheField) {
    EXPECT_EQ(refusal([](CalibrationRequest& r) { r.targets.stressExponent = 0.5; }), "(accepted)");
    EXPECT_REFUSED_NAMING("targets.m", [](CalibrationRequest& r) { r.targets.stressExponent = 0; });
    EXPECT_REFUSED_NAMING("targets.m",
                          [](CalibrationRequest& r) { r.targets.stressExponent = 1.2; });
    EXPECT_REFUSED_NAMING("targets.m",
                          [](CalibrationRequest& r) { r.targets.stressExponent = NAN; });
    // m is E50's exponent: without E50^ref (or with another definition of E) it is refused.
    EXPECT_REFUSED_NAMING("targets.m", [](CalibrationRequest& r) {
        r.targets.stressExponent = 0.5;
        r.targets.youngModulusPa.reset();
    });
    EXPECT_REFUSED_NAMING("targets.m", [](CalibrationRequest& r) {
        r.targets.stressExponent = 0.5;
        r.targets.modulusDefinition = ModulusDefinition::Initial;
    });
    EXPECT_REFUSED_NAMING("targets.second_confining_kPa", [](CalibrationRequest& r) {
        r.targets.stressExponent = 0.5;
        r.targets.secondConfiningPa = r.targets.referenceConfiningPa;
    });
    EXPECT_REFUSED_NAMING("targets.second_confining_kPa", [](CalibrationRequest& r) {
        r.targets.stressExponent = 0.5;
        r.targets.secondConfiningPa = -1.0;
    });
    EXPECT_REFUSED_NAMING("tolerances.m", [](CalibrationRequest& r) {
        r.targets.stressExponent = 0.5;
        r.tolerances.stressExponent = 0.0;
    });
    EXPECT_REFUSED_NAMING("weights.m",
                          [](CalibrationRequest& r) { r.tolerances.stressExponentWeight = -1; });
    // Without an m target its second stress is unused and not checked.
    EXPECT_EQ(refusal([](CalibrationRequest& r) {
                  r.targets.secondConfiningPa = r.targets.referenceConfiningPa;
              }),
              "(accepted)");
}

TEST(CalibrationRequest, RefusesABadOedometerModulusNamingTheField) {
    EXPECT_EQ(refusal([](CalibrationRequest& r) { r.targets.oedometerModulusPa = 16e6; }),
              "(accepted)");
    // E_oed^ref alone is a target: the oedometer twins need the reference runs, not E50.
    EXPECT_EQ(refusal([](CalibrationRequest& r) {
                  r.targets = {};
                  r.targets.oedometerModulusPa = 16e6;
              }),
              "(accepted)");
    EXPECT_REFUSED_NAMING("targets.E_oed_MPa",
                          [](CalibrationRequest& r) { r.targets.oedometerModulusPa = 0.0; });
    EXPECT_REFUSED_NAMING("targets.E_oed_MPa",
                          [](CalibrationRequest& r) { r.targets.oedometerModulusPa = NAN; });
    // Stages that do not bracket p_ref, too few, or not increasing.
    const auto withStages = [](std::vector<double> stages) {
        return [stages](CalibrationRequest& r) {
            r.targets.oedometerModulusPa = 16e6;
            r.targets.oedometerStagesPa = stages;
        };
    };
    const std::vector<double> above = {200e3, 400e3, 800e3, 1600e3, 3200e3};
    const std::vector<double> four = {25e3, 50e3, 100e3, 200e3};
    const std::vector<double> unordered = {25e3, 50e3, 200e3, 100e3, 400e3};
    EXPECT_REFUSED_NAMING("targets.oedometer_stages_kPa", withStages(above));
    EXPECT_REFUSED_NAMING("targets.oedometer_stages_kPa", withStages(four));
    EXPECT_REFUSED_NAMING("targets.oedometer_stages_kPa", withStages(unordered));
    EXPECT_EQ(refusal([](CalibrationRequest& r) {
                  r.targets.oedometerModulusPa = 16e6;
                  r.targets.oedometerStagesPa = {25e3, 50e3, 100e3, 200e3, 400e3};
              }),
              "(accepted)");
    // The default stages follow p_ref: 1 MPa is bracketed as 100 kPa is.
    EXPECT_EQ(refusal([](CalibrationRequest& r) {
                  r.targets.oedometerModulusPa = 16e6;
                  r.targets.referenceConfiningPa = 1e6;
              }),
              "(accepted)");
    EXPECT_REFUSED_NAMING("tolerances.E_oed_relative", [](CalibrationRequest& r) {
        r.targets.oedometerModulusPa = 16e6;
        r.tolerances.oedometerModulusRelative = 0.0;
    });
    EXPECT_REFUSED_NAMING("weights.E_oed",
                          [](CalibrationRequest& r) { r.tolerances.oedometerModulusWeight = -1; });
    // Without an E_oed target its stages are unused and not checked.
    EXPECT_EQ(refusal([](CalibrationRequest& r) { r.targets.oedometerStagesPa = {1.0}; }),
              "(accepted)");
}

/// The pointer of the SpecError that reading `spec` throws.
std::string refusedPointer(const nlohmann::json& spec) {
    try {
        calibration::readCalibrationSpec(spec);
    } catch (const contract::SpecError& e) {
        return e.field();
    }
    return "(accepted)";
}

TEST(CalibrationRequest, TheServiceRefusesABadStressExponentWithItsPointer) {
    using nlohmann::json;
    EXPECT_EQ(refusedPointer({{"targets", {{"E_MPa", 60}, {"m", 0.5}}}}), "(accepted)");
    EXPECT_EQ(refusedPointer({{"targets", {{"m", 0.5}}}}), "/targets/m");
    EXPECT_EQ(refusedPointer({{"targets", {{"E_MPa", 60}, {"m", 1.5}}}}), "/targets/m");
    EXPECT_EQ(refusedPointer({{"targets", {{"E_MPa", 60}, {"m", -0.1}}}}), "/targets/m");
    EXPECT_EQ(
        refusedPointer({{"targets", {{"E_MPa", 60}, {"m", 0.5}, {"E_definition", "initial"}}}}),
        "/targets/m");
    EXPECT_EQ(refusedPointer({{"targets",
                               {{"E_MPa", 60},
                                {"m", 0.5},
                                {"reference_confining_kPa", 150},
                                {"second_confining_kPa", 150}}}}),
              "/targets/second_confining_kPa");
    EXPECT_EQ(
        refusedPointer({{"targets", {{"E_MPa", 60}, {"m", 0.5}}}, {"tolerances", {{"m", 0}}}}),
        "/tolerances/m");
    const auto read = calibration::readCalibrationSpec(
                          {{"targets", {{"E_MPa", 60}, {"m", 0.55}, {"second_confining_kPa", 400}}},
                           {"tolerances", {{"m", 0.04}}}})
                          .request;
    EXPECT_EQ(read.targets.stressExponent, 0.55);
    EXPECT_EQ(read.targets.secondConfiningPa, 400e3);
    EXPECT_EQ(secondConfiningPaOf(read.targets), 400e3);
    EXPECT_EQ(read.tolerances.stressExponent, 0.04);
}

TEST(CalibrationRequest, TheServiceRefusesABadOedometerTargetWithItsPointer) {
    using nlohmann::json;
    EXPECT_EQ(refusedPointer({{"targets", {{"E_oed_MPa", 16}}}}), "(accepted)");
    EXPECT_EQ(refusedPointer({{"targets", {{"E_oed_MPa", -3}}}}), "/targets/E_oed_MPa");
    EXPECT_EQ(refusedPointer(
                  {{"targets",
                    {{"E_oed_MPa", 16}, {"oedometer_stages_kPa", {200, 400, 800, 1600, 3200}}}}}),
              "/targets/oedometer_stages_kPa");
    EXPECT_EQ(refusedPointer(
                  {{"targets", {{"E_oed_MPa", 16}, {"oedometer_stages_kPa", {25, 50, 100, 200}}}}}),
              "/targets/oedometer_stages_kPa");
    EXPECT_EQ(
        refusedPointer(
            {{"targets", {{"E_oed_MPa", 16}, {"oedometer_stages_kPa", {25, 50, -100, 200, 400}}}}}),
        "/targets/oedometer_stages_kPa/2");
    EXPECT_EQ(
        refusedPointer({{"targets", {{"E_oed_MPa", 16}}}, {"tolerances", {{"E_oed_relative", 0}}}}),
        "/tolerances/E_oed_relative");
    EXPECT_EQ(refusedPointer({{"targets", {{"E_oed_MPa", 16}}}, {"weights", {{"E_oed", -1}}}}),
              "/weights/E_oed");
    const auto read =
        calibration::readCalibrationSpec({{"targets", {{"E_MPa", 18}, {"E_oed_MPa", 16}}},
                                          {"tolerances", {{"E_oed_relative", 0.08}}},
                                          {"weights", {{"E_oed", 2}}}})
            .request;
    EXPECT_EQ(read.targets.oedometerModulusPa, 16e6);
    EXPECT_EQ(read.tolerances.oedometerModulusRelative, 0.08);
    EXPECT_EQ(read.tolerances.oedometerModulusWeight, 2.0);
    // Null stages: the soil report's default ones (1 ... 512 kPa at its p_ref 100 kPa) scaled.
    EXPECT_TRUE(read.targets.oedometerStagesPa.empty());
    const std::vector<double> stages = oedometerStagesPaOf(read.targets);
    ASSERT_EQ(stages.size(), 10u);
    EXPECT_DOUBLE_EQ(stages.front(), 1e3);
    EXPECT_DOUBLE_EQ(stages.back(), 512e3);
    const auto at200 = calibration::readCalibrationSpec(
                           {{"targets", {{"E_oed_MPa", 16}, {"reference_confining_kPa", 200}}}})
                           .request;
    EXPECT_DOUBLE_EQ(oedometerStagesPaOf(at200.targets).back(), 1024e3);
    const auto given =
        calibration::readCalibrationSpec(
            {{"targets", {{"E_oed_MPa", 16}, {"oedometer_stages_kPa", {25, 50, 100, 200, 400}}}}})
            .request;
    EXPECT_EQ(given.targets.oedometerStagesPa,
              (std::vector<double>{25e3, 50e3, 100e3, 200e3, 400e3}));
}

TEST(CalibrationRequest, RefusesBoundsOutsideThePhysicalRangesOrReversed) {
    EXPECT_REFUSED_NAMING("bounds.friction_deg", [](CalibrationRequest& r) {
        r.bounds.frictionDeg[0] = 60.0;
        r.bounds.frictionDeg[1] = 20.0;
    });
    EXPECT_REFUSED_NAMING("bounds.friction_deg",
                          [](CalibrationRequest& r) { r.bounds.frictionDeg[1] = 90.0; });
    EXPECT_REFUSED_NAMING("bounds.E_MPa",
                          [](CalibrationRequest& r) { r.bounds.youngModulusPa[0] = 0.0; });
    EXPECT_REFUSED_NAMING("bounds.E_MPa", [](CalibrationRequest& r) {
        r.bounds.youngModulusPa[0] = 1e9;
        r.bounds.youngModulusPa[1] = 1e8;
    });
    EXPECT_REFUSED_NAMING("bounds.poisson",
                          [](CalibrationRequest& r) { r.bounds.poissonRatio[1] = 0.5; });
    EXPECT_REFUSED_NAMING("bounds.rolling_resistance",
                          [](CalibrationRequest& r) { r.bounds.rollingResistance[0] = -0.1; });
}

TEST(CalibrationRequest, RefusesAnEmptyBudgetNamingTheField) {
    EXPECT_REFUSED_NAMING("budget.max_runs", [](CalibrationRequest& r) { r.budget.maxRuns = 0; });
    EXPECT_REFUSED_NAMING("budget.replicates",
                          [](CalibrationRequest& r) { r.budget.replicates = 0; });
    EXPECT_REFUSED_NAMING("budget.max_seconds",
                          [](CalibrationRequest& r) { r.budget.maxSeconds = 0.0; });
}

TEST(CalibrationRequest, CalibrateRefusesBeforeRunningAnything) {
    testing::SyntheticMeasurements lab;
    CalibrationRequest r = validRequest();
    r.budget.maxRuns = 0;
    EXPECT_THROW(calibrate(r, lab), std::invalid_argument);
    EXPECT_EQ(lab.calls(), 0);
}

TEST(CalibrationRequest, StatusHasItsJsonName) {
    EXPECT_EQ(toString(CalibrationStatus::Converged), "converged");
    EXPECT_EQ(toString(CalibrationStatus::Infeasible), "infeasible");
    EXPECT_EQ(toString(CalibrationStatus::BudgetExhausted), "budget_exhausted");
    EXPECT_EQ(toString(CalibrationStatus::Cancelled), "cancelled");
    EXPECT_EQ(toString(StopReason::RunBudget), "run_budget");
    EXPECT_EQ(toString(StopReason::TimeBudget), "time_budget");
    EXPECT_EQ(toString(StopReason::LaboratoryFailed), "laboratory_failed");
    EXPECT_EQ(toString(BoundsRemedy::End::Either), "either");
}

// The definitions' names in the optimizer (its explanation names the request field to ask) are
// the table's choices, in its order.
TEST(CalibrationRequestDefaults, TheDefinitionsNamesAreTheTablesChoices) {
    const auto& table = contract::detail::calibrationRequestTable();
    auto choices = [&](const char* pointer) { return *table.row(pointer).choices.at({}); };
    auto names = [](const auto& all) {
        std::vector<std::string> out;
        for (const auto d : all)
            out.emplace_back(toString(d));
        return out;
    };
    EXPECT_EQ(names(kModulusDefinitions), choices("/targets/E_definition"));
    EXPECT_EQ(names(kFrictionDefinitions), choices("/targets/friction_definition"));
    EXPECT_EQ(names(kPoissonDefinitions), choices("/targets/poisson_definition"));
}

// The optimizer's request structs keep defaults for C++ callers; they are the table's (what the
// service stores for a request that leaves the field out), in SI.
TEST(CalibrationRequestDefaults, TheStructsDefaultsAreTheTables) {
    const auto& table = contract::detail::calibrationRequestTable();
    auto fallback = [&](const char* pointer) { return *table.row(pointer).fallback.at({}); };
    const CalibrationRequest structs;
    // A request with one target and nothing else, read through the table.
    const auto served =
        calibration::readCalibrationSpec({{"targets", {{"friction_deg", 30}}}}).request;
    EXPECT_EQ(structs.targets.modulusDefinition, served.targets.modulusDefinition);
    EXPECT_EQ(structs.targets.frictionDefinition, served.targets.frictionDefinition);
    EXPECT_EQ(structs.targets.poissonDefinition, served.targets.poissonDefinition);
    EXPECT_EQ(structs.targets.referenceConfiningPa,
              fallback("/targets/reference_confining_kPa").get<double>() * 1e3);
    EXPECT_EQ(structs.tolerances.frictionDeg, fallback("/tolerances/friction_deg"));
    EXPECT_EQ(structs.tolerances.modulusRelative, fallback("/tolerances/E_relative"));
    EXPECT_EQ(structs.tolerances.poisson, fallback("/tolerances/poisson"));
    EXPECT_EQ(structs.tolerances.frictionWeight, fallback("/weights/friction"));
    EXPECT_EQ(structs.tolerances.modulusWeight, fallback("/weights/E"));
    EXPECT_EQ(structs.tolerances.poissonWeight, fallback("/weights/poisson"));
    EXPECT_EQ(structs.tolerances.stressExponent, fallback("/tolerances/m"));
    EXPECT_EQ(structs.tolerances.stressExponentWeight, fallback("/weights/m"));
    EXPECT_TRUE(fallback("/targets/second_confining_kPa").is_null());
    EXPECT_FALSE(served.targets.secondConfiningPa.has_value());
    EXPECT_EQ(secondConfiningPaOf(served.targets), 4.0 * served.targets.referenceConfiningPa);
    EXPECT_FALSE(served.targets.stressExponent.has_value());
    EXPECT_EQ(structs.tolerances.oedometerModulusRelative, fallback("/tolerances/E_oed_relative"));
    EXPECT_EQ(structs.tolerances.oedometerModulusWeight, fallback("/weights/E_oed"));
    EXPECT_TRUE(fallback("/targets/oedometer_stages_kPa").is_null());
    EXPECT_TRUE(served.targets.oedometerStagesPa.empty());
    EXPECT_FALSE(served.targets.oedometerModulusPa.has_value());
    for (int end = 0; end < 2; ++end) {
        EXPECT_EQ(structs.bounds.frictionDeg[end], fallback("/bounds/friction_deg")[end]);
        EXPECT_EQ(structs.bounds.youngModulusPa[end],
                  fallback("/bounds/E_MPa")[end].get<double>() * 1e6);
        EXPECT_EQ(structs.bounds.poissonRatio[end], fallback("/bounds/poisson")[end]);
        EXPECT_EQ(structs.bounds.rollingResistance[end],
                  fallback("/bounds/rolling_resistance")[end]);
    }
    EXPECT_EQ(structs.budget.maxRuns, fallback("/budget/max_runs"));
    EXPECT_EQ(structs.budget.maxSeconds, fallback("/budget/max_minutes").get<double>() * 60);
    EXPECT_EQ(structs.budget.replicates, fallback("/budget/replicates"));
}

}  // namespace
}  // namespace graincal::calibration
