// GET /api/sweeps/{id}/measurements with the synthetic laboratory: every run of the sweep with
// its design point and what it measured, equal to the closed-form model the laboratory answers
// from; a sweep that does not exist is 404.

#include <gtest/gtest.h>

#include "server_test_support.hpp"
#include "study_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

using SweepMeasurements = SweepStudyTest;

TEST_F(SweepMeasurements, EveryRunWithItsPointAndWhatTheModelGives) {
    const std::int64_t id = submit(sweepRequest());
    const json sweep = waitForStatus(port(), path(id), {"ok", "failed", "cancelled"});
    ASSERT_EQ(sweep["status"], "ok") << sweep;

    const Reply reply = get(port(), path(id) + "/measurements");
    ASSERT_EQ(reply.status, 200) << reply.body;
    const json measured = reply.json();
    EXPECT_EQ(measured["sweep_id"], id);
    const json& items = measured["items"];
    ASSERT_EQ(items.size(), sweep["runs"].size());
    for (std::size_t k = 0; k < items.size(); ++k) {
        const json& item = items[k];
        EXPECT_EQ(item["run_id"], sweep["runs"][k]["run_id"]);
        EXPECT_EQ(item["status"], "ok");
        ASSERT_TRUE(item["ok"].get<bool>()) << item;
        calibration::ParticleParameters particles;
        particles.frictionDeg = item["friction_deg"];
        particles.youngModulusPa = item["E_MPa"].get<double>() * 1e6;
        particles.poissonRatio = item["poisson"];
        particles.rollingResistance = item["rolling_resistance"];
        const double confiningPa = item["confining_kPa"].get<double>() * 1e3;
        EXPECT_NEAR(item["peak_friction_deg"].get<double>(), syntheticPeakFrictionDeg(particles),
                    1e-9);
        EXPECT_NEAR(item["E50_MPa"].get<double>(),
                    syntheticSecantModulusPa(particles, confiningPa) / 1e6, 1e-9);
        EXPECT_NEAR(item["poisson_ratio"].get<double>(), syntheticPoissonRatio(particles), 1e-9);
        EXPECT_EQ(item["seed"], sweep["runs"][k]["parameters"]["seed"]);
    }
    EXPECT_EQ(get(port(), "/api/sweeps/999/measurements").status, 404);
    EXPECT_EQ(get(port(), path(id) + "/measurements?limit=3").status, 400);
}

}  // namespace
}  // namespace graincal::service::testing
