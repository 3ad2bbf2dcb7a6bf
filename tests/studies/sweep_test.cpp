// A sweep over interparticle friction with real DEM runs: every run stored, the study's
// correlations fitted from them, and the same sweep again answered from the cache.
#include "study_fixture.hpp"

namespace graincal::service {
namespace {

using nlohmann::json;

TEST_F(StudyTest, SweepStoresEveryRunFitsCorrelationsAndIsCachedTheSecondTime) {
    const json request = {{"test", "biaxial"},
                          {"sample", smallSample()},
                          {"confining_kPa", {100}},
                          {"axial_strain_max", 0.06},
                          {"design", {{"kind", "grid"}, {"friction_deg", {0, 15, 30, 50}}}}};
    const auto plan = calibration::readSweepSpec(request);
    ASSERT_EQ(plan.requests.size(), 4u);
    const auto first = completeSweep(*broker_, createSweep(*broker_, plan), {});
    EXPECT_EQ(first["status"], "ok");
    EXPECT_EQ(runsInStore(), 4);
    double previous = -1;
    for (const auto& run : first["runs"]) {
        ASSERT_EQ(run["status"], "ok") << run.value("reason", "");
        const double phi = run["result"]["stages"][0]["peak"]["friction_angle_deg"];
        EXPECT_GT(phi, previous - 1.0);  // grows with φ_μ (up to sample scatter at the top)
        previous = phi;
    }
    bool peak = false;
    for (const auto& c : first["correlations"])
        peak = peak || c["name"] == "peak_friction";
    EXPECT_TRUE(peak) << first["correlations"].dump();
    EXPECT_FALSE(store_->listCorrelations().empty());

    const auto second = completeSweep(*broker_, createSweep(*broker_, plan), {});
    EXPECT_EQ(second["status"], "ok");
    EXPECT_EQ(runsInStore(), 4) << "the second sweep ran DEM again";
    EXPECT_EQ(second["runs"][2]["run_id"], first["runs"][2]["run_id"]);
}

TEST_F(StudyTest, BadSweepsAreRefusedNamingTheField) {
    auto refused = [](const json& request, const std::string& field) {
        try {
            calibration::readSweepSpec(request);
            ADD_FAILURE() << request.dump();
        } catch (const contract::SpecError& e) {
            EXPECT_EQ(e.field(), field) << e.what();
        }
    };
    refused({{"test", "biaxial"}}, "/design");
    refused({{"test", "oedometer"}, {"design", json::object()}}, "/test");
    refused({{"test", "biaxial"}, {"design", {{"kind", "sobol"}}}}, "/design/kind");
    refused({{"test", "biaxial"}, {"design", {{"friction_deg", {10, 95}}}}},
            "/design/friction_deg/1");
    refused({{"test", "biaxial"}, {"design", {{"kind", "lhs"}, {"E_MPa", {100, 10}}}}},
            "/design/E_MPa");
}

}  // namespace
}  // namespace graincal::service
