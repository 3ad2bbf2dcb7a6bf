#pragma once
// What the tests of sweeps and calibrations share: a real server with the synthetic laboratory,
// requests whose answers the synthetic model knows, and polling a study until it ends.

#include <chrono>
#include <memory>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>

#include "graincal/calibration/calibration.hpp"
#include "graincal/http/server.hpp"
#include "model_run_backend.hpp"
#include "server_test_support.hpp"

namespace graincal::service::testing {

/// A started Server with the synthetic laboratory.
class StudyServer {
  public:
    StudyServer(ServerOptions options, std::shared_ptr<SyntheticLabControl> control =
                                           std::make_shared<SyntheticLabControl>());
    int port() const { return port_; }
    Server& server() { return server_; }
    SyntheticLabControl& lab() { return *control_; }

  private:
    std::shared_ptr<SyntheticLabControl> control_;
    Server server_;
    int port_;
};

/// A fixture with a StudyServer on a fresh temporary database, started before the test, for
/// the studies under `collection` ("/api/sweeps", "/api/calibrations").
class StudyApiTest : public ::testing::Test {
  protected:
    explicit StudyApiTest(std::string collection);

    void start(ServerOptions options);
    void start();
    /// Starts the server again, answering 429 while `queueLimit` runs wait.
    void startWithQueueLimit(std::int64_t queueLimit);
    int port() const { return server_->port(); }
    std::string database() const;
    std::string path(std::int64_t id) const;
    /// POST to the collection expecting 202; returns the study's id.
    std::int64_t submit(const nlohmann::json& request);
    /// POST to the collection expecting 400 with an error naming `field`.
    void expectRefused(const nlohmann::json& request, const std::string& field);
    /// POST to the collection expecting 429, the queue being full: the collection still holds
    /// `stored` studies.
    void expectQueueFull(const nlohmann::json& request, int stored);

    TemporaryDirectory directory_;
    std::shared_ptr<SyntheticLabControl> control_ = std::make_shared<SyntheticLabControl>();
    std::unique_ptr<StudyServer> server_;

  private:
    std::string collection_;
};

/// A StudyApiTest of the calibrations, under "/api/calibrations".
class CalibrationStudyTest : public StudyApiTest {
  protected:
    CalibrationStudyTest() : StudyApiTest("/api/calibrations") {}
};

/// A StudyApiTest of the sweeps, under "/api/sweeps".
class SweepStudyTest : public StudyApiTest {
  protected:
    SweepStudyTest() : StudyApiTest("/api/sweeps") {}
};

/// A biaxial grid sweep: φ_μ in {10, 20, 30, 45}° at E_p = 800 MPa, at 50, 100 and 200 kPa
/// (12 runs).
nlohmann::json sweepRequest();

/// The parameters calibrationRequest() is made from: φ_μ = 35°, E_p = 2 GPa, ν_p = 0.25, μ_r = 0.
calibration::ParticleParameters calibrationTruth();

/// Targets the synthetic model reaches at calibrationTruth() (friction, E50 and ν at 100 kPa),
/// with ν_p and μ_r fixed, φ_μ in [5, 60]° and E_p in [200, 20000] MPa.
nlohmann::json calibrationRequest();

/// Polls GET `path` until its "status" is one of `statuses`; fails the test (and returns the
/// last answer) after the timeout.
nlohmann::json waitForStatus(int port, const std::string& path,
                             const std::set<std::string>& statuses,
                             std::chrono::milliseconds timeout = std::chrono::seconds(60));

/// Polls GET /api/runs?status=`status` until it counts at least `count` runs.
void waitForRunCount(int port, const std::string& status, int count,
                     std::chrono::milliseconds timeout = std::chrono::seconds(10));

}  // namespace graincal::service::testing
