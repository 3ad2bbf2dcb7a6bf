// The lab spec is the public contract: defaults filled, units kept, and every bad input refused
// before any simulation with the JSON pointer of the field at fault.
#include "graincal/service/lab_runner.hpp"

#include <gtest/gtest.h>

namespace graincal::service {
namespace {

using nlohmann::json;

void expectRefused(const json& spec, const std::string& field) {
    try {
        canonicalLabSpec(spec);
        ADD_FAILURE() << "accepted " << spec.dump();
    } catch (const SpecError& e) {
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
    EXPECT_EQ(canonical["sample"]["porosity"], 0.16);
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
}

}  // namespace
}  // namespace graincal::service
