// What a reader of a running calibration sees, with the synthetic laboratory: the candidates
// tried so far, each with its runs and the error of their mean, the one it answered with scored
// as the answer's best error, and the runs of the current step as they end.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <thread>

#include "server_test_support.hpp"
#include "study_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

using CalibrationProgress = CalibrationStudyTest;

bool sameParameters(const json& candidate, const json& parameters) {
    const auto close = [](double a, double b) {
        return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
    };
    return close(candidate["friction_deg"], parameters["friction_deg"]) &&
           close(candidate["E_MPa"], parameters["E_MPa"]) &&
           close(candidate["poisson"], parameters["poisson"]) &&
           close(candidate["rolling_resistance"], parameters["rolling_resistance"]);
}

TEST_F(CalibrationProgress, CandidatesCarryTheirRunsAndTheAnswerIsScoredAsItsBestError) {
    control_->runMilliseconds = 20;
    const std::int64_t id = submit(calibrationRequest());
    const json calibration =
        waitForStatus(port(), path(id), {"ok", "failed", "cancelled"}, std::chrono::seconds(120));
    ASSERT_EQ(calibration["status"], "ok") << calibration;
    const json& answer = calibration["answer"];
    ASSERT_EQ(answer["status"], "converged") << answer["explanation"];
    const json& candidates = calibration["progress"]["candidates"];
    ASSERT_TRUE(candidates.is_array());
    ASSERT_FALSE(candidates.empty());

    // Every DEM run the calibration asked for is in exactly one candidate.
    std::set<std::int64_t> candidateRuns;
    for (const json& candidate : candidates) {
        EXPECT_EQ(candidate["runs"], candidate["run_ids"].size());
        for (const json& runId : candidate["run_ids"]) {
            EXPECT_TRUE(candidateRuns.insert(runId.get<std::int64_t>()).second) << runId;
            const json run = get(port(), "/api/runs/" + runId.dump()).json();
            EXPECT_EQ(run["spec"]["material"]["friction_deg"], candidate["friction_deg"]);
        }
    }
    std::set<std::int64_t> answerRuns;
    for (const json& runId : answer["run_ids"])
        answerRuns.insert(runId.get<std::int64_t>());
    EXPECT_EQ(candidateRuns, answerRuns);

    // The answer is one of them, verified on the replicates, and its error is the best error.
    const json* answered = nullptr;
    for (const json& candidate : candidates) {
        if (sameParameters(candidate, answer["parameters"])) answered = &candidate;
    }
    ASSERT_NE(answered, nullptr) << candidates;
    EXPECT_GE((*answered)["runs"].get<int>(),
              calibrationRequest()["budget"]["replicates"].get<int>());
    EXPECT_TRUE((*answered)["within_tolerance"].get<bool>());
    EXPECT_NEAR((*answered)["error"].get<double>(), answer["best_error"].get<double>(), 1e-9);
    EXPECT_LE((*answered)["error"].get<double>(), 1.0);
}

TEST_F(CalibrationProgress, TheRunsOfAStepAreCountedAsTheyEnd) {
    // Long runs: the initial design is still running when we look.
    control_->runMilliseconds = 20000;
    const std::int64_t id = submit(calibrationRequest());
    waitForRunCount(port(), "running", 1);
    json progress;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < deadline) {
        progress = get(port(), path(id)).json()["progress"];
        if (progress.contains("step_runs")) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_TRUE(progress.contains("step_runs")) << progress;
    EXPECT_EQ(progress["phase"], "initial design");
    EXPECT_EQ(progress["step_runs"]["finished"], 0);
    EXPECT_GE(progress["step_runs"]["total"].get<int>(), 3);
    EXPECT_EQ(progress["candidates"], json::array());
    EXPECT_EQ(deleteRequest(port(), path(id)).status, 202);
    waitForStatus(port(), path(id), {"cancelled"}, std::chrono::seconds(30));
}

}  // namespace
}  // namespace graincal::service::testing
