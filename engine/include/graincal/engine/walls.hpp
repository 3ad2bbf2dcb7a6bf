#pragma once
// Axis-aligned rigid walls: infinite planes with a material, fixed, moving at a set velocity, or
// driven by a stress servo toward a goal stress.
//
// The servo (as Yade's TriaxialStressController) moves the wall each step by the displacement
// its contacts' stiffness says would remove a fraction of the force error, plus an integral of
// it that learns the steady speed a moving goal needs (a sample that dilates while sheared),
//   e = (σ_goal − σ) A / K_wall,  K_wall = Σ contact normal stiffness,
//   I ← I + g_i e,   Δx = g e + I,
// smoothed over steps and capped at a maximum speed. Without the integral the wall would trail
// a steady motion by Δσ = v K dt / (g A). The packing behind the wall is softer than
// the wall contacts, so a full correction (g = 1) would only be right for a rigid packing; and it
// answers with a delay of many steps, so g is small (default 0.1): the wall then closes in on
// the goal within a few thousand steps and overshoots a step change of the goal by ~1 %.

#include "graincal/engine/space.hpp"

#include <cstdint>

namespace graincal {

enum class WallSide : std::uint8_t {
    Lower,  ///< particles lie on the +axis side
    Upper   ///< particles lie on the −axis side
};

enum class WallControl : std::uint8_t { Fixed, Velocity, Stress };

struct StressServo {
    double goalStress = 0.0;  ///< Pa, compression positive
    double gain = 0.1;        ///< fraction of the stiffness-predicted correction applied per step
    double integralGain = 0.002;  ///< fraction of it accumulated into the steady motion per step
    double smoothing = 0.9;       ///< weight of the previous speed
    double maxSpeed = 0.1;        ///< m/s
    /// Yade's TriaxialStressController instead: the correction is clipped at maxSpeed dt before
    /// the gain (a wall without contacts moves by that), and the smoothed speed is not capped.
    bool clipCorrection = false;
};

template <int D>
struct Wall {
    using Vec = typename Space<D>::Vec;

    int axis = 0;
    WallSide side = WallSide::Lower;
    double position = 0.0;  ///< coordinate of the plane along `axis`
    double velocity = 0.0;  ///< along +axis
    WallControl control = WallControl::Fixed;
    StressServo servo;
    std::uint16_t material = 0;

    // Measured at the last step.
    double normalForce = 0.0;       ///< force the particles push it with, outward positive
    double contactStiffness = 0.0;  ///< Σ normal stiffness of its contacts
    double servoIntegral = 0.0;     ///< m per step, the servo's learned steady motion
    Vec force = Vec::Zero();        ///< total force the particles exert on it

    /// +1 for a lower wall (its inward normal is +axis), −1 for an upper one.
    double inward() const { return side == WallSide::Lower ? 1.0 : -1.0; }
};

}  // namespace graincal
