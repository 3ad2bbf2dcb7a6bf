// The lab spec is the public contract: defaults filled, units kept, and every bad input refused
// before any simulation with the JSON pointer of the field at fault.
#include "graincal/lab/lab_spec.hpp"
#include "graincal/contract/schema.hpp"
#include "graincal/lab/packability.hpp"
#include "graincal/lab/runner.hpp"
#include "graincal/store/store.hpp"
#include "source_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include <unistd.h>

namespace graincal::lab {
namespace {

using nlohmann::json;

void expectRefused(const json& spec, const std::string& field) {
    try {
        canonicalLabSpec(spec);
        ADD_FAILURE() << "accepted " << spec.dump();
    } catch (const contract::SpecError& e) {
        EXPECT_EQ(e.field(), field) << e.what();
        EXPECT_NE(std::string(e.what()).find(field), std::string::npos);
    }
}

TEST(LabSpec, DefaultsAreTheStudysAndCanonicalFormIsStable) {
    const json canonical = canonicalLabSpec({{"test", "biaxial"}});
    EXPECT_EQ(canonical["mode"], "plane_strain");
    EXPECT_EQ(canonical["material"]["friction_deg"], 30.0);
    EXPECT_EQ(canonical["material"]["E_MPa"], 800.0);
    EXPECT_EQ(canonical["sample"]["width_mm"], 50.0);
    // Density as a relative density (a dense sand, as the study's were), measured on each seed.
    EXPECT_EQ(canonical["sample"]["relative_density"], 0.9);
    EXPECT_TRUE(canonical["sample"]["porosity"].is_null());
    EXPECT_EQ(canonical["confining_kPa"], json::array({100.0}));
    EXPECT_EQ(canonical["axial_strain_max"], 0.25);
    EXPECT_EQ(canonical["sample"]["grading"]["diameters_mm"].size(), 7u);
    // Same test, written differently: same text, so the same cache entry.
    const json a = canonicalLabSpec(
        {{"test", "biaxial"}, {"confining_kPa", 100}, {"material", {{"E_MPa", 800}}}});
    const json b = canonicalLabSpec({{"material", {{"E_MPa", 800.0}, {"friction_deg", 30}}},
                                     {"confining_kPa", {100.0}},
                                     {"test", "biaxial"}});
    EXPECT_EQ(a.dump(), b.dump());
    EXPECT_EQ(a.dump(), canonicalLabSpec(a).dump());
    EXPECT_EQ(testKind(a), "biaxial");
    EXPECT_EQ(canonicalLabSpec({{"test", "triaxial"}})["mode"], "3d");
}

TEST(LabSpec, BadSpecsAreRefusedNamingTheField) {
    expectRefused({{"test", "shear_box"}}, "/test");
    expectRefused({{"material", {{"E_MPa", 800}}}}, "/test");
    expectRefused(json::array({1, 2}), "/");
    expectRefused({{"test", "biaxial"}, {"materail", json::object()}}, "/materail");
    expectRefused({{"test", "biaxial"}, {"material", {{"frction_deg", 30}}}},
                  "/material/frction_deg");
    expectRefused({{"test", "biaxial"}, {"material", {{"E_MPa", "800"}}}}, "/material/E_MPa");
    expectRefused({{"test", "biaxial"}, {"material", {{"E_MPa", -5}}}}, "/material/E_MPa");
    expectRefused({{"test", "biaxial"}, {"material", {{"poisson", 0.5}}}}, "/material/poisson");
    expectRefused({{"test", "biaxial"}, {"material", {{"friction_deg", 90}}}},
                  "/material/friction_deg");
    expectRefused({{"test", "biaxial"}, {"material", {{"restitution_normal", 0}}}},
                  "/material/restitution_normal");
    expectRefused({{"test", "biaxial"}, {"confining_kPa", {100, -5}}}, "/confining_kPa/1");
    expectRefused({{"test", "biaxial"}, {"confining_kPa", json::array()}}, "/confining_kPa");
    expectRefused({{"test", "biaxial"}, {"axial_strain_max", 0}}, "/axial_strain_max");
    expectRefused({{"test", "oedometer"}, {"stages_kPa", {1, 2, -4}}}, "/stages_kPa/2");
    expectRefused({{"test", "oedometer"}, {"confining_kPa", {100}}}, "/confining_kPa");
    expectRefused({{"test", "biaxial"}, {"mode", "3d"}}, "/mode");
    expectRefused({{"test", "biaxial"}, {"sample", {{"porosity", 0.05}}}}, "/sample/porosity");
    expectRefused({{"test", "triaxial"}, {"sample", {{"porosity", 0.16}}}}, "/sample/porosity");
    expectRefused(
        {{"test", "biaxial"},
         {"sample", {{"grading", {{"diameters_mm", {1.0, 0.5}}, {"passing_percent", {50, 100}}}}}}},
        "/sample/grading/diameters_mm");
    expectRefused(
        {{"test", "biaxial"},
         {"sample", {{"grading", {{"diameters_mm", {0.5, 1.0}}, {"passing_percent", {50, 90}}}}}}},
        "/sample/grading/passing_percent");
    expectRefused({{"test", "biaxial"}, {"sample", {{"width_mm", 5}}}}, "/sample");
    expectRefused({{"test", "biaxial"}, {"sample", {{"depth_mm", 5}}}}, "/sample/depth_mm");
    expectRefused({{"test", "biaxial"}, {"sample", {{"seed", 1.5}}}}, "/sample/seed");
    expectRefused({{"test", "biaxial"}, {"numerics", {{"contact_law", "jkr"}}}},
                  "/numerics/contact_law");
    expectRefused({{"test", "biaxial"}, {"numerics", {{"time_step_safety", 0}}}},
                  "/numerics/time_step_safety");
    expectRefused({{"test", "oedometer"}, {"unload_reload", {{"from_kPa", 100}, {"to_kPa", 200}}}},
                  "/unload_reload/to_kPa");
    expectRefused({{"test", "oedometer"}, {"unload_reload", {{"from_kPa", 100}, {"to_kPa", 10}}}},
                  "/unload_reload/from_kPa");
    // The rate about the peak slows the shear; above the ceiling it would speed it up.
    expectRefused(
        {{"test", "biaxial"}, {"inertial_number_max", 1e-3}, {"peak_inertial_number", 2e-3}},
        "/peak_inertial_number");
    expectRefused({{"test", "biaxial"}, {"peak_inertial_number", 0}}, "/peak_inertial_number");
    EXPECT_TRUE(canonicalLabSpec({{"test", "biaxial"},
                                  {"peak_inertial_number", nullptr}})["peak_inertial_number"]
                    .is_null());
    EXPECT_EQ(canonicalLabSpec({{"test", "biaxial"}})["peak_inertial_number"], 2.5e-4);
}

TEST(LabSpec, FieldsOfOtherTestsAndModesAreRefusedSayingWhereTheyBelong) {
    try {
        canonicalLabSpec({{"test", "oedometer"}, {"axial_strain_max", 0.1}});
        ADD_FAILURE() << "accepted";
    } catch (const contract::SpecError& e) {
        EXPECT_EQ(e.field(), "/axial_strain_max");
        EXPECT_NE(std::string(e.what()).find("biaxial and triaxial"), std::string::npos)
            << e.what();
    }
    expectRefused({{"test", "biaxial"}, {"gravity", nullptr}}, "/gravity");
    // null is a value only where the table says so: the walls' friction (the grains').
    EXPECT_TRUE(canonicalLabSpec({{"test", "biaxial"},
                                  {"walls", {{"friction_deg", nullptr}}}})["walls"]["friction_deg"]
                    .is_null());
}

TEST(LabSpec, NumbersAreStoredAsTheUserWroteThem) {
    // The study's grading is declared in mm: no unit round trip adds noise to the default.
    const json defaults = canonicalLabSpec({{"test", "biaxial"}});
    EXPECT_EQ(defaults["sample"]["grading"]["diameters_mm"][1].dump(), "0.9");
    EXPECT_EQ(defaults.dump().find("99999"), std::string::npos) << defaults.dump();
    const json written = canonicalLabSpec(json::parse(
        R"({"test": "biaxial", "sample": {"grading": {"diameters_mm": [0.3, 0.9, 1.1],
            "passing_percent": [0.7, 33.3, 100]}}, "confining_kPa": [0.1, 12.3]})"));
    EXPECT_EQ(written["sample"]["grading"]["diameters_mm"].dump(), "[0.3,0.9,1.1]");
    EXPECT_EQ(written["sample"]["grading"]["passing_percent"].dump(), "[0.7,33.3,100.0]");
    EXPECT_EQ(written["confining_kPa"].dump(), "[0.1,12.3]");
}

TEST(LabSpec, TheThreeDimensionalDefaultsAreTheTables) {
    const json triaxial = canonicalLabSpec({{"test", "triaxial"}});
    EXPECT_EQ(triaxial["sample"]["relative_density"], 0.9);
    EXPECT_EQ(triaxial["sample"]["width_mm"], 15.0);
    EXPECT_EQ(triaxial["sample"]["depth_mm"], 15.0);
    EXPECT_FALSE(triaxial["sample"].contains("thickness_mm"));
    const json oedometer = canonicalLabSpec({{"test", "oedometer"}, {"mode", "3d"}});
    EXPECT_EQ(oedometer["sample"]["relative_density"], 0.9);
    EXPECT_EQ(oedometer["stages_kPa"].size(), 16u);
    EXPECT_EQ(oedometer["stages_kPa"].back(), 32768.0);
}

TEST(LabSpec, SamplesGetTheVerdictsTheyRecord) {
    const json samples = json::parse(sourceFile("tests/lab/lab_spec_samples.json")).at("samples");
    ASSERT_GT(samples.size(), 30u);
    for (const auto& sample : samples) {
        const json& refusedAt = sample.at("refused_at");
        try {
            const json canonical = canonicalLabSpec(sample.at("spec"));
            EXPECT_TRUE(refusedAt.is_null()) << "accepted " << sample.at("spec").dump();
            EXPECT_EQ(canonicalLabSpec(canonical).dump(), canonical.dump());
        } catch (const contract::SpecError& e) {
            EXPECT_EQ(refusedAt, e.field()) << sample.at("spec").dump() << ": " << e.what();
        }
    }
}

/// The README's field listing, one row per field: {pointer: cells}.
std::map<std::string, std::vector<std::string>> listingRows(const std::string& text) {
    std::map<std::string, std::vector<std::string>> rows;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("| `", 0) != 0) continue;
        std::vector<std::string> cells;
        std::size_t from = 1;
        for (auto bar = line.find(" |", from); bar != std::string::npos;
             bar = line.find(" |", from)) {
            std::string cellText = line.substr(from, bar - from);
            cellText.erase(0, cellText.find_first_not_of(' '));
            cells.push_back(cellText);
            from = bar + 2;
        }
        rows[cells.at(0)] = cells;
    }
    return rows;
}

TEST(LabSpec, TheReadmeListsEveryFieldWithTheTablesDefaultAndRange) {
    const std::string readme = sourceFile("README.md");
    const auto begin = readme.find("<!-- lab-spec-fields:begin -->");
    const auto end = readme.find("<!-- lab-spec-fields:end -->");
    ASSERT_NE(begin, std::string::npos);
    ASSERT_NE(end, std::string::npos);
    const auto listed = listingRows(readme.substr(begin, end - begin));
    const auto table = listingRows(contract::labSpecMarkdown());
    ASSERT_GT(table.size(), 40u);
    const std::string fix =
        "; the table (contract/src/lab_spec_table.cpp) is the reference: "
        "`graincal schema --readme README.md` rewrites the listing";
    for (const auto& [field, cells] : table) {
        const auto it = listed.find(field);
        if (it == listed.end()) {
            ADD_FAILURE() << "the README does not list " << field << fix;
            continue;
        }
        EXPECT_EQ(it->second.at(1), cells.at(1)) << field << ": unit" << fix;
        EXPECT_EQ(it->second.at(2), cells.at(2)) << field << ": default" << fix;
        EXPECT_EQ(it->second.at(3), cells.at(3)) << field << ": allowed range" << fix;
        EXPECT_EQ(it->second.at(4), cells.at(4)) << field << ": tests and modes" << fix;
    }
    for (const auto& [field, cells] : listed)
        EXPECT_TRUE(table.contains(field))
            << "the README lists " << field << ", which the table does not have" << fix;
}

// A calibration packs its sample first with packingTestOf (studies.cpp): that must be the
// packing its shear runs then take from the cache, and its trials must land where
// knownUnpackable looks, whatever the spec sets of the grains, the walls and the mode.
TEST(LabSpec, APackingTestOfAShearSpecIsThePackingItsRunsTake) {
    for (const json& given :
         {json{{"test", "biaxial"},
               {"sample", {{"width_mm", 20}, {"height_mm", 40}, {"porosity", 0.18}, {"seed", 1}}},
               {"material", {{"friction_deg", 35}, {"E_MPa", 900}, {"density_kg_m3", 2500}}},
               {"walls", {{"stiffness_factor", 2}}},
               {"confining_kPa", {50, 100}}},
          json{{"test", "triaxial"},
               {"sample",
                {{"width_mm", 12},
                 {"depth_mm", 12},
                 {"height_mm", 24},
                 {"porosity", 0.4},
                 {"seed", 1}}},
               {"material", {{"E_MPa", 2000}}}}}) {
        const json spec = canonicalLabSpec(given);
        const json packing = packingTestOf(spec, 1);
        EXPECT_EQ(packing["test"], "packing");
        const detail::LabPlan shear = detail::readLabSpec(spec);
        const detail::LabPlan packed = detail::readLabSpec(packing);
        EXPECT_EQ(packed.packingKey, shear.packingKey) << packing.dump();
        EXPECT_EQ(packed.relationKey, shear.relationKey) << packing.dump();
        // Another seed is another packing.
        EXPECT_NE(detail::readLabSpec(packingTestOf(spec, 2)).packingKey, shear.packingKey);
    }
}

json patched(json spec, const json& patch) {
    spec.merge_patch(patch);
    return spec;
}

// Results are bit for bit the same on any number of threads (tests/engine/threads_test.cpp), so
// the count is how a run is executed, never what it is: two specs that differ only in
// numerics.threads have one canonical text, so one stored result, whichever came first.
TEST(LabSpec, TheThreadCountIsNoPartOfTheSpecsIdentity) {
    const json sample = {{"width_mm", 20}, {"height_mm", 40}, {"porosity", 0.18}};
    auto biaxialOn = [&](std::optional<int> threads) {
        json spec = {{"test", "biaxial"}, {"sample", sample}, {"confining_kPa", {50}}};
        if (threads)
            spec["numerics"] = {{"threads", *threads}, {"cundall_damping", 0.7}};
        else
            spec["numerics"] = {{"cundall_damping", 0.7}};
        return spec;
    };
    const json one = canonicalLabSpec(biaxialOn(1));
    EXPECT_FALSE(one["numerics"].contains("threads")) << one["numerics"].dump();
    EXPECT_EQ(one["numerics"]["cundall_damping"], 0.7);
    for (const std::optional<int> threads :
         {std::optional<int>{}, std::optional<int>{2}, {3}, {256}})
        EXPECT_EQ(canonicalLabSpec(biaxialOn(threads)).dump(), one.dump()) << threads.value_or(0);
    EXPECT_EQ(canonicalLabSpec(one).dump(), one.dump());
    EXPECT_NE(
        canonicalLabSpec(biaxialOn(2)).dump(),
        canonicalLabSpec(patched(biaxialOn(2), {{"numerics", {{"cundall_damping", 0.6}}}})).dump());
    // Still checked, and still how the run given it is executed.
    expectRefused(biaxialOn(0), "/numerics/threads");
    expectRefused(biaxialOn(257), "/numerics/threads");
    const detail::LabPlan asked = detail::readLabSpec(biaxialOn(3));
    EXPECT_EQ(asked.threads, 3);
    EXPECT_EQ(asked.packing.threads, 3);
    EXPECT_EQ(asked.shear.conditions.threads, 3);
    EXPECT_EQ(detail::readLabSpec(asked.canonical).threads, 1);
    EXPECT_EQ(asked.packingKey, detail::readLabSpec(biaxialOn(1)).packingKey);

    // The store: a result made on 2 threads answers a request on 1, and one made on 1 answers 2.
    const auto path = std::filesystem::temp_directory_path() /
                      ("graincal-threads-identity-" + std::to_string(::getpid()) + ".sqlite");
    std::filesystem::remove(path);
    {
        db::Store store(path);
        auto request = [&](const json& given) {
            const json canonical = canonicalLabSpec(given);
            return db::RunRequest{canonical.dump(), engineVersion(), testKind(canonical),
                                  interpretationVersion()};
        };
        auto finishOk = [&](std::int64_t id) {
            ASSERT_EQ(store.claimNextRun()->id, id);
            db::RunOutcome outcome;
            outcome.resultJson = R"({"status": "ok"})";
            store.finishRun(id, outcome);
        };
        const db::RunSubmission onTwo = store.submitRun(request(biaxialOn(2)));
        EXPECT_EQ(onTwo.origin, db::RunOrigin::created);
        // Queued: the same run on another count joins it.
        const db::RunSubmission joined = store.submitRun(request(biaxialOn(1)));
        EXPECT_EQ(joined.origin, db::RunOrigin::deduplicated);
        EXPECT_EQ(joined.run.id, onTwo.run.id);
        finishOk(onTwo.run.id);
        for (const std::optional<int> threads :
             {std::optional<int>{}, std::optional<int>{1}, {2}, {4}}) {
            const db::RunSubmission again = store.submitRun(request(biaxialOn(threads)));
            EXPECT_EQ(again.origin, db::RunOrigin::cached) << threads.value_or(0);
            EXPECT_EQ(again.run.id, onTwo.run.id) << threads.value_or(0);
        }
        // Stored under another engine, the same text is never served as current.
        db::RunRequest older = request(biaxialOn(1));
        older.engineVersion = engineVersion() + "-older";
        const json otherSpec = patched(biaxialOn(1), {{"confining_kPa", {60}}});
        older.specJson = canonicalLabSpec(otherSpec).dump();
        const db::RunSubmission old = store.submitRun(older);
        finishOk(old.run.id);
        const db::RunSubmission current =
            store.submitRun(request(patched(otherSpec, {{"numerics", {{"threads", 2}}}})));
        EXPECT_EQ(current.origin, db::RunOrigin::created);
        EXPECT_NE(current.run.id, old.run.id);
    }
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace graincal::lab
