#pragma once
// Rolling resistance, the elastic–plastic spring–dashpot model (Ai, Chen, Rotter & Ooi 2011,
// "model C"; LIGGGHTS' epsd2). With ω_r the relative rolling angular velocity of body 1 against
// body 2 (its part about the normal removed in 3D):
//   k_r = 2.25 k_n μ_r² R*²,      M_k ← M_k − k_r ω_r Δt,   |M_k| ≤ M_max = μ_r R* F_n,elastic
//   M_d = −η_r · 2√(I_r k_r) ω_r  while |M_k| < M_max, 0 once the spring yields,
//   I_r = [1/(I_1 + m_1 r_1²) + 1/(I_2 + m_2 r_2²)]⁻¹.
// The torque M_k + M_d acts on body 1 and its opposite on body 2. A sphere on a slope of angle θ
// then stays put while tan θ < μ_r (and tan θ < μ).

#include "graincal/engine/material.hpp"
#include "graincal/engine/space.hpp"

#include <algorithm>
#include <cmath>

namespace graincal {

/// No rolling resistance: compiled out of the contact loop entirely.
struct NoRolling {
    struct Parameters {};
    static Parameters combine(const Material&, const Material&, double) { return {}; }
};

struct ElasticPlasticRolling {
    struct Parameters {
        double coefficient;     ///< μ_r of the pair
        double viscousDamping;  ///< η_r
    };

    static Parameters combine(const Material& a, const Material& b, double viscousDamping) {
        return {std::min(a.rollingResistance, b.rollingResistance), viscousDamping};
    }

    /// Returns the rolling torque on body 1 and updates `springTorque` (the history).
    template <int D>
    static typename Space<D>::Ang torque(typename Space<D>::Ang& springTorque,
                                         const typename Space<D>::Vec& normal,
                                         const typename Space<D>::Ang& relativeSpin,
                                         const Parameters& p, double normalStiffness,
                                         double elasticNormalForce, double effectiveRadius,
                                         double rollingInertia, double dt) {
        using S = Space<D>;
        using Ang = typename S::Ang;
        if (p.coefficient <= 0.0) return S::zeroAng();
        const Ang rolling = S::tangentialPart(relativeSpin, normal);
        const double before = S::norm(springTorque);
        springTorque = S::tangentialPart(springTorque, normal);
        const double after = S::norm(springTorque);
        if (after > 0.0) springTorque = springTorque * (before / after);
        const double muR = p.coefficient * effectiveRadius;
        const double stiffness = 2.25 * normalStiffness * muR * muR;
        springTorque = springTorque - stiffness * dt * rolling;
        const double limit = muR * elasticNormalForce;
        const double magnitude = S::norm(springTorque);
        if (magnitude >= limit) {
            if (magnitude > 0.0) springTorque = springTorque * (limit / magnitude);
            return springTorque;
        }
        const double damping = p.viscousDamping * 2.0 * std::sqrt(rollingInertia * stiffness);
        return springTorque - damping * rolling;
    }
};

}  // namespace graincal
