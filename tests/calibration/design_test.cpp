#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "graincal/calibration/design.hpp"

namespace graincal::calibration {
namespace {

ParameterBounds wideBounds() {
    ParameterBounds b;
    b.frictionDeg[0] = 5.0;
    b.frictionDeg[1] = 85.0;
    b.youngModulusPa[0] = 10e6;
    b.youngModulusPa[1] = 100e9;
    b.poissonRatio[0] = 0.1;
    b.poissonRatio[1] = 0.4;
    b.rollingResistance[0] = 0.0;
    b.rollingResistance[1] = 0.5;
    return b;
}

/// The stratum index of each value of one parameter, sorted.
std::vector<int> strata(const std::vector<double>& u, int runs) {
    std::vector<int> s;
    for (double x : u)
        s.push_back(static_cast<int>(std::floor(x * runs)));
    std::sort(s.begin(), s.end());
    return s;
}

TEST(GridDesign, IsTheCartesianProduct) {
    ParameterLists lists;
    lists.frictionDeg = {0, 5, 10, 15, 30, 45, 60, 75, 89};
    lists.youngModulusPa = {100e6, 800e6, 5e9};
    lists.poissonRatio = {0.0, 0.25};
    const std::vector<ParticleParameters> grid = gridDesign(lists);
    ASSERT_EQ(grid.size(), 9u * 3u * 2u);
    EXPECT_EQ(grid.front().frictionDeg, 0.0);
    EXPECT_EQ(grid.front().youngModulusPa, 100e6);
    EXPECT_EQ(grid[1].poissonRatio, 0.25);  // the last list varies fastest
    EXPECT_EQ(grid.back().frictionDeg, 89.0);
    EXPECT_EQ(grid.back().rollingResistance, ParticleParameters{}.rollingResistance);
    for (std::size_t i = 0; i < grid.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            const bool same = grid[i].frictionDeg == grid[j].frictionDeg &&
                              grid[i].youngModulusPa == grid[j].youngModulusPa &&
                              grid[i].poissonRatio == grid[j].poissonRatio;
            EXPECT_FALSE(same) << i << " repeats " << j;
        }
    }
}

TEST(GridDesign, EmptyListsKeepTheDefaultsAndBadValuesAreRefused) {
    EXPECT_EQ(gridDesign({}).size(), 1u);
    ParameterLists bad;
    bad.poissonRatio = {0.25, 0.5};
    EXPECT_THROW(gridDesign(bad), std::invalid_argument);
}

TEST(LatinHypercube, SamplesEveryStratumOfEveryParameterOnce) {
    const ParameterBounds b = wideBounds();
    for (int runs : {1, 4, 7, 20}) {
        const std::vector<ParticleParameters> design = latinHypercube(runs, b, 42);
        ASSERT_EQ(static_cast<int>(design.size()), runs);
        std::vector<double> friction;
        std::vector<double> logModulus;
        std::vector<double> poisson;
        std::vector<double> rolling;
        for (const ParticleParameters& p : design) {
            friction.push_back((p.frictionDeg - 5.0) / 80.0);
            logModulus.push_back(std::log(p.youngModulusPa / 10e6) / std::log(1e4));
            poisson.push_back((p.poissonRatio - 0.1) / 0.3);
            rolling.push_back(p.rollingResistance / 0.5);
        }
        std::vector<int> expected(static_cast<std::size_t>(runs));
        for (int i = 0; i < runs; ++i)
            expected[static_cast<std::size_t>(i)] = i;
        EXPECT_EQ(strata(friction, runs), expected);
        EXPECT_EQ(strata(logModulus, runs), expected);  // E_p stratified in log space
        EXPECT_EQ(strata(poisson, runs), expected);
        EXPECT_EQ(strata(rolling, runs), expected);
    }
}

TEST(LatinHypercube, IsDeterministicForASeedAndKeepsFixedParameters) {
    ParameterBounds b = wideBounds();
    b.poissonRatio[0] = b.poissonRatio[1] = 0.25;
    const auto first = latinHypercube(10, b, 7);
    const auto again = latinHypercube(10, b, 7);
    const auto other = latinHypercube(10, b, 8);
    bool differs = false;
    for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(first[i].frictionDeg, again[i].frictionDeg);
        EXPECT_EQ(first[i].youngModulusPa, again[i].youngModulusPa);
        EXPECT_EQ(first[i].poissonRatio, 0.25);
        differs = differs || first[i].frictionDeg != other[i].frictionDeg;
    }
    EXPECT_TRUE(differs);
}

TEST(LatinHypercube, RefusesNoRunsAndReversedBounds) {
    EXPECT_THROW(latinHypercube(0, wideBounds(), 1), std::invalid_argument);
    ParameterBounds b = wideBounds();
    b.youngModulusPa[0] = 1e9;
    b.youngModulusPa[1] = 1e8;
    EXPECT_THROW(latinHypercube(5, b, 1), std::invalid_argument);
}

TEST(SweepRequests, RunsEveryPointAtEveryStressOnEverySeed) {
    const std::vector<ParticleParameters> design = latinHypercube(4, wideBounds(), 3);
    const std::vector<double> stresses = {50e3, 100e3, 200e3};
    const std::vector<std::uint64_t> seeds = {1, 2};
    const std::vector<MeasurementRequest> requests = sweepRequests(design, stresses, seeds);
    ASSERT_EQ(requests.size(), 24u);
    EXPECT_EQ(requests[0].seed, 1u);
    EXPECT_EQ(requests[1].seed, 2u);
    EXPECT_EQ(requests[2].confiningPa, 100e3);
    EXPECT_EQ(requests[6].parameters.frictionDeg, design[1].frictionDeg);
}

}  // namespace
}  // namespace graincal::calibration
