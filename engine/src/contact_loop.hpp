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

// Compute, then gather: a contact pass writes what each contact adds to its bodies into the
// contact's own share, touching nothing else, so that it can be split over threads anywhere; the
// gather (gather.hpp) then sums the shares of each grain in the order in which a single loop over
// the lists would have added them. The shares hold the very addends of that loop (f, l_i n × F_t,
// the rolling torque), never a partial sum, so each grain sees the same additions in the same
// order from the same +0 start: bit for bit the same result. On one thread there is nothing to
// split: the contacts add the same addends onto their grains and walls as they go (OntoBodies),
// the plain scatter loop, which the gather would only repeat at the cost of the shares' memory.

/// What a particle–particle contact adds to one of its grains, kept in that grain's own run of
/// shares (Incidence::slot): F, to be added to `second` and subtracted from `first`, and the
/// lever torque, subtracted; with rolling resistance the rolling torque too, in a share of its
/// own (added to `first`, subtracted from `second`). All zero when the pair does not touch
/// (adding +0 changes no sum: a sum that starts at +0 is never −0). A contact writes its two
/// grains' shares; the gather then reads each grain's shares one after the other.
template <int D>
struct GrainShare {
    typename Space<D>::Vec force;
    typename Space<D>::Ang lever;
};

/// What a particle–wall contact adds: −force and −lever, then +rolling to the grain; +force,
/// +normalForce and +normalStiffness to the wall.
template <int D>
struct WallShare {
    typename Space<D>::Vec force;
    typename Space<D>::Ang lever;
    typename Space<D>::Ang rolling;
    double normalForce;
    double normalStiffness;
};

/// The stiffness addends of a contact (addStiffness), only on the steps that estimate the time
/// step: translation is the same for both bodies, rotation[side] differs by the lever.
template <int D>
struct StiffnessShare {
    typename Space<D>::Vec translation;
    typename Space<D>::Ang rotation[2];
};

template <int D>
inline void clearShare(GrainShare<D>& s) {
    s.force.setZero();
    s.lever = Space<D>::zeroAng();
}

template <int D>
inline void clearShare(WallShare<D>& s) {
    s.force.setZero();
    s.lever = s.rolling = Space<D>::zeroAng();
    s.normalForce = s.normalStiffness = 0.0;
}

template <int D>
inline void clearShare(StiffnessShare<D>& s) {
    s.translation.setZero();
    s.rotation[0] = s.rotation[1] = Space<D>::zeroAng();
}

template <int D>
inline void resetContact(ContactState<D>& c) {
    c.shear = Space<D>::zeroShear();
    c.force.setZero();
    c.rollingTorque = Space<D>::zeroAng();
    c.normalForce = 0.0;
    c.overlap = 0.0;
}

/// The addends k_n n_a² + k_t (1 − n_a²) of a contact to the translational stiffness of either
/// body.
template <int D>
inline typename Space<D>::Vec translationStiffness(const typename Space<D>::Vec& n, double kn,
                                                   double kt) {
    typename Space<D>::Vec k;
    for (int a = 0; a < D; ++a) {
        const double na2 = n[a] * n[a];
        k[a] = kt + (kn - kt) * na2;
    }
    return k;
}

/// The addends k_t l² (1 − n_a²) + k_r of a contact to the rotational stiffness of the body at
/// lever l.
template <int D>
inline typename Space<D>::Ang rotationStiffness(const typename Space<D>::Vec& n, double kt,
                                                double lever, double rollingStiffness) {
    if constexpr (D == 2) {
        return kt * lever * lever + rollingStiffness;
    } else {
        typename Space<D>::Ang k;
        for (int a = 0; a < 3; ++a)
            k[a] = kt * lever * lever * (1.0 - n[a] * n[a]) + rollingStiffness;
        return k;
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

/// What the contact loops read of the grains: the arrays' data, taken once before the loop, so
/// that the pointers stay in registers (as the sinks' do) instead of being read again from the
/// containers after every store of an addend or a history.
template <int D>
struct ParticleArrays {
    const typename Space<D>::Vec* position;
    const typename Space<D>::Vec* velocity;
    const typename Space<D>::Ang* angularVelocity;
    const double* radius;
    const double* mass;
    const std::uint16_t* material;
    explicit ParticleArrays(const Particles<D>& p)
        : position(p.position.data()),
          velocity(p.velocity.data()),
          angularVelocity(p.angularVelocity.data()),
          radius(p.radius.data()),
          mass(p.mass.data()),
          material(p.material.data()) {}
};

/// Where a contact's addends go, on one thread: onto its grains, its wall and the stiffness sums
/// as soon as it is computed, the plain scatter loop (no share written, none read back: on one
/// thread the shares and the gather only cost, about 10 % in plane strain).
template <int D, bool Stiffness>
struct OntoBodies {
    using Vec = typename Space<D>::Vec;
    using Ang = typename Space<D>::Ang;
    // The arrays' data, not the containers: the sink is passed by value and its pointers stay in
    // registers (Eigen's packet stores may alias anything, so a pointer read through a reference
    // or a std::vector would be read again after every store).
    Vec* force;
    Ang* torque;
    Wall<D>* walls;
    StiffnessSums<D>* sums;

    void pairApart(std::size_t, std::uint32_t, std::uint32_t) {}
    void wallApart(std::size_t, std::uint32_t) {}
    void pair(std::size_t, std::uint32_t i, std::uint32_t j, const Vec& f, const Ang& leverI,
              const Ang& leverJ) {
        force[j] += f;
        force[i] -= f;
        torque[i] -= leverI;
        torque[j] -= leverJ;
    }
    void pairRolling(std::size_t, std::uint32_t i, std::uint32_t j, const Ang& m) {
        torque[i] += m;
        torque[j] -= m;
    }
    void pairStiffness(std::size_t, std::uint32_t i, std::uint32_t j, const Vec& n, double kn,
                       double kt, double li, double lj, double rollingStiffness) {
        sums->translation[i] += translationStiffness<D>(n, kn, kt);
        sums->rotation[i] += rotationStiffness<D>(n, kt, li, rollingStiffness);
        sums->translation[j] += translationStiffness<D>(n, kn, kt);
        sums->rotation[j] += rotationStiffness<D>(n, kt, lj, rollingStiffness);
    }
    void wall(std::size_t, std::uint32_t i, std::uint32_t w, const Vec& f, const Ang& lever,
              double normalForce, double normalStiffness) {
        force[i] -= f;
        torque[i] -= lever;
        walls[w].force += f;
        walls[w].normalForce += normalForce;
        walls[w].contactStiffness += normalStiffness;
    }
    void wallRolling(std::size_t, std::uint32_t i, const Ang& m) { torque[i] += m; }
    void wallStiffness(std::size_t, std::uint32_t i, const Vec& n, double kn, double kt, double li,
                       double rollingStiffness) {
        sums->translation[i] += translationStiffness<D>(n, kn, kt);
        sums->rotation[i] += rotationStiffness<D>(n, kt, li, rollingStiffness);
    }
};

/// Where a contact's addends go, on several threads (Split, gather.hpp): onto a grain as on one
/// thread when the grain is not shared (all its contacts are in its own part's chunk, which adds
/// them in list order), into the grain's own share when it is (its contacts are computed in two
/// parts' chunks, and the gather adds its shares in list order). A wall contact always writes its
/// share too (the walls' sums are gathered in list order), and the stiffness addends always go
/// into shares (gathered on the steps that estimate the time step).
template <int D, bool Stiffness>
struct SplitSink {
    using Vec = typename Space<D>::Vec;
    using Ang = typename Space<D>::Ang;
    Vec* force;  ///< the grains' (as OntoBodies)
    Ang* torque;
    const std::uint8_t* shared;  ///< Split::shared
    const std::uint32_t* slot;   ///< Incidence::slot: entry k's shares at slot[2 k], slot[2 k + 1]
    GrainShare<D>* grainShares;
    Ang* grainRolling;  ///< indexed as grainShares, with rolling resistance only
    WallShare<D>* wallShares;
    StiffnessShare<D>* pairStiffnessShares;
    StiffnessShare<D>* wallStiffnessShares;

    void pairApart(std::size_t k, std::uint32_t i, std::uint32_t j) {
        if (shared[i]) {
            clearShare<D>(grainShares[slot[2 * k]]);
            if (grainRolling) grainRolling[slot[2 * k]] = Space<D>::zeroAng();
        }
        if (shared[j]) {
            clearShare<D>(grainShares[slot[2 * k + 1]]);
            if (grainRolling) grainRolling[slot[2 * k + 1]] = Space<D>::zeroAng();
        }
        if constexpr (Stiffness) clearShare<D>(pairStiffnessShares[k]);
    }
    void wallApart(std::size_t k, std::uint32_t) {
        clearShare<D>(wallShares[k]);
        if constexpr (Stiffness) clearShare<D>(wallStiffnessShares[k]);
    }
    void pair(std::size_t k, std::uint32_t i, std::uint32_t j, const Vec& f, const Ang& leverI,
              const Ang& leverJ) {
        if (shared[j]) {
            GrainShare<D>& second = grainShares[slot[2 * k + 1]];
            second.force = f;
            second.lever = leverJ;
        } else {
            force[j] += f;
            torque[j] -= leverJ;
        }
        if (shared[i]) {
            GrainShare<D>& first = grainShares[slot[2 * k]];
            first.force = f;
            first.lever = leverI;
        } else {
            force[i] -= f;
            torque[i] -= leverI;
        }
    }
    void pairRolling(std::size_t k, std::uint32_t i, std::uint32_t j, const Ang& m) {
        if (shared[i])
            grainRolling[slot[2 * k]] = m;
        else
            torque[i] += m;
        if (shared[j])
            grainRolling[slot[2 * k + 1]] = m;
        else
            torque[j] -= m;
    }
    void pairStiffness(std::size_t k, std::uint32_t, std::uint32_t, const Vec& n, double kn,
                       double kt, double li, double lj, double rollingStiffness) {
        StiffnessShare<D>& s = pairStiffnessShares[k];
        s.translation = translationStiffness<D>(n, kn, kt);
        s.rotation[0] = rotationStiffness<D>(n, kt, li, rollingStiffness);
        s.rotation[1] = rotationStiffness<D>(n, kt, lj, rollingStiffness);
    }
    void wall(std::size_t k, std::uint32_t i, std::uint32_t, const Vec& f, const Ang& lever,
              double normalForce, double normalStiffness) {
        wallShares[k].force = f;
        wallShares[k].lever = lever;
        wallShares[k].normalForce = normalForce;
        wallShares[k].normalStiffness = normalStiffness;
        if (!shared[i]) {
            force[i] -= f;
            torque[i] -= lever;
        }
    }
    void wallRolling(std::size_t k, std::uint32_t i, const Ang& m) {
        wallShares[k].rolling = m;
        if (!shared[i]) torque[i] += m;
    }
    void wallStiffness(std::size_t k, std::uint32_t, const Vec& n, double kn, double kt, double li,
                       double rollingStiffness) {
        StiffnessShare<D>& s = wallStiffnessShares[k];
        s.translation = translationStiffness<D>(n, kn, kt);
        s.rotation[0] = rotationStiffness<D>(n, kt, li, rollingStiffness);
    }
};

// Both loops are flattened: everything they call (the law, the slider, the contact-plane carry,
// Eigen's small-vector assignments, the rolling torque) is inlined whatever GCC's unit-growth
// budget says. simulation.cpp instantiates them for every law x tangential model x rolling x
// stiffness; since the tangential models came in (4x the instantiations), the budget
// (--param inline-unit-growth) ran out part-way through the unit and the 3D kernel called
// carryWithContactPlane, resetContact and Eigen's call_dense_assignment_loop out of line per
// contact (30 -> 42 ns per contact, issue 24).
//
// Each loop runs over the entries [begin, end) of its list and writes only those entries and
// what the sink does with their addends (OntoBodies on one thread; SplitSink on several), so that
// any split of a list over threads computes the same.
template <int D, class Law, class Model, class Rolling, bool Stiffness, class Sink>
[[gnu::flatten]] void particleContacts(const Particles<D>& grains, ContactState<D>* pairs,
                                       std::size_t begin, std::size_t end,
                                       const ContactTables<D, Law>& tables, double dt, Sink sink) {
    using S = Space<D>;
    using Vec = typename S::Vec;
    using Ang = typename S::Ang;
    const std::size_t nm = tables.materials;
    const ParticleArrays<D> p(grains);
    const auto* const laws = tables.law.data();
    for (std::size_t k = begin; k < end; ++k) {
        ContactState<D>& c = pairs[k];
        const std::uint32_t i = c.first, j = c.second;
        const Vec d = p.position[j] - p.position[i];
        const double ri = p.radius[i], rj = p.radius[j];
        const double reach = ri + rj;
        const double distance2 = d.squaredNorm();
        if (distance2 >= reach * reach) {
            if (c.overlap != 0.0) resetContact<D>(c);
            sink.pairApart(k, i, j);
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
        const auto& law = laws[pairIndex];
        const ContactResponse r = Law::evaluate(law, g);
        const Ang meanSpin = 0.5 * (p.angularVelocity[i] + p.angularVelocity[j]);
        const Tangential<D> t = tangentialForce<D, Model>(c, n, v, meanSpin, r, law.friction,
                                                          overlap, tables.slider, dt);
        const Vec f = r.normalForce * n + t.force;
        sink.pair(k, i, j, f, Ang(li * t.arm), Ang(lj * t.arm));
        double rollingStiffness = 0.0;
        if constexpr (!std::is_same_v<Rolling, NoRolling>) {
            const auto& rolling = tables.rolling[pairIndex];
            const double mi = p.mass[i], mj = p.mass[j];
            const double inertia = 1.0 / (1.0 / (1.4 * mi * ri * ri) + 1.0 / (1.4 * mj * rj * rj));
            sink.pairRolling(
                k, i, j,
                Rolling::template torque<D>(
                    c.rollingTorque, n, Ang(p.angularVelocity[i] - p.angularVelocity[j]), rolling,
                    r.normalStiffness, r.elasticNormalForce, c.effectiveRadius, inertia, dt));
            if constexpr (Stiffness) {
                const double muR = rolling.coefficient * c.effectiveRadius;
                rollingStiffness = 2.25 * r.normalStiffness * muR * muR;
            }
        }
        c.force = f;
        c.normalForce = r.normalForce;
        c.overlap = overlap;
        if constexpr (Stiffness) {
            sink.pairStiffness(k, i, j, n, r.normalStiffness, r.tangentialStiffness, li, lj,
                               rollingStiffness);
        }
    }
}

template <int D, class Law, class Model, class Rolling, bool Stiffness, class Sink>
[[gnu::flatten]] void wallContacts(const Particles<D>& grains, const std::vector<Wall<D>>& walls,
                                   ContactState<D>* pairs, std::size_t begin, std::size_t end,
                                   const ContactTables<D, Law>& tables, double dt, Sink sink) {
    using S = Space<D>;
    using Vec = typename S::Vec;
    using Ang = typename S::Ang;
    const std::size_t nm = tables.materials;
    const ParticleArrays<D> p(grains);
    const auto* const laws = tables.law.data();
    for (std::size_t k = begin; k < end; ++k) {
        ContactState<D>& c = pairs[k];
        const std::uint32_t i = c.first;
        const Wall<D>& wall = walls[c.second];
        const double ri = p.radius[i];
        const double gap = wall.inward() * (p.position[i][wall.axis] - wall.position);
        const double overlap = ri - gap;
        if (overlap <= 0.0) {
            if (c.overlap != 0.0) resetContact<D>(c);
            sink.wallApart(k, i);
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
        const auto& law = laws[pairIndex];
        const ContactResponse r = Law::evaluate(law, g);
        const Tangential<D> t = tangentialForce<D, Model>(
            c, n, v, Ang(0.5 * p.angularVelocity[i]), r, law.friction, overlap, tables.slider, dt);
        const Vec f = r.normalForce * n + t.force;
        sink.wall(k, i, c.second, f, Ang(li * t.arm), r.normalForce, r.normalStiffness);
        double rollingStiffness = 0.0;
        if constexpr (!std::is_same_v<Rolling, NoRolling>) {
            const auto& rolling = tables.rolling[pairIndex];
            sink.wallRolling(
                k, i,
                Rolling::template torque<D>(c.rollingTorque, n, p.angularVelocity[i], rolling,
                                            r.normalStiffness, r.elasticNormalForce,
                                            effectiveRadius, 1.4 * c.effectiveMass * ri * ri, dt));
            if constexpr (Stiffness) {
                const double muR = rolling.coefficient * effectiveRadius;
                rollingStiffness = 2.25 * r.normalStiffness * muR * muR;
            }
        }
        c.force = f;
        c.normalForce = r.normalForce;
        c.overlap = overlap;
        if constexpr (Stiffness) {
            sink.wallStiffness(k, i, n, r.normalStiffness, r.tangentialStiffness, li,
                               rollingStiffness);
        }
    }
}

}  // namespace graincal::detail
