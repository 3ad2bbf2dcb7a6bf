#pragma once
// A packing set up for a test (and for tools such as the benchmark): its grains and the six
// (in plane strain four) walls of its box with the test's material, and the loop that drives
// stress-controlled walls to equilibrium.

#include "graincal/engine/simulation.hpp"
#include "graincal/lab/conditions.hpp"
#include "graincal/lab/packing.hpp"
#include "graincal/lab/snapshot.hpp"

#include <array>
#include <functional>

namespace graincal::lab {

template <int D>
struct Sample {
    Simulation<D> sim;
    std::array<int, D> lower{};  ///< wall ids
    std::array<int, D> upper{};
    int grains = 0;  ///< material ids
    int walls = 0;

    static constexpr int axial = D - 1;
    double stress(int axis) const {
        return 0.5 * (sim.wallStress(lower[axis]) + sim.wallStress(upper[axis]));
    }
    /// The servo the conditions ask for: graincal's, its wall speed capped from the
    /// inertial-number ceiling at the goal stress, or Yade's TriaxialStressController.
    StressServo servoFor(double goalStress, const TestConditions& conditions, double meanDiameter,
                         int axis) const;
};

template <int D>
Sample<D> buildSample(const Packing& packing, const TestConditions& conditions,
                      const typename Space<D>::Vec& gravity);

/// What settle() stopped on.
struct Settled {
    bool reached = false;
    std::int64_t steps = 0;
    double unbalancedForce = 0.0;
    double worstStressError = 0.0;  ///< largest |σ/σ_goal − 1| of the stress-controlled walls
};

/// Runs until the unbalanced force and every stress-controlled wall are within limits, checking
/// every `checkEvery` steps; stops early if the run fails or is cancelled (the sim then says why).
template <int D>
Settled settle(Sample<D>& sample, double unbalancedLimit, double stressTolerance,
               std::int64_t maxSteps, const RunControl& control,
               const std::function<void(const Settled&)>& onCheck = {}, int checkEvery = 500);

template <int D>
Snapshot takeSnapshot(const Simulation<D>& sim, const std::string& label);

/// Marks the run failed as cancelled when the control asks for it.
template <int D>
bool cancelIfRequested(Simulation<D>& sim, const RunControl& control);

}  // namespace graincal::lab
