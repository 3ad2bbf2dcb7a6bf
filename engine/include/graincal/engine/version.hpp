#pragma once
// The version of what the engine produces from a spec: the packings and the curves. The store
// reuses a packing or a run only under the version that made it, so this changes with every
// change of the engine's output (a contact law, the integrator, the servo, the packing
// generator, a default) and only then. tests/lab/fingerprint_test.cpp pins a small
// run's curves and fails until it is bumped; it prints the command that refreshes the pin.

namespace graincal {

inline constexpr const char* kEngineVersion = "8";

}  // namespace graincal
