#pragma once
// The loops over contacts, written once as templates over the dimension, the contact law and the
// rolling model: no virtual call and no allocation per contact.
//
// Geometry of a pair (i, j): n = (x_j − x_i)/|x_j − x_i|, δ = r_i + r_j − |x_j − x_i|, lever arms
// to the contact point l = r − δ/2, relative velocity of j against i at the contact point
//   v = v_j − v_i − (l_i ω_i + l_j ω_j) × n,   approach rate −v·n,   slip v_t = v − (v·n) n.
// A wall is a body of infinite radius and mass moving along its axis.

#include "graincal/engine/contact_laws/rolling_resistance.hpp"
#include "graincal/engine/contact_laws/tangential_slider.hpp"
#include "graincal/engine/contact_state.hpp"
#include "graincal/engine/particles.hpp"
#include "graincal/engine/walls.hpp"

#include <cmath>
#include <type_traits>
#include <vector>

namespace graincal::detail {

template <int D, class Law>
struct ContactTables {
    const std::vector<typename Law::Parameters>& law;
    const std::vector<ElasticPlasticRolling::Parameters>& rolling;
    std::size_t materials;
    CoulombSlider slider;
    double wallEffectiveRadius;  ///< R* of a wall contact over the grain's radius
};

/// Per-particle stiffness sums for the time step estimate (see time_step.hpp).
template <int D>
struct StiffnessSums {
    std::vector<typename Space<D>::Vec> translation;
    std::vector<typename Space<D>::Ang> rotation;
};

template <int D>
inline void resetContact(ContactState<D>& c) {
    c.shear = Space<D>::zeroShear();
    c.force.setZero();
    c.rollingTorque = Space<D>::zeroAng();
    c.normalForce = 0.0;
    c.overlap = 0.0;
}

template <int D>
inline void addStiffness(StiffnessSums<D>& sums, std::size_t i, const typename Space<D>::Vec& n,
                         double kn, double kt, double lever, double rollingStiffness) {
    for (int a = 0; a < D; ++a) {
        const double na2 = n[a] * n[a];
        sums.translation[i][a] += kt + (kn - kt) * na2;
    }
    if constexpr (D == 2) {
        sums.rotation[i] += kt * lever * lever + rollingStiffness;
    } else {
        for (int a = 0; a < 3; ++a)
            sums.rotation[i][a] += kt * lever * lever * (1.0 - n[a] * n[a]) + rollingStiffness;
    }
}

/// The tangential force on body 2 and its moment arm n × F_t, from the relative velocity v at
/// the contact point; updates the contact's history.
template <int D>
struct Tangential {
    typename Space<D>::Vec force;
    typename Space<D>::Ang arm;  ///< n × force
};

/// a/a_previous = √(δ/δ_previous) while the contact unloads, 1 otherwise (for the rescaled
/// tangential models).
inline double unloadingRatio(double previousOverlap, double overlap) {
    return previousOverlap > overlap ? std::sqrt(overlap / previousOverlap) : 1.0;
}

template <int D, class Model>
[[gnu::always_inline]] inline Tangential<D> tangentialForce(
    ContactState<D>& c, const typename Space<D>::Vec& n, const typename Space<D>::Vec& v,
    const typename Space<D>::Ang& meanSpin, const ContactResponse& r, double friction,
    double overlap, CoulombSlider rule, double dt) {
    const SliderInput in{r.tangentialStiffness,
                         r.tangentialDamping,
                         friction,
                         r.elasticNormalForce,
                         r.normalForce,
                         Model::rescales ? unloadingRatio(c.overlap, overlap) : 1.0,
                         rule};
    if constexpr (D == 2) {
        const auto t = Space<2>::tangent(n);
        const double slipSpeed = v.dot(t);
        const double f = slide<Model>(c.shear, slipSpeed * dt, slipSpeed, in);
        return {f * t, f};
    } else {
        const typename Space<3>::Vec slip = v - v.dot(n) * n;
        carryWithContactPlane(c.shear, n, meanSpin, dt);
        const typename Space<3>::Vec f = slide<Model>(c.shear, Space<3>::Vec(slip * dt), slip, in);
        return {f, n.cross(f)};
    }
}

// Both loops are flattened: everything they call (the law, the slider, the contact-plane carry,
// Eigen's small-vector assignments, the rolling torque) is inlined whatever GCC's unit-growth
// budget says. simulation.cpp instantiates them for every law x tangential model x rolling x
// stiffness; since the tangential models came in (4x the instantiations), the budget
// (--param inline-unit-growth) ran out part-way through the unit and the 3D kernel called
// carryWithContactPlane, resetContact and Eigen's call_dense_assignment_loop out of line per
// contact (30 -> 42 ns per contact, issue 24).
template <int D, class Law, class Model, class Rolling, bool Stiffness>
[[gnu::flatten]] void particleContacts(Particles<D>& p, std::vector<ContactState<D>>& pairs,
                                       const ContactTables<D, Law>& tables, double dt,
                                       StiffnessSums<D>* sums) {
    using S = Space<D>;
    using Vec = typename S::Vec;
    using Ang = typename S::Ang;
    const std::size_t nm = tables.materials;
    for (auto& c : pairs) {
        const std::uint32_t i = c.first, j = c.second;
        const Vec d = p.position[j] - p.position[i];
        const double ri = p.radius[i], rj = p.radius[j];
        const double reach = ri + rj;
        const double distance2 = d.squaredNorm();
        if (distance2 >= reach * reach) {
            if (c.overlap != 0.0) resetContact<D>(c);
            continue;
        }
        const double distance = std::sqrt(distance2);
        const Vec n = d / distance;
        const double overlap = reach - distance;
        const double li = ri - 0.5 * overlap, lj = rj - 0.5 * overlap;
        const Vec v = (p.velocity[j] - p.velocity[i]) -
                      S::cross(Ang(li * p.angularVelocity[i] + lj * p.angularVelocity[j]), n);
        const ContactGeometry g{overlap, -v.dot(n), ri, rj, c.effectiveRadius, c.effectiveMass};
        const std::size_t pairIndex = p.material[i] * nm + p.material[j];
        const auto& law = tables.law[pairIndex];
        const ContactResponse r = Law::evaluate(law, g);
        const Ang meanSpin = 0.5 * (p.angularVelocity[i] + p.angularVelocity[j]);
        const Tangential<D> t = tangentialForce<D, Model>(c, n, v, meanSpin, r, law.friction,
                                                          overlap, tables.slider, dt);
        const Vec f = r.normalForce * n + t.force;
        p.force[j] += f;
        p.force[i] -= f;
        p.torque[i] -= li * t.arm;
        p.torque[j] -= lj * t.arm;
        double rollingStiffness = 0.0;
        if constexpr (!std::is_same_v<Rolling, NoRolling>) {
            const auto& rolling = tables.rolling[pairIndex];
            const double mi = p.mass[i], mj = p.mass[j];
            const double inertia = 1.0 / (1.0 / (1.4 * mi * ri * ri) + 1.0 / (1.4 * mj * rj * rj));
            const Ang m = Rolling::template torque<D>(
                c.rollingTorque, n, Ang(p.angularVelocity[i] - p.angularVelocity[j]), rolling,
                r.normalStiffness, r.elasticNormalForce, c.effectiveRadius, inertia, dt);
            p.torque[i] += m;
            p.torque[j] -= m;
            if constexpr (Stiffness) {
                const double muR = rolling.coefficient * c.effectiveRadius;
                rollingStiffness = 2.25 * r.normalStiffness * muR * muR;
            }
        }
        c.force = f;
        c.normalForce = r.normalForce;
        c.overlap = overlap;
        if constexpr (Stiffness) {
            addStiffness<D>(*sums, i, n, r.normalStiffness, r.tangentialStiffness, li,
                            rollingStiffness);
            addStiffness<D>(*sums, j, n, r.normalStiffness, r.tangentialStiffness, lj,
                            rollingStiffness);
        }
    }
}

template <int D, class Law, class Model, class Rolling, bool Stiffness>
[[gnu::flatten]] void wallContacts(Particles<D>& p, std::vector<Wall<D>>& walls,
                                   std::vector<ContactState<D>>& pairs,
                                   const ContactTables<D, Law>& tables, double dt,
                                   StiffnessSums<D>* sums) {
    using S = Space<D>;
    using Vec = typename S::Vec;
    using Ang = typename S::Ang;
    const std::size_t nm = tables.materials;
    for (auto& c : pairs) {
        const std::uint32_t i = c.first;
        Wall<D>& wall = walls[c.second];
        const double ri = p.radius[i];
        const double gap = wall.inward() * (p.position[i][wall.axis] - wall.position);
        const double overlap = ri - gap;
        if (overlap <= 0.0) {
            if (c.overlap != 0.0) resetContact<D>(c);
            continue;
        }
        Vec n = Vec::Zero();
        n[wall.axis] = -wall.inward();
        Vec wallVelocity = Vec::Zero();
        wallVelocity[wall.axis] = wall.velocity;
        const double li = ri - 0.5 * overlap;
        const Vec v = wallVelocity - p.velocity[i] - S::cross(Ang(li * p.angularVelocity[i]), n);
        const double effectiveRadius = tables.wallEffectiveRadius * ri;
        const ContactGeometry g{overlap, -v.dot(n), ri, ri, effectiveRadius, c.effectiveMass};
        const std::size_t pairIndex = p.material[i] * nm + wall.material;
        const auto& law = tables.law[pairIndex];
        const ContactResponse r = Law::evaluate(law, g);
        const Tangential<D> t = tangentialForce<D, Model>(
            c, n, v, Ang(0.5 * p.angularVelocity[i]), r, law.friction, overlap, tables.slider, dt);
        const Vec f = r.normalForce * n + t.force;
        p.force[i] -= f;
        p.torque[i] -= li * t.arm;
        wall.force += f;
        wall.normalForce += r.normalForce;
        wall.contactStiffness += r.normalStiffness;
        double rollingStiffness = 0.0;
        if constexpr (!std::is_same_v<Rolling, NoRolling>) {
            const auto& rolling = tables.rolling[pairIndex];
            const Ang m = Rolling::template torque<D>(
                c.rollingTorque, n, p.angularVelocity[i], rolling, r.normalStiffness,
                r.elasticNormalForce, effectiveRadius, 1.4 * c.effectiveMass * ri * ri, dt);
            p.torque[i] += m;
            if constexpr (Stiffness) {
                const double muR = rolling.coefficient * effectiveRadius;
                rollingStiffness = 2.25 * r.normalStiffness * muR * muR;
            }
        }
        c.force = f;
        c.normalForce = r.normalForce;
        c.overlap = overlap;
        if constexpr (Stiffness)
            addStiffness<D>(*sums, i, n, r.normalStiffness, r.tangentialStiffness, li,
                            rollingStiffness);
    }
}

}  // namespace graincal::detail
