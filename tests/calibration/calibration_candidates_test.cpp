// The candidates of a calibration: measurements grouped by particle parameters, at the reference
// stress only, with the weighted normalised error of the replicate mean worked out by hand here.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "graincal/calibration/candidates.hpp"

namespace graincal::calibration {
namespace {

Measurement measured(double frictionDeg, double youngModulusPa, double confiningPa,
                     double peakFrictionDeg, double secantModulusPa) {
    Measurement m;
    m.request.parameters.frictionDeg = frictionDeg;
    m.request.parameters.youngModulusPa = youngModulusPa;
    m.request.confiningPa = confiningPa;
    m.response.ok = true;
    m.response.peakFrictionDeg = peakFrictionDeg;
    m.response.secantModulus50Pa = secantModulusPa;
    return m;
}

CalibrationRequest frictionAndModulus() {
    CalibrationRequest request;
    request.targets.peakFrictionDeg = 30.0;
    request.targets.youngModulusPa = 20e6;
    request.targets.referenceConfiningPa = 100e3;
    request.tolerances.frictionDeg = 1.0;
    request.tolerances.modulusRelative = 0.1;
    return request;
}

TEST(CalibrationCandidates, GroupsReplicatesAndScoresTheirMean) {
    Measurement failed = measured(50.0, 1e9, 100e3, 0.0, 0.0);
    failed.response.ok = false;
    const std::vector<Measurement> measurements = {
        measured(25.0, 1e9, 100e3, 29.0, 21e6),  // A, first packing
        measured(40.0, 1e9, 100e3, 33.0, 20e6),  // B
        measured(25.0, 1e9, 200e3, 35.0, 30e6),  // A at another stress: not a candidate run
        failed,                                  // C
        measured(25.0, 1e9, 100e3, 31.0, 21e6),  // A, second packing
    };
    const std::vector<CandidatePoint> points = candidatePoints(frictionAndModulus(), measurements);
    ASSERT_EQ(points.size(), 3u);

    // A: mean friction 30° (e = 0), mean E50 21 MPa: e = ln(1.05)/ln(1.1).
    EXPECT_EQ(points[0].parameters.frictionDeg, 25.0);
    EXPECT_EQ(points[0].measurements, (std::vector<std::size_t>{0, 4}));
    EXPECT_EQ(points[0].failedRuns, 0);
    const double modulusError = std::log(1.05) / std::log(1.1);
    EXPECT_NEAR(points[0].error, std::sqrt(modulusError * modulusError / 2.0), 1e-12);
    EXPECT_TRUE(points[0].withinTolerance);

    // B: friction 3° above with a 1° tolerance, E50 on target.
    EXPECT_EQ(points[1].parameters.frictionDeg, 40.0);
    EXPECT_NEAR(points[1].error, std::sqrt(9.0 / 2.0), 1e-12);
    EXPECT_FALSE(points[1].withinTolerance);

    // C: its only run failed.
    EXPECT_EQ(points[2].failedRuns, 1);
    EXPECT_EQ(points[2].error, std::numeric_limits<double>::infinity());
    EXPECT_FALSE(points[2].withinTolerance);
}

TEST(CalibrationCandidates, AMonitoredTargetDoesNotCount) {
    CalibrationRequest request = frictionAndModulus();
    request.tolerances.modulusWeight = 0.0;
    const std::vector<Measurement> measurements = {measured(25.0, 1e9, 100e3, 30.5, 40e6)};
    const std::vector<CandidatePoint> points = candidatePoints(request, measurements);
    ASSERT_EQ(points.size(), 1u);
    EXPECT_NEAR(points[0].error, 0.5, 1e-12);
    EXPECT_TRUE(points[0].withinTolerance);
}

}  // namespace
}  // namespace graincal::calibration
