#pragma once
// The tangential part shared by every law: a spring with history, a dashpot and a Coulomb
// slider. The codes people run differ here, so the spring is one of four named variants (in
// LAMMPS' naming, src/GRANULAR/gran_sub_mod_tangential.cpp), a template parameter of the contact
// loop:
//
//   mindlin                 history ξ (accumulated tangential displacement),
//                           F_s = −k_t(δ) ξ: the force follows k_t whenever the overlap changes
//                           (graincal's default; LIGGGHTS' tangential_history).
//   mindlin/force           history F_s itself, ΔF_s = −k_t(δ) Δξ: a change of the overlap
//                           leaves the force as it was (Yade's Law2_ScGeom_MindlinPhys_Mindlin,
//                           pkg/dem/HertzMindlin.cpp; Thornton et al. 2013, eq. 18).
//   mindlin_rescale(/force) as above, and while the contact unloads (δ < δ_previous) the history
//                           is first scaled by a/a_previous = √(δ/δ_previous), the ratio of the
//                           Hertzian contact radii (Mindlin & Deresiewicz: the stick annulus
//                           shrinks with the contact), so that unloading never leaves a force the
//                           smaller contact could not carry.
//
// The history is carried with the contact plane: in plane strain a scalar along the tangent
// ẑ × n, which turns with n by construction; in 3D it is projected on the current tangent plane
// and turned with the pair's mean spin about the normal.
//
// The slider (CoulombSlider, an option) is one of two conventions:
//   DampedOnElasticNormal   |F_s + F_d| ≤ μ F_n,elastic, and when it yields the spring alone is
//                           set to carry the sliding force (graincal). The viscous part of F_n
//                           integrates to zero over an impact, so a sliding impact's tangential
//                           impulse is exactly μ times the normal one, as rigid-body impulse
//                           theory has it; and the limit never turns negative in the attractive
//                           tail of a damped impact.
//   SpringOnTotalNormal     |F_s| ≤ μ |F_n| with F_n the total normal force (dashpot included,
//                           clipped if the law clips), the dashpot added only while the contact
//                           sticks (Yade's Mindlin law; LIGGGHTS' tangential_model_history.h).
// Either way the contact keeps sliding while the slip goes on and unloads elastically when it
// reverses.

#include "graincal/engine/space.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace graincal {

enum class CoulombSlider : std::uint8_t { DampedOnElasticNormal, SpringOnTotalNormal };

namespace detail {
inline bool exceeds(double force, double limit) {
    return std::abs(force) > limit;
}
inline bool exceeds(const Eigen::Vector3d& force, double limit) {
    return force.squaredNorm() > limit * limit;
}
/// `force` scaled to the length `limit` (which it exceeds).
inline double capped(double force, double limit) {
    return std::copysign(limit, force);
}
inline Eigen::Vector3d capped(const Eigen::Vector3d& force, double limit) {
    return force * (limit / std::sqrt(force.squaredNorm()));
}
}  // namespace detail

/// The history is the accumulated tangential displacement ξ; F_s = −k_t ξ.
template <bool RescaleOnUnloading>
struct TotalDisplacement {
    static constexpr const char* name = RescaleOnUnloading ? "mindlin_rescale" : "mindlin";
    static constexpr bool rescales = RescaleOnUnloading;

    template <class T>
    static T spring(T& history, const T& slip, double stiffness) {
        history += slip;
        return -stiffness * history;
    }
    /// Sets the history so that the spring gives `force`.
    template <class T>
    static void hold(T& history, const T& force, double stiffness) {
        history = stiffness > 0.0 ? T(-force / stiffness) : T(0.0 * force);
    }
};

/// The history is the spring force itself; ΔF_s = −k_t Δξ.
template <bool RescaleOnUnloading>
struct IncrementalForce {
    static constexpr const char* name =
        RescaleOnUnloading ? "mindlin_rescale/force" : "mindlin/force";
    static constexpr bool rescales = RescaleOnUnloading;

    template <class T>
    static T spring(T& history, const T& slip, double stiffness) {
        history -= stiffness * slip;
        return history;
    }
    template <class T>
    static void hold(T& history, const T& force, double) {
        history = force;
    }
};

using TangentialModel = std::variant<TotalDisplacement<false>, IncrementalForce<false>,
                                     TotalDisplacement<true>, IncrementalForce<true>>;

/// The variant registered under `name` (LAMMPS' names); throws std::invalid_argument listing the
/// known ones otherwise.
TangentialModel tangentialModelNamed(std::string_view name);
std::string tangentialModelName(const TangentialModel& model);
std::vector<std::string> tangentialModelNames();

/// What the slider needs of the contact's normal response.
struct SliderInput {
    double stiffness;           ///< k_t [N/m]
    double damping;             ///< γ_t [N s/m]
    double friction;            ///< μ
    double elasticNormalForce;  ///< [N]
    double totalNormalForce;    ///< elastic + viscous [N]
    double unloading;  ///< a/a_previous = √(δ/δ_previous) if the contact unloads, else 1
    CoulombSlider rule;
};

/// The tangential force on body 2 from the slip `slip` = v_t dt over this step and the slip
/// velocity `slipVelocity`; updates `history`. T is the scalar (plane strain) or the vector (3D).
template <class Model, class T>
[[gnu::always_inline]] inline T slide(T& history, const T& slip, const T& slipVelocity,
                                      const SliderInput& in) {
    if constexpr (Model::rescales) {
        if (in.unloading < 1.0) history *= in.unloading;
    }
    const T spring = Model::spring(history, slip, in.stiffness);
    if (in.rule == CoulombSlider::DampedOnElasticNormal) {
        const T force = spring - in.damping * slipVelocity;
        const double limit = in.friction * in.elasticNormalForce;
        if (!detail::exceeds(force, limit)) return force;
        const T slid = detail::capped(force, limit);
        Model::hold(history, slid, in.stiffness);
        return slid;
    }
    const double limit = in.friction * std::abs(in.totalNormalForce);
    if (!detail::exceeds(spring, limit)) return T(spring - in.damping * slipVelocity);
    const T slid = detail::capped(spring, limit);
    Model::hold(history, slid, in.stiffness);
    return slid;
}

/// Turns a 3D history with the contact plane: projection without renormalising (the normal turns
/// by ~1e-6 rad a step in a packing, so the length lost, (θ²/2)|h|, is ~1e-12 of it per step).
inline void carryWithContactPlane(Eigen::Vector3d& history, const Eigen::Vector3d& normal,
                                  const Eigen::Vector3d& meanSpin, double dt) {
    history += (dt * meanSpin.dot(normal)) * normal.cross(history);
    history -= history.dot(normal) * normal;
}

}  // namespace graincal
