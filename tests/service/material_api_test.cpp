// GET /api/calibrations/{id}/material with the synthetic laboratory: a converged calibration's
// material in each format, the refusals (format missing or unknown, no such calibration, no
// answer yet), and the Yade text run in Debian's yade, where it must build the materials it
// names and give two grains of it the restitution graincal's contacts have.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numbers>
#include <regex>

#include "server_test_support.hpp"
#include "study_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

class MaterialApi : public CalibrationStudyTest {
  protected:
    std::int64_t convergedCalibration() {
        const std::int64_t id = submit(calibrationRequest());
        const json calibration = waitForStatus(port(), path(id), {"ok", "failed", "cancelled"},
                                               std::chrono::seconds(120));
        EXPECT_EQ(calibration["status"], "ok") << calibration;
        answer_ = calibration["answer"];
        return id;
    }

    json answer_;
};

TEST_F(MaterialApi, ExportsEachFormatAndRefusesWhatItCannot) {
    const std::int64_t id = convergedCalibration();
    for (const char* format : {"graincal", "yade", "liggghts"}) {
        const Reply reply = get(port(), path(id) + "/material?format=" + format);
        ASSERT_EQ(reply.status, 200) << reply.body;
        const json material = reply.json();
        EXPECT_EQ(material["calibration_id"], id);
        EXPECT_EQ(material["format"], format);
        // A request that names no profile is calibrated under the default, Yade's: only the
        // LIGGGHTS block warns that its code's conventions differ.
        EXPECT_EQ(material["profile"], "yade");
        EXPECT_EQ(material["native_profile"], format);
        EXPECT_FALSE(material["text"].get<std::string>().empty());
        EXPECT_EQ(material["warnings"].empty(), std::string(format) != "liggghts")
            << material["warnings"];
    }
    const json spec = json::parse(
        get(port(), path(id) + "/material?format=graincal").json()["text"].get<std::string>());
    EXPECT_EQ(spec["material"]["friction_deg"], answer_["parameters"]["friction_deg"]);
    EXPECT_EQ(spec["material"]["E_MPa"], answer_["parameters"]["E_MPa"]);

    const Reply missing = get(port(), path(id) + "/material");
    EXPECT_EQ(missing.status, 400);
    EXPECT_EQ(missing.json()["field"], "format");
    const Reply unknown = get(port(), path(id) + "/material?format=abaqus");
    EXPECT_EQ(unknown.status, 400);
    EXPECT_NE(unknown.json()["error"].get<std::string>().find("abaqus"), std::string::npos);
    EXPECT_EQ(get(port(), path(id) + "/material?format=yade&extra=1").status, 400);
    EXPECT_EQ(get(port(), "/api/calibrations/999/material?format=yade").status, 404);
}

TEST_F(MaterialApi, ACalibrationWithoutAnAnswerHasNoMaterial) {
    control_->runMilliseconds = 20000;
    const std::int64_t id = submit(calibrationRequest());
    waitForRunCount(port(), "running", 1);
    const Reply reply = get(port(), path(id) + "/material?format=liggghts");
    EXPECT_EQ(reply.status, 409) << reply.body;
    EXPECT_NE(reply.json()["error"].get<std::string>().find("no answer"), std::string::npos);
    EXPECT_EQ(deleteRequest(port(), path(id)).status, 202);
    waitForStatus(port(), path(id), {"cancelled"}, std::chrono::seconds(30));
}

// Runs `command`, returning its standard output and exit status.
std::pair<std::string, int> run(const std::string& command) {
    std::string output;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return {"", -1};
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe))
        output += buffer.data();
    return {output, pclose(pipe)};
}

double valueAfter(const std::string& output, const std::string& key) {
    const std::regex pattern(key + " ([-+0-9.eE]+)");
    std::smatch match;
    if (!std::regex_search(output, match, pattern)) return NAN;
    return std::stod(match[1]);
}

// After the exported text: its materials, then a head-on impact of two of its grains with
// gravity off, at a step well below the critical one, to measure the restitution.
constexpr const char* kYadeCheck = R"(
grains = [m for m in O.materials if m.label == 'graincal_grains'][0]
walls = [m for m in O.materials if m.label == 'graincal_walls'][0]
print('GRAINS_YOUNG', grains.young)
print('GRAINS_FRICTION', grains.frictionAngle)
print('GRAINS_POISSON', grains.poisson)
print('WALLS_YOUNG', walls.young)
for engine in O.engines:
    if isinstance(engine, NewtonIntegrator):
        engine.gravity = (0, 0, 0)
radius, speed = 1e-3, 0.1
a = O.bodies.append(sphere((0, 0, 0), radius, material=grains))
b = O.bodies.append(sphere((2 * radius + 1e-6, 0, 0), radius, material=grains))
O.bodies[a].state.vel = (speed, 0, 0)
O.bodies[b].state.vel = (-speed, 0, 0)
O.dt = 0.01 * PWaveTimeStep()
touched = False
for chunk in range(20000):
    O.run(20, True)
    touching = O.interactions.has(a, b) and O.interactions[a, b].isReal
    if touching and not touched:
        print('PHYSICS', type(O.interactions[a, b].phys).__name__)
    touched = touched or touching
    if touched and not touching:
        break
print('RESTITUTION', (O.bodies[b].state.vel[0] - O.bodies[a].state.vel[0]) / (2 * speed))
)";

TEST_F(MaterialApi, YadeBuildsTheMaterialAndItsContactsRestituteAsGraincals) {
    if (run("command -v yade >/dev/null 2>&1").second != 0)
        GTEST_SKIP() << "Debian's yade is not installed (apt-get install yade); the Yade text is "
                        "checked where it is";
    const std::int64_t id = convergedCalibration();
    const json material = get(port(), path(id) + "/material?format=yade").json();
    const std::filesystem::path script = directory_.path() / "material_check.py";
    std::ofstream(script) << material["text"].get<std::string>() << kYadeCheck;

    const auto [output, status] = run("timeout 300 yade -n -x " + script.string() + " 2>&1");
    ASSERT_EQ(status, 0) << output;
    const json& parameters = answer_["parameters"];
    const double young = parameters["E_MPa"].get<double>() * 1e6;
    EXPECT_NEAR(valueAfter(output, "GRAINS_YOUNG"), young, 1e-9 * young) << output;
    EXPECT_NEAR(valueAfter(output, "GRAINS_FRICTION"),
                parameters["friction_deg"].get<double>() * std::numbers::pi / 180.0, 1e-9);
    EXPECT_NEAR(valueAfter(output, "GRAINS_POISSON"), parameters["poisson"].get<double>(), 1e-12);
    EXPECT_NEAR(valueAfter(output, "WALLS_YOUNG"), 10.0 * young, 1e-8 * young);
    EXPECT_NE(output.find("PHYSICS MindlinPhys"), std::string::npos) << output;
    // The study's restitution (0.5, the default): Yade's Hertzian dashpot with the exported
    // betan gives it, as graincal's contacts do (tests/engine: restitution at 0.01-1 m/s).
    EXPECT_NEAR(valueAfter(output, "RESTITUTION"), 0.5, 0.01) << output;
}

}  // namespace
}  // namespace graincal::service::testing
