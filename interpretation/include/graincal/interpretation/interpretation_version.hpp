#pragma once
// The version of the interpretation: what is read from the engine's curves (the fits of this
// library and the lab report that writes them, lab/src/report.cpp). A stored result
// is served from the cache only under the version that made it, so this changes with every
// change of the interpretation's output and only then. tests/lab/fingerprint_test.cpp
// pins the report of fixed curves and fails until it is bumped; it prints the command that
// refreshes the pin.

namespace graincal::interpretation {

inline constexpr const char* kInterpretationVersion = "9";

}  // namespace graincal::interpretation
