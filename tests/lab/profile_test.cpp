// numerics.profile: the contract names the profiles, the canonical spec (the text the cache key
// is made of) carries the one asked for, and calibrations and sweeps pass their request's
// profile to every run they ask the laboratory for.
#include "graincal/calibration/request_spec.hpp"
#include "graincal/calibration/sweep_spec.hpp"
#include "graincal/engine/contact_laws/profiles.hpp"
#include "graincal/lab/runner.hpp"

#include <gtest/gtest.h>

#include <set>

namespace graincal::lab {
namespace {

using nlohmann::json;

TEST(ContactProfile, TheProfileIsInTheCanonicalSpecSoItChangesTheCacheKey) {
    EXPECT_EQ(contactProfileNames(), (std::vector<std::string>{"graincal", "yade", "liggghts"}));
    const json byDefault = canonicalLabSpec({{"test", "biaxial"}});
    EXPECT_EQ(byDefault["numerics"]["profile"], "yade");
    std::set<std::string> texts;
    for (const std::string& name : contactProfileNames()) {
        const json canonical =
            canonicalLabSpec({{"test", "biaxial"}, {"numerics", {{"profile", name}}}});
        EXPECT_EQ(canonical["numerics"]["profile"], name);
        texts.insert(canonical.dump());
    }
    EXPECT_EQ(texts.size(), 3u) << "two profiles share a cache key";
    EXPECT_TRUE(texts.contains(byDefault.dump()));
    try {
        canonicalLabSpec({{"test", "biaxial"}, {"numerics", {{"profile", "pfc"}}}});
        ADD_FAILURE() << "accepted an unknown profile";
    } catch (const contract::SpecError& e) {
        EXPECT_EQ(e.field(), "/numerics/profile");
    }
}

TEST(ContactProfile, CalibrationsAndSweepsRunUnderTheirRequestsProfile) {
    const calibration::CalibrationPlan calibration = calibration::readCalibrationSpec(
        {{"targets", {{"friction_deg", 30}, {"E_MPa", 20}}}, {"numerics", {{"profile", "yade"}}}});
    EXPECT_EQ(calibration.canonical["numerics"]["profile"], "yade");
    EXPECT_EQ(calibration.baseSpec["numerics"]["profile"], "yade");

    const calibration::SweepPlan sweep = calibration::readSweepSpec(
        {{"test", "biaxial"},
         {"numerics", {{"profile", "liggghts"}}},
         {"design", {{"kind", "grid"}, {"friction_deg", {10, 30}}, {"seeds", {1}}}}});
    EXPECT_EQ(sweep.canonical["numerics"]["profile"], "liggghts");
    ASSERT_FALSE(sweep.requests.empty());
    for (const auto& request : sweep.requests)
        EXPECT_EQ(calibration::sweepRunSpec(sweep, request)["numerics"]["profile"], "liggghts");
}

TEST(ContactProfile, EachProfileIsItsCodesConventions) {
    const ContactProfile& yade = contactProfileNamed("yade");
    EXPECT_EQ(tangentialModelName(yade.tangentialModel), "mindlin/force");
    EXPECT_EQ(yade.options.wallContact, WallContact::Sphere);
    EXPECT_EQ(yade.options.slider, CoulombSlider::SpringOnTotalNormal);
    EXPECT_TRUE(yade.options.clipAttractiveNormalForce);
    const ContactProfile& liggghts = contactProfileNamed("liggghts");
    EXPECT_EQ(tangentialModelName(liggghts.tangentialModel), "mindlin");
    EXPECT_EQ(liggghts.options.tangentialDamping, TangentialDamping::NormalRestitution);
    EXPECT_EQ(liggghts.options.wallContact, WallContact::Plane);
    const ContactProfile& graincal = contactProfileNamed("graincal");
    EXPECT_EQ(tangentialModelName(graincal.tangentialModel), "mindlin");
    EXPECT_EQ(graincal.options.slider, CoulombSlider::DampedOnElasticNormal);
    EXPECT_THROW(contactProfileNamed("pfc"), std::invalid_argument);
}

}  // namespace
}  // namespace graincal::lab
