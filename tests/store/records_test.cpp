// Correlations, calibrations and packings: a correlation put again replaces the fit of the
// same name and sweep, a batch is put whole or not at all; a calibration moves queued ->
// running -> finished once; a packing key keeps its first packing and refuses a different one.

#include "store_test_support.hpp"

namespace graincal::db::testing {
namespace {

using Correlations = StoreTest;
using Calibrations = StoreTest;
using Packings = StoreTest;

std::int64_t createSweep(Store& store) {
    return store.createSweep({"{}", {{triaxialRun(100), "{}"}}}).sweep.id;
}

Correlation frictionCorrelation(std::int64_t sweepId, double rSquared) {
    return {"peak_friction_from_interparticle_friction",
            "power_law",
            R"({"a":21.3,"b":0.31})",
            rSquared,
            R"({"interparticle_friction":[0.1,0.9]})",
            sweepId};
}

TEST_F(Correlations, PutAgainReplacesTheFitOfTheSameNameAndSweep) {
    Store store = openStore();
    const std::int64_t sweepId = createSweep(store);
    const auto first = store.putCorrelations({frictionCorrelation(sweepId, 0.91)}).at(0);
    const auto second = store.putCorrelations({frictionCorrelation(sweepId, 0.97)}).at(0);

    EXPECT_EQ(second.id, first.id);
    const auto stored = store.getCorrelation(first.id);
    ASSERT_TRUE(stored);
    EXPECT_DOUBLE_EQ(stored->correlation.rSquared, 0.97);
    EXPECT_EQ(stored->correlation.validRangeJson, R"({"interparticle_friction":[0.1,0.9]})");
    EXPECT_EQ(store.listCorrelations(sweepId).size(), 1u);
}

TEST_F(Correlations, SameNameInAnotherSweepIsASeparateCorrelation) {
    Store store = openStore();
    const std::int64_t firstSweep = createSweep(store);
    const std::int64_t secondSweep = createSweep(store);
    store.putCorrelations(
        {frictionCorrelation(firstSweep, 0.9), frictionCorrelation(secondSweep, 0.8)});

    EXPECT_EQ(store.listCorrelations().size(), 2u);
    EXPECT_EQ(store.listCorrelations(secondSweep).at(0).correlation.rSquared, 0.8);
    EXPECT_FALSE(store.getCorrelation(999));
}

TEST_F(Correlations, BatchWithAnInvalidEntryPutsNothing) {
    Store store = openStore();
    const std::int64_t sweepId = createSweep(store);
    Correlation broken = frictionCorrelation(sweepId, 0.5);
    broken.name = "stiffness_from_modulus";
    broken.parametersJson = "not json";

    EXPECT_THROW(store.putCorrelations({frictionCorrelation(sweepId, 0.9), broken}), StoreError);
    EXPECT_TRUE(store.listCorrelations().empty());
}

TEST_F(Calibrations, MoveFromQueuedThroughRunningToFinished) {
    Store store = openStore();
    const auto created = store.createCalibration(R"({"peak_friction_angle_deg":36})");
    EXPECT_EQ(created.status, JobStatus::queued);

    store.updateCalibrationProgress(created.id, R"({"iteration":3,"misfit":0.12})");
    auto stored = store.getCalibration(created.id);
    EXPECT_EQ(stored->status, JobStatus::running);
    EXPECT_EQ(stored->progressJson, R"({"iteration":3,"misfit":0.12})");
    EXPECT_TRUE(stored->startedAtMs);

    store.finishCalibration(created.id, {JobStatus::ok, R"({"interparticle_friction":0.42})", {}});
    stored = store.getCalibration(created.id);
    EXPECT_EQ(stored->status, JobStatus::ok);
    EXPECT_EQ(stored->answerJson, R"({"interparticle_friction":0.42})");
    EXPECT_TRUE(stored->finishedAtMs);
    EXPECT_THROW(store.updateCalibrationProgress(created.id, "{}"), StoreError);
    EXPECT_THROW(store.finishCalibration(created.id, {JobStatus::cancelled, {}, {}}), StoreError);
}

TEST_F(Calibrations, IncompleteOutcomesAreRefused) {
    Store store = openStore();
    const auto created = store.createCalibration("{}");

    EXPECT_THROW(store.finishCalibration(created.id, {JobStatus::ok, {}, {}}), StoreError);
    EXPECT_THROW(store.finishCalibration(created.id, {JobStatus::failed, {}, {}}), StoreError);
    EXPECT_THROW(store.finishCalibration(created.id, {JobStatus::running, {}, {}}), StoreError);
    EXPECT_EQ(store.getCalibration(created.id)->status, JobStatus::queued);
}

TEST_F(Calibrations, ListFiltersByStatusNewestFirst) {
    Store store = openStore();
    const auto first = store.createCalibration("{}").id;
    const auto second = store.createCalibration("{}").id;
    store.finishCalibration(first, {JobStatus::failed, {}, "no feasible parameters"});

    const auto all = store.listCalibrations({});
    EXPECT_EQ(all.total, 2);
    EXPECT_EQ(all.items.at(0).id, second);
    const auto failed = store.listCalibrations({JobStatus::failed, {}});
    EXPECT_EQ(failed.total, 1);
    EXPECT_EQ(failed.items.at(0).failureReason, "no feasible parameters");
}

TEST_F(Calibrations, AnIdenticalRequestFindsTheLatestAnswerOnly) {
    Store store = openStore();
    const std::string request = R"({"targets":{"friction_deg":32}})";
    const auto failed = store.createCalibration(request).id;
    store.finishCalibration(failed, {JobStatus::failed, {}, "interrupted"});
    const auto older = store.createCalibration(request).id;
    store.finishCalibration(older, {JobStatus::ok, R"({"status":"converged","n":1})", {}});
    const auto newer = store.createCalibration(request).id;
    store.finishCalibration(newer, {JobStatus::ok, R"({"status":"converged","n":2})", {}});
    const auto other = store.createCalibration(R"({"targets":{"friction_deg":33}})").id;
    store.finishCalibration(other, {JobStatus::ok, R"({"status":"converged"})", {}});
    const auto asking = store.createCalibration(request).id;

    const auto found = store.findAnsweredCalibration(request, asking);
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(found->id, newer);
    // Not itself, even once finished; not a near-identical request.
    EXPECT_EQ(store.findAnsweredCalibration(request, newer)->id, older);
    EXPECT_FALSE(store.findAnsweredCalibration(R"({"targets":{"friction_deg":34}})").has_value());
}

Packing densePacking(std::string data) {
    const std::string spec = R"({"particles":5000,"target_porosity":0.38})";
    return {hashSpec("2.0.0\n" + spec), "2.0.0", spec, std::move(data), 5000, 0.381, 5.2};
}

TEST_F(Packings, PutThenGetReturnsTheSameBytes) {
    Store store = openStore();
    const std::string data("\x00\x01\xff packed spheres\x00", 19);
    EXPECT_TRUE(store.putPacking(densePacking(data)));

    const auto stored = store.getPacking(densePacking(data).key);
    ASSERT_TRUE(stored);
    EXPECT_EQ(stored->packing.data, data);
    EXPECT_EQ(stored->packing.particleCount, 5000);
    EXPECT_DOUBLE_EQ(stored->packing.porosity, 0.381);
    EXPECT_DOUBLE_EQ(stored->packing.coordinationNumber, 5.2);
    EXPECT_FALSE(store.getPacking("no such key"));
}

TEST_F(Packings, SecondPutOfTheSameSpecKeepsTheFirst) {
    Store store = openStore();
    EXPECT_TRUE(store.putPacking(densePacking("first")));
    EXPECT_FALSE(store.putPacking(densePacking("second")));
    EXPECT_EQ(store.getPacking(densePacking("").key)->packing.data, "first");
}

TEST_F(Packings, DifferentSpecUnderAnExistingKeyIsRefused) {
    Store store = openStore();
    store.putPacking(densePacking("first"));
    Packing collision = densePacking("other");
    collision.specJson = R"({"particles":8000})";

    EXPECT_THROW(store.putPacking(collision), StoreError);
    EXPECT_EQ(store.getPacking(collision.key)->packing.specJson, densePacking("").specJson);
}

using PackingTrials = StoreTest;

TEST_F(PackingTrials, ReadBackNewestFirstUnderTheirRelationOnly) {
    Store store = openStore();
    store.addPackingTrials(
        {{"grading A", 1, 0.19, 0.0, 0.182}, {"grading A", 1, 0.19, 6.0, 0.191}});
    store.addPackingTrials({{"grading B", 1, 0.19, 3.0, 0.2}});
    store.addPackingTrials({{"grading A", 2, 0.2, 9.5, 0.201}});

    const auto a = store.packingTrials("grading A");
    ASSERT_EQ(a.size(), 3u);
    EXPECT_EQ(a[0].seed, 2);
    EXPECT_DOUBLE_EQ(a[0].generationFrictionDeg, 9.5);
    EXPECT_DOUBLE_EQ(a[0].porosity, 0.201);
    EXPECT_DOUBLE_EQ(a[0].targetPorosity, 0.2);
    EXPECT_DOUBLE_EQ(a[2].generationFrictionDeg, 0.0);
    EXPECT_EQ(store.packingTrials("grading A", 2).size(), 2u);
    EXPECT_EQ(store.packingTrials("grading B").size(), 1u);
    EXPECT_TRUE(store.packingTrials("grading C").empty());
}

TEST_F(PackingTrials, ABatchWithAnImpossibleTrialAddsNothing) {
    Store store = openStore();
    EXPECT_THROW(store.addPackingTrials(
                     {{"grading A", 1, 0.19, 5.0, 0.19}, {"grading A", 1, 0.19, 95.0, 0.19}}),
                 StoreError);
    EXPECT_TRUE(store.packingTrials("grading A").empty());
}

}  // namespace
}  // namespace graincal::db::testing
