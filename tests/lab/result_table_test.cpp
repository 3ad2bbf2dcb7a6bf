// The lab report writes exactly the keys its tables declare (contract/src/result_table.cpp):
// reports of fixed curves, in both modes, fitted and too short, with and without an
// unload-reload loop and a peak-rate part, have no key the tables leave out, none they say is
// always written missing, every value of its declared type, and between them every declared key.
#include "graincal/contract/result_table.hpp"
#include "graincal/lab/report.hpp"
#include "synthetic_curves.hpp"

#include <gtest/gtest.h>

#include <set>

namespace graincal::lab {
namespace {

namespace contract = graincal::contract::detail;
using nlohmann::json;

/// The records of `stage` from `first` on, `count` of them: a loop's branch.
std::vector<lab::ShearRecord> recordsOf(const lab::ShearStage& stage, std::size_t first,
                                        std::size_t count) {
    return {stage.curve.begin() + static_cast<std::ptrdiff_t>(first),
            stage.curve.begin() + static_cast<std::ptrdiff_t>(first + count)};
}

/// Stages that between them reach every key a stage can have.
std::vector<lab::ShearStage> stages() {
    std::vector<lab::ShearStage> out;
    out.push_back(testing::syntheticStage(100e3));
    out.push_back(testing::shortStage(50e3));

    // A completed loop: down from a record to a lower one and back up.
    lab::ShearStage looped = testing::syntheticStage(200e3);
    lab::UnloadReloadLoop loop;
    loop.done = true;
    loop.peakFraction = 0.5;
    loop.peakDeviatorPa = looped.curve[30].deviatorPa * 2;
    const auto up = recordsOf(looped, 10, 6);
    loop.curve.assign(up.rbegin(), up.rend());
    loop.curve.insert(loop.curve.end(), up.begin() + 1, up.end());
    loop.bottom = up.size() - 1;
    loop.steps = 5000;
    looped.unloadReload = loop;
    looped.peakRate = lab::PeakRatePart{0.01, 0.001, 0.04, "peak_passed"};
    out.push_back(looped);

    // A loop the run did not complete, and a peak-rate part that lasted to the end.
    lab::ShearStage cut = testing::syntheticStage(400e3);
    lab::UnloadReloadLoop unfinished;
    unfinished.reason = "cancelled on request";
    unfinished.peakFraction = 0.5;
    unfinished.curve = recordsOf(cut, 20, 2);
    cut.unloadReload = unfinished;
    cut.peakRate = lab::PeakRatePart{0.01, 0.001, std::nullopt, ""};
    out.push_back(cut);

    // A loop that is not elastic: its unloading branch is flat.
    lab::ShearStage flat = testing::syntheticStage(150e3);
    lab::UnloadReloadLoop still = loop;
    for (auto& record : still.curve)
        record = flat.curve[12];
    flat.unloadReload = still;
    out.push_back(flat);

    // A sample that dilates from the start (dev/de1 = -0.5, plane strain nu 0.6): no nu50.
    lab::ShearStage dilating = testing::syntheticStage(300e3);
    for (auto& record : dilating.curve) {
        record.volumetricStrain = -0.5 * record.axialStrain;
        record.lateralStrain = record.volumetricStrain - record.axialStrain;
    }
    out.push_back(dilating);
    return out;
}

/// The mismatches of `value` against `table`, one per line, for a readable failure.
std::string mismatches(const contract::ResultTable& table, const json& value,
                       const std::string& mode, std::set<std::string>& seen) {
    std::string text;
    for (const auto& line : contract::resultMismatches(table, value, mode, &seen))
        text += line + "\n";
    return text;
}

TEST(ResultTable, TheShearReportWritesExactlyTheDeclaredKeys) {
    lab::ShearTestResult shear;
    shear.stages = stages();
    std::set<std::string> seenStage, seenResult;
    for (const bool planeStrain : {true, false}) {
        const std::string mode = planeStrain ? "plane_strain" : "3d";
        const json report = detail::shearReport(shear, planeStrain);
        EXPECT_EQ(mismatches(contract::resultTable("ShearResult"), report, mode, seenResult), "")
            << mode;
        for (std::size_t k = 0; k < report["stages"].size(); ++k)
            EXPECT_EQ(mismatches(contract::resultTable("ShearStage"), report["stages"][k], mode,
                                 seenStage),
                      "")
                << mode << ", stage " << k;
    }
    // A single stage leaves the Janbu law null; the envelopes' rows are reached above.
    lab::ShearTestResult single;
    single.stages = {testing::shortStage(50e3)};
    EXPECT_EQ(mismatches(contract::resultTable("ShearResult"), detail::shearReport(single, true),
                         "plane_strain", seenResult),
              "");

    // Every declared key is written by one of them, but those only a failing fit writes (the
    // deviator fit's message, an elasticity that is not a soil's).
    const std::set<std::string> unreached = {"/fits/deviator/quality/message",
                                             "/elasticity/message"};
    for (const auto& row : contract::resultTable("ShearStage").rows) {
        if (unreached.contains(row.pointer)) continue;
        EXPECT_TRUE(seenStage.contains(row.pointer))
            << row.pointer << " is declared and no stage writes it";
    }
    for (const auto& row : contract::resultTable("ShearResult").rows) {
        if (row.pointer.ends_with("/quality/message")) continue;
        EXPECT_TRUE(seenResult.contains(row.pointer))
            << row.pointer << " is declared and no result writes it";
    }
}

TEST(ResultTable, TheOedometerReportWritesExactlyTheDeclaredKeys) {
    std::set<std::string> seen;
    const auto full = testing::syntheticOedometer();
    EXPECT_EQ(mismatches(contract::resultTable("OedometerResult"), detail::oedometerReport(full),
                         "3d", seen),
              "");
    // Too few loading stages to read anything.
    auto shortRun = full;
    shortRun.stages.resize(3);
    EXPECT_EQ(mismatches(contract::resultTable("OedometerResult"),
                         detail::oedometerReport(shortRun), "3d", seen),
              "");
    for (const auto& row : contract::resultTable("OedometerResult").rows)
        EXPECT_TRUE(seen.contains(row.pointer)) << row.pointer << " is declared and not written";
}

TEST(ResultTable, AKeyTheTableDoesNotDeclareOrAMissingOneOrAnotherTypeIsNamed) {
    lab::ShearTestResult shear;
    shear.stages = {testing::syntheticStage(100e3)};
    json stage = detail::shearReport(shear, true)["stages"][0];
    ASSERT_TRUE(
        contract::resultMismatches(contract::resultTable("ShearStage"), stage, "plane_strain")
            .empty());
    stage["peak"]["extra_kPa"] = 1.0;
    stage.erase("E50_MPa");
    stage["definitions"]["poisson"]["initial"] = "0.3";
    const auto lines =
        contract::resultMismatches(contract::resultTable("ShearStage"), stage, "plane_strain");
    const std::vector<std::string> expected = {
        "/E50_MPa: is declared and not written",
        "/definitions/poisson/initial: is a string, declared a number",
        "/peak/extra_kPa: is written and not declared"};
    EXPECT_EQ(std::set<std::string>(lines.begin(), lines.end()),
              std::set<std::string>(expected.begin(), expected.end()));
    // A key of plane strain is not a 3D stage's.
    shear.stages = {testing::syntheticStage(100e3)};
    const json threeD = detail::shearReport(shear, false)["stages"][0];
    json withPlaneStrainKey = threeD;
    withPlaneStrainKey["elasticity"]["plane_strain_modulus_MPa"] = 10.0;
    EXPECT_EQ(
        contract::resultMismatches(contract::resultTable("ShearStage"), withPlaneStrainKey, "3d"),
        std::vector<std::string>{"/elasticity/plane_strain_modulus_MPa: is written and not "
                                 "declared"});
}

}  // namespace
}  // namespace graincal::lab
