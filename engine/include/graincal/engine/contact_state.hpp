#pragma once
// One entry of a Verlet list: a particle pair (or particle–wall pair) close enough to touch
// before the list is rebuilt, with the history its law needs. The history lives in the list
// itself, so the contact loop never looks anything up; a rebuild carries it over by merging the
// old and new sorted lists.

#include "graincal/engine/space.hpp"

#include <cstdint>

namespace graincal {

template <int D>
struct ContactState {
    using Vec = typename Space<D>::Vec;
    using Ang = typename Space<D>::Ang;

    Vec shear = Vec::Zero();                  ///< accumulated tangential displacement ξ
    Vec force = Vec::Zero();                  ///< force on `second` at the last step
    Ang rollingTorque = Space<D>::zeroAng();  ///< elastic rolling torque on `first`
    double normalForce = 0.0;                 ///< last normal force, 0 when apart
    double overlap = 0.0;                     ///< last overlap; ≤ 0 when apart
    std::uint32_t first = 0;                  ///< particle
    std::uint32_t second = 0;  ///< particle (> first), or wall index for a wall contact

    bool touching() const { return overlap > 0.0; }
};

}  // namespace graincal
