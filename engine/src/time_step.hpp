#pragma once
// Critical time step estimates (the time step is a safety factor times the smallest of them).
//
// - Stiffness (Yade's GlobalStiffnessTimeStepper): for every free degree of freedom of every
//   particle √(m/K), with K the sum over its contacts of k_n n_a² + k_t (1 − n_a²) (translation
//   along a) or k_t l² (1 − n_a²) + k_r (rotation about a). It follows the packing as it stiffens.
// - Impact: a contact that has not formed yet has no stiffness to count. The fastest possible
//   approach (twice the largest speed) of the smallest particle on its own material and on each
//   wall reaches the overlap δ* where ½ m* v² equals the law's elastic energy; a tenth of the
//   period π√(m*/k(δ*)) at that stiffness resolves the impact.
// - P-wave r√(ρ/E) of the smallest particle: the start, before anything moves.

#include "contact_loop.hpp"
#include "graincal/engine/contact_laws/contact.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace graincal::detail {

constexpr double unbounded = std::numeric_limits<double>::infinity();

template <int D>
double stiffnessTimeStep(const Particles<D>& p, const StiffnessSums<D>& sums) {
    double smallest = unbounded;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const std::uint8_t blocked = p.blocked[i];
        for (int a = 0; a < D; ++a) {
            const double k = sums.translation[i][a];
            if (k > 0.0 && !(blocked & (1u << a))) smallest = std::min(smallest, p.mass[i] / k);
        }
        const double inertia = p.inertia(i);
        if constexpr (D == 2) {
            if (sums.rotation[i] > 0.0 && !(blocked & dof::rotationZ))
                smallest = std::min(smallest, inertia / sums.rotation[i]);
        } else {
            for (int a = 0; a < 3; ++a) {
                const double k = sums.rotation[i][a];
                if (k > 0.0 && !(blocked & (dof::rotationX << a)))
                    smallest = std::min(smallest, inertia / k);
            }
        }
    }
    return std::sqrt(smallest);
}

/// A tenth of the contact period at the deepest overlap an approach at `speed` can reach.
template <class Law>
double impactTimeStep(const typename Law::Parameters& parameters, double radius1, double radius2,
                      double effectiveRadius, double effectiveMass, double speed) {
    if (!(speed > 0.0)) return unbounded;
    const double kinetic = 0.5 * effectiveMass * speed * speed;
    ContactGeometry g{0.0, 0.0, radius1, radius2, effectiveRadius, effectiveMass};
    double lo = 0.0, hi = std::min(radius1, radius2);
    for (int iteration = 0; iteration < 60; ++iteration) {
        g.overlap = 0.5 * (lo + hi);
        (Law::elasticEnergy(parameters, g) < kinetic ? lo : hi) = g.overlap;
    }
    g.overlap = hi;
    const double k = Law::evaluate(parameters, g).normalStiffness;
    if (!(k > 0.0)) return unbounded;
    return 0.1 * std::numbers::pi * std::sqrt(effectiveMass / k);
}

}  // namespace graincal::detail
