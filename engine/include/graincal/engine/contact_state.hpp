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
    using Shear = typename Space<D>::Shear;

    // History, carried over when the list is rebuilt.
    Vec force = Vec::Zero();                  ///< force on `second` at the last step
    Shear shear = Space<D>::zeroShear();      ///< accumulated tangential displacement ξ
    Ang rollingTorque = Space<D>::zeroAng();  ///< elastic rolling torque on `first`
    double normalForce = 0.0;                 ///< last normal force, 0 when apart
    double overlap = 0.0;                     ///< last overlap; ≤ 0 when apart
    // Fixed for the pair while the list stands (recomputed at every rebuild).
    double effectiveRadius = 0.0;  ///< R* = r1 r2 / (r1 + r2), or r1 against a wall
    double effectiveMass = 0.0;    ///< m* = m1 m2 / (m1 + m2), or m1 against a wall
    std::uint32_t first = 0;       ///< particle
    std::uint32_t second = 0;      ///< particle (> first), or wall index for a wall contact

    /// Copies what the contact law remembers from `older`, keeping this entry's pair constants.
    void inherit(const ContactState& older) {
        force = older.force;
        shear = older.shear;
        rollingTorque = older.rollingTorque;
        normalForce = older.normalForce;
        overlap = older.overlap;
    }

    bool touching() const { return overlap > 0.0; }
};

}  // namespace graincal
