#pragma once
// A real store in a temporary folder, the real DEM laboratory, two workers: studies end to end.

#include "graincal/jobs/run_backend.hpp"
#include "graincal/jobs/studies.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <random>

namespace graincal::service {

class StudyTest : public ::testing::Test {
  protected:
    void SetUp() override {
        folder_ = std::filesystem::temp_directory_path() /
                  ("graincal-study-" + std::to_string(std::random_device{}()));
        store_ = std::make_unique<db::Store>(folder_ / "store.sqlite");
        broker_ = RunBroker::withOwnWorkers(*store_, laboratory_, 2);
    }
    void TearDown() override {
        broker_.reset();
        store_.reset();
        std::filesystem::remove_all(folder_);
    }
    std::int64_t runsInStore() {
        db::RunFilter all;
        all.paging.limit = 1;
        return store_->listRuns(all).total;
    }

    /// A few hundred grains: each biaxial test takes a second or two.
    static nlohmann::json smallSample() {
        return {{"width_mm", 15}, {"height_mm", 30}, {"porosity", 0.185}};
    }

    RunBackend laboratory_ = demRunBackend();
    std::filesystem::path folder_;
    std::unique_ptr<db::Store> store_;
    std::unique_ptr<RunBroker> broker_;
};

}  // namespace graincal::service
