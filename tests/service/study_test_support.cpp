#include "study_test_support.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "server_test_support.hpp"

namespace graincal::service::testing {

StudyApiTest::StudyApiTest(std::string collection) : collection_(std::move(collection)) {
    start();
}

void StudyApiTest::start(ServerOptions options) {
    server_.reset();
    server_ = std::make_unique<StudyServer>(std::move(options), control_);
}

void StudyApiTest::start() {
    start(testServerOptions(directory_.path()));
}

void StudyApiTest::startWithQueueLimit(std::int64_t queueLimit) {
    ServerOptions options = testServerOptions(directory_.path());
    options.queueLimit = queueLimit;
    start(std::move(options));
}

std::string StudyApiTest::database() const {
    return (directory_.path() / "graincal.sqlite").string();
}

std::string StudyApiTest::path(std::int64_t id) const {
    return collection_ + "/" + std::to_string(id);
}

std::int64_t StudyApiTest::submit(const nlohmann::json& request) {
    const Reply reply = postJson(port(), collection_, request.dump());
    EXPECT_EQ(reply.status, 202) << reply.body;
    return reply.json().value("id", std::int64_t{0});
}

void StudyApiTest::expectRefused(const nlohmann::json& request, const std::string& field) {
    const Reply reply = postJson(port(), collection_, request.dump());
    EXPECT_EQ(reply.status, 400) << request << " -> " << reply.body;
    EXPECT_EQ(reply.json().value("field", ""), field) << reply.body;
    EXPECT_FALSE(reply.json().value("error", "").empty()) << reply.body;
}

void StudyApiTest::expectQueueFull(const nlohmann::json& request, int stored) {
    const Reply refused = postJson(port(), collection_, request.dump());
    EXPECT_EQ(refused.status, 429) << refused.body;
    EXPECT_EQ(get(port(), collection_).json()["total"], stored);
}

using nlohmann::json;

StudyServer::StudyServer(ServerOptions options, std::shared_ptr<SyntheticLabControl> control)
    : control_(control),
      server_(std::move(options), modelRunBackend(control)),
      port_(server_.start()) {}

json sweepRequest() {
    return {{"test", "biaxial"},
            {"confining_kPa", {50, 100, 200}},
            {"axial_strain_max", 0.1},
            {"design", {{"kind", "grid"}, {"friction_deg", {10, 20, 30, 45}}, {"E_MPa", {800}}}}};
}

calibration::ParticleParameters calibrationTruth() {
    return {
        .frictionDeg = 35.0, .youngModulusPa = 2e9, .poissonRatio = 0.25, .rollingResistance = 0.0};
}

json calibrationRequest() {
    const calibration::ParticleParameters truth = calibrationTruth();
    return {{"targets",
             {{"friction_deg", syntheticPeakFrictionDeg(truth)},
              {"E_MPa", syntheticSecantModulusPa(truth, 100e3) / 1e6},
              {"poisson", syntheticPoissonRatio(truth)},
              {"reference_confining_kPa", 100}}},
            {"bounds", {{"friction_deg", {5, 60}}, {"E_MPa", {200, 20000}}}},
            {"budget", {{"max_runs", 30}, {"replicates", 2}}}};
}

json waitForStatus(int port, const std::string& path, const std::set<std::string>& statuses,
                   std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    json study;
    while (std::chrono::steady_clock::now() < deadline) {
        study = get(port, path).json();
        if (study.is_object() && study.contains("status") && statuses.contains(study["status"])) {
            return study;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << path << " did not reach the expected status; last: " << study;
    return study;
}

void waitForRunCount(int port, const std::string& status, int count,
                     std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    json page;
    while (std::chrono::steady_clock::now() < deadline) {
        page = get(port, "/api/runs?limit=0&status=" + status).json();
        if (page.is_object() && page.value("total", 0) >= count) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ADD_FAILURE() << "fewer than " << count << " runs " << status << "; last: " << page;
}

}  // namespace graincal::service::testing
