#pragma once
// The tangential part shared by every law: an incremental spring on the accumulated tangential
// displacement ξ (history kept per contact), a dashpot, and a Coulomb slider |F_t| ≤ μ F_n.
// ξ is carried with the contact plane: in plane strain it is a scalar along the tangent ẑ × n,
// which turns with n by construction; in 3D it is projected on the current tangent plane and
// turned with the pair's mean spin about the normal.
//
// The slider's limit uses the elastic part of F_n (as Yade's Mindlin law). The viscous part
// integrates to zero over an impact (its coefficient depends on δ only), so the tangential
// impulse of a sliding impact is then exactly μ times the normal one, as rigid-body impulse
// theory has it; and the limit never turns negative in the attractive tail of a damped impact.
// When the slider yields, the spring alone is set to carry the sliding force, so that the
// contact keeps sliding while the slip goes on and unloads elastically when it reverses.

#include "graincal/engine/space.hpp"

#include <cmath>

namespace graincal {

template <int D>
struct TangentialSlider;

template <>
struct TangentialSlider<2> {
    using Vec = Space<2>::Vec;

    /// Returns the tangential force on body 2 (along `tangent`); updates `shear`.
    static double force(double& shear, double slipSpeed, double stiffness, double damping,
                        double friction, double elasticNormalForce, double dt) {
        shear += slipSpeed * dt;
        const double tangential = -stiffness * shear - damping * slipSpeed;
        const double limit = friction * elasticNormalForce;
        if (std::abs(tangential) <= limit) return tangential;
        const double capped = std::copysign(limit, tangential);
        shear = stiffness > 0.0 ? -capped / stiffness : 0.0;
        return capped;
    }
};

template <>
struct TangentialSlider<3> {
    using Vec = Space<3>::Vec;

    /// Returns the tangential force on body 2; updates `shear`.
    [[gnu::always_inline]] static Vec force(Vec& shear, const Vec& normal, const Vec& slipVelocity,
                                            const Vec& meanSpin, double stiffness, double damping,
                                            double friction, double elasticNormalForce, double dt) {
        // Projection without renormalising: the normal turns by ~1e-6 rad a step in a packing,
        // so the length lost, (θ²/2)|ξ|, is ~1e-12 of it per step.
        shear += (dt * meanSpin.dot(normal)) * normal.cross(shear);
        shear -= shear.dot(normal) * normal;
        shear += slipVelocity * dt;
        Vec tangential = -stiffness * shear - damping * slipVelocity;
        const double limit = friction * elasticNormalForce;
        const double magnitude2 = tangential.squaredNorm();
        if (magnitude2 > limit * limit) {
            tangential *= limit / std::sqrt(magnitude2);
            shear = stiffness > 0.0 ? Vec(-tangential / stiffness) : Vec::Zero();
        }
        return tangential;
    }
};

}  // namespace graincal
