#pragma once
// Particle state as contiguous arrays (structure of arrays): the contact loop reads positions,
// velocities and radii of two particles at a time, the integrator streams through each array.

#include "graincal/engine/space.hpp"

#include <cstdint>
#include <vector>

namespace graincal {

/// Degrees of freedom that the integrator leaves alone: a blocked component keeps the velocity it
/// has, so blocking it and setting the velocity prescribes a motion.
namespace dof {
constexpr std::uint8_t translationX = 1u << 0;
constexpr std::uint8_t translationY = 1u << 1;
constexpr std::uint8_t translationZ = 1u << 2;
constexpr std::uint8_t rotationX = 1u << 3;
constexpr std::uint8_t rotationY = 1u << 4;
constexpr std::uint8_t rotationZ = 1u << 5;
constexpr std::uint8_t allRotations = rotationX | rotationY | rotationZ;
constexpr std::uint8_t all = 0x3f;
}  // namespace dof

template <int D>
struct Particles {
    using Vec = typename Space<D>::Vec;
    using Ang = typename Space<D>::Ang;

    std::vector<Vec> position;
    std::vector<Vec> velocity;
    std::vector<Ang> angularVelocity;
    std::vector<Vec> force;   ///< contact forces of the last step (gravity not included)
    std::vector<Ang> torque;  ///< contact torques of the last step
    std::vector<double> radius;
    std::vector<double> mass;
    std::vector<double> inverseMass;
    std::vector<double> inverseInertia;
    std::vector<std::uint16_t> material;
    std::vector<std::uint8_t> blocked;  ///< dof:: mask

    std::size_t size() const { return radius.size(); }
    double inertia(std::size_t i) const { return 0.4 * mass[i] * radius[i] * radius[i]; }
};

}  // namespace graincal
