// The fields a result is read by are the ones its report writes (result_fields.hpp): the report
// of fixed curves reads back through measurementsOf as the numbers it wrote, a stage whose curve
// gave nothing reads as not measured with its reason, and a field the report does not write is
// an error that names it rather than a NaN that drops a calibration target.
#include "graincal/contract/result_fields.hpp"
#include "graincal/calibration/report_measurements.hpp"
#include "graincal/lab/report.hpp"
#include "graincal/lab/runner.hpp"
#include "synthetic_curves.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace graincal::lab {
namespace {

namespace result = contract::result;
using nlohmann::json;

/// A biaxial result as runLab writes it, around the report of `stages`.
json biaxialResult(const std::vector<lab::ShearStage>& stages) {
    json confining = json::array();
    for (const auto& stage : stages)
        confining.push_back(stage.confiningPa / 1e3);
    lab::ShearTestResult shear;
    shear.stages = stages;
    json result = detail::shearReport(shear, true);
    result["status"] = "ok";
    result["reason"] = "";
    result["spec"] = canonicalLabSpec({{"test", "biaxial"}, {"confining_kPa", confining}});
    return result;
}

TEST(ResultFields, EveryFieldTheReadersReadIsWrittenForAFittedAndAnUnfittedStage) {
    const json result = biaxialResult({testing::syntheticStage(100e3), testing::shortStage(50e3)});
    for (std::size_t k = 0; k < 2; ++k)
        for (const auto* field : result::shearStageFields())
            EXPECT_NO_THROW(result::read(result["stages"][k], *field))
                << "stage " << k << " lacks " << field->pointer();
    EXPECT_FALSE(result::readNumber(result["stages"][1], result::stage::peakFrictionDeg));
}

TEST(ResultFields, AReportReadsBackAsTheMeasurementsItWrote) {
    const json result =
        biaxialResult({testing::syntheticStage(50e3), testing::syntheticStage(100e3)});
    const auto measurements = calibration::measurementsOf(result);
    ASSERT_EQ(measurements.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        // The report's public names, spelled out: what a client of the API reads.
        const json& stage = result["stages"][k];
        const auto& r = measurements[k].response;
        EXPECT_TRUE(r.ok) << r.reason;
        EXPECT_EQ(measurements[k].request.confiningPa, stage["confining_kPa"].get<double>() * 1e3);
        const std::pair<double, json> pairs[] = {
            {r.peakFrictionDeg, stage["peak"]["friction_angle_deg"]},
            {r.residualFrictionDeg, stage["residual"]["friction_angle_deg"]},
            {r.initialModulusPa / 1e6, stage["elasticity"]["young_modulus_MPa"]},
            // E50 as its definition pairs it (plane strain: converted with ν50, not ν_initial).
            {r.secantModulus50Pa / 1e6, stage["definitions"]["E_MPa"]["E50"]},
            {r.measuredPeakFrictionDeg, stage["definitions"]["friction_deg"]["measured_peak"]},
            {r.poissonRatio, stage["poisson_ratio"]},
            {r.dilatancyAngleDeg, stage["dilatancy_angle_deg"]},
            {r.porosity, stage["isotropic"]["porosity"]}};
        for (const auto& [read, written] : pairs) {
            ASSERT_TRUE(written.is_number()) << stage.dump();
            EXPECT_TRUE(std::isfinite(read));
            EXPECT_DOUBLE_EQ(read, written.get<double>());
        }
    }
}

// Three records cannot be fitted: the fitted peak and E50 are not measured, but the largest
// mobilised friction of the records (the measured peak's definition) still is, so the stage
// tells a measured-peak target what it reached and leaves the others unmeasured.
TEST(ResultFields, AStageWhoseCurveCouldNotBeFittedGivesOnlyWhatItMeasured) {
    const json result = biaxialResult({testing::shortStage(100e3)});
    const auto measurements = calibration::measurementsOf(result);
    ASSERT_EQ(measurements.size(), 1u);
    const auto& r = measurements[0].response;
    EXPECT_TRUE(r.ok) << r.reason;
    EXPECT_TRUE(std::isnan(r.peakFrictionDeg));
    EXPECT_TRUE(std::isnan(r.secantModulus50Pa));
    // A curve too short to interpret has no dilatancy angle: ψ is not measured, not an error.
    EXPECT_TRUE(std::isnan(r.dilatancyAngleDeg));
    EXPECT_DOUBLE_EQ(
        r.measuredPeakFrictionDeg,
        result["stages"][0]["definitions"]["friction_deg"]["measured_peak"].get<double>());
}

// A stage that measured nothing under any definition (every value null) is not measured at all,
// and says why, while the run it belongs to still reports what it has.
TEST(ResultFields, AStageThatMeasuredNothingIsNotMeasuredAndSaysWhy) {
    json result = biaxialResult({testing::shortStage(100e3)});
    json& stage = result["stages"][0];
    stage["measured_peak"] = nullptr;
    for (auto& [quantity, definitions] : stage["definitions"].items())
        if (definitions.is_object())
            for (auto& [name, value] : definitions.items())
                value = nullptr;
    stage["elasticity"] = nullptr;
    stage["poisson_ratio"] = nullptr;
    const auto measurements = calibration::measurementsOf(result);
    ASSERT_EQ(measurements.size(), 1u);
    const auto& r = measurements[0].response;
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.reason, "the curve could not be interpreted");
    EXPECT_TRUE(std::isnan(r.peakFrictionDeg));
    EXPECT_TRUE(std::isnan(r.measuredPeakFrictionDeg));
    EXPECT_TRUE(std::isnan(r.secantModulus50Pa));
}

TEST(ResultFields, AFieldTheReportDoesNotWriteIsAnErrorNamingIt) {
    const json written =
        biaxialResult({testing::syntheticStage(50e3), testing::syntheticStage(100e3)});
    const std::pair<json::json_pointer, std::string> removals[] = {
        {json::json_pointer("/stages/1/elasticity"), "/stages/1/elasticity"},
        {json::json_pointer("/stages/0/peak/friction_angle_deg"),
         "/stages/0/peak/friction_angle_deg"},
        {json::json_pointer("/stages/0/status"), "/stages/0/status"}};
    for (const auto& [removed, named] : removals) {
        json result = written;
        result[removed.parent_pointer()].erase(removed.back());
        try {
            calibration::measurementsOf(result);
            ADD_FAILURE() << "read a result without " << named;
        } catch (const result::ResultFieldError& e) {
            EXPECT_EQ(e.field(), named) << e.what();
        }
    }
}

}  // namespace
}  // namespace graincal::lab
