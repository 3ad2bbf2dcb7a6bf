#pragma once
// What the calibration tests look up in a result by name: a target's outcome, a parameter's
// interval. A missing one throws, so that a test fails on the lookup rather than reading junk.

#include <stdexcept>
#include <string>

#include "graincal/calibration/calibration.hpp"

namespace graincal::calibration::testing {

inline const TargetOutcome& outcome(const CalibrationResult& result, const std::string& name) {
    for (const TargetOutcome& o : result.targets) {
        if (o.name == name) return o;
    }
    throw std::runtime_error("no target " + name);
}

inline const ParameterInterval& interval(const CalibrationResult& result, Parameter p) {
    for (const ParameterInterval& i : result.uncertainty.intervals) {
        if (i.parameter == p) return i;
    }
    throw std::runtime_error("no interval");
}

}  // namespace graincal::calibration::testing
