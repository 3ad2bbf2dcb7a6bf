#pragma once
// The message validateCalibrationRequest() refuses a request with, for the tests of each
// target's refusals: a valid request of the test's own, changed by one lambda.

#include <functional>
#include <stdexcept>
#include <string>

#include "graincal/calibration/calibration.hpp"

namespace graincal::calibration::testing {

/// The message of the std::invalid_argument that `change` on `valid` makes validation throw;
/// "(accepted)" when it throws none.
inline std::string refusalOf(CalibrationRequest valid,
                             const std::function<void(CalibrationRequest&)>& change) {
    change(valid);
    try {
        validateCalibrationRequest(valid);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace graincal::calibration::testing

/// The refusal of `change` (through the test file's own refusal()) begins with "<field>: ".
#define EXPECT_REFUSED_NAMING(field, change) \
    EXPECT_EQ(refusal(change).rfind(field ":", 0), 0u) << refusal(change)
