// Listing runs: filters by status and kind combine, pages are newest first without overlap,
// and the total counts every matching run regardless of the page.

#include <set>

#include "store_test_support.hpp"

namespace graincal::db::testing {
namespace {

// 30 runs, ids in submission order: even indices triaxial, odd oedometer; the first 10 claimed.
class RunListing : public StoreTest {
  protected:
    void SetUp() override {
        store_.emplace(openStore());
        for (int index = 0; index < 30; ++index) {
            RunRequest request = triaxialRun(index);
            if (index % 2 == 1) request.kind = "oedometer";
            store_->submitRun(request);
        }
        for (int claim = 0; claim < 10; ++claim)
            store_->claimNextRun();
    }
    Store& store() { return *store_; }

  private:
    std::optional<Store> store_;
};

TEST_F(RunListing, UnfilteredPageIsNewestFirstWithTheFullTotal) {
    const auto page = store().listRuns({std::nullopt, std::nullopt, {5, 0}});

    EXPECT_EQ(page.total, 30);
    ASSERT_EQ(page.items.size(), 5u);
    for (std::size_t index = 1; index < page.items.size(); ++index) {
        EXPECT_GT(page.items[index - 1].id, page.items[index].id);
    }
}

TEST_F(RunListing, FiltersByStatusAndKindTogether) {
    const auto queuedTriaxial = store().listRuns({JobStatus::queued, "triaxial", {100, 0}});
    EXPECT_EQ(queuedTriaxial.total, 10);
    for (const auto& run : queuedTriaxial.items) {
        EXPECT_EQ(run.status, JobStatus::queued);
        EXPECT_EQ(run.kind, "triaxial");
    }
    EXPECT_EQ(store().listRuns({JobStatus::running, std::nullopt, {}}).total, 10);
    EXPECT_EQ(store().listRuns({std::nullopt, "oedometer", {}}).total, 15);
    EXPECT_EQ(store().listRuns({JobStatus::ok, std::nullopt, {}}).total, 0);
    EXPECT_EQ(store().listRuns({std::nullopt, "biaxial", {}}).total, 0);
}

TEST_F(RunListing, PagesCoverEveryMatchExactlyOnce) {
    std::set<std::int64_t> seen;
    for (std::int64_t offset = 0; offset < 20; offset += 7) {
        const auto page = store().listRuns({JobStatus::queued, std::nullopt, {7, offset}});
        EXPECT_EQ(page.total, 20);
        for (const auto& run : page.items)
            EXPECT_TRUE(seen.insert(run.id).second);
    }
    EXPECT_EQ(seen.size(), 20u);
}

TEST_F(RunListing, PageBeyondTheEndIsEmptyButCounted) {
    const auto page = store().listRuns({std::nullopt, std::nullopt, {10, 100}});
    EXPECT_TRUE(page.items.empty());
    EXPECT_EQ(page.total, 30);
}

TEST_F(RunListing, NegativePagingIsRefused) {
    EXPECT_THROW(store().listRuns({std::nullopt, std::nullopt, {-1, 0}}), StoreError);
    EXPECT_THROW(store().listRuns({std::nullopt, std::nullopt, {10, -5}}), StoreError);
}

}  // namespace
}  // namespace graincal::db::testing
