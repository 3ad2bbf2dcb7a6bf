#pragma once
// The plain reference kernel of `graincal bench`: the contact force written as simply as it can
// be, over a frozen list of the bed's touching pairs, timed in the same run and built into the
// same binary with the same flags as the engine. The engine's ns per contact over this kernel's
// is a figure the machine mostly cancels out of: when it rises, the engine has lost something
// the plain loop has not (an inlining, a branch, a wider entry; issue 24).
//
// Per pair (i, j), with the particles' positions and velocities frozen:
//   n = (x_j − x_i)/|x_j − x_i|,  δ = r_i + r_j − |x_j − x_i|,
//   v = v_j − v_i − (r_i ω_i + r_j ω_j) × n,  v_n = v·n,  v_t = v − v_n n,
//   a = √(R* δ),  F_n = 4/3 E* a δ − γ_n √(2 E* a m*) v_n          (Hertz and its dashpot),
//   ξ' = ξ + v_t dt,  F_t = −8 G* a ξ',  |F_t| ≤ μ F_n (ξ' follows the cap)  (the tangential
// spring), F = F_n n + F_t added to j and taken from i, r n × F_t taken from both torques. One
// material (the bed's), no rolling, no walls, no neighbour list, no history carried with the
// contact plane. Every pass is the same step from the frozen state: ξ is what the engine's
// tangential force at the freeze makes it and ξ' is written beside it, so the share of sliding
// contacts (the capped branch) is the engine's, however many passes are timed.

#include "graincal/engine/simulation.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace graincal::bench {

template <int D>
class ReferenceKernel {
  public:
    static constexpr int spin = D == 2 ? 1 : 3;  ///< components of an angular velocity

    /// Freezes the touching particle pairs of `sim`, their tangential histories and its
    /// particles' state; the law's constants are those of particle 0's material with itself.
    explicit ReferenceKernel(Simulation<D>& sim) : dt_(sim.timeStep()) {
        const Particles<D>& p = sim.particles();
        for (std::size_t i = 0; i < p.size(); ++i) {
            Body body{};
            for (int a = 0; a < D; ++a) {
                body.x[a] = p.position[i][a];
                body.v[a] = p.velocity[i][a];
            }
            if constexpr (D == 2) {
                body.w[0] = p.angularVelocity[i];
            } else {
                for (int a = 0; a < 3; ++a)
                    body.w[a] = p.angularVelocity[i][a];
            }
            body.r = p.radius[i];
            bodies_.push_back(body);
        }
        force_.assign(p.size(), {});
        torque_.assign(p.size(), {});
        const Material& m = sim.material(p.size() ? p.material[0] : 0);
        const double nu = m.poissonRatio;
        effectiveYoung_ = m.youngModulus / (2.0 * (1.0 - nu * nu));
        effectiveShear_ = m.youngModulus / (4.0 * (2.0 - nu) * (1.0 + nu));
        const double logE = std::log(m.restitutionNormal);
        normalDamping_ = 2.0 * std::sqrt(5.0 / 6.0) * -logE / std::sqrt(logE * logE + M_PI * M_PI);
        friction_ = std::tan(m.frictionAngle);
        for (const auto& c : sim.pairContacts()) {
            if (!c.touching()) continue;
            // ξ from the engine's tangential force at the freeze, F_t = −k_t ξ, whatever form
            // the profile's model keeps its history in.
            Pair pair{c.first, c.second, c.effectiveRadius, c.effectiveMass, {}, {}};
            const typename Space<D>::Vec n =
                (p.position[c.second] - p.position[c.first]).normalized();
            const typename Space<D>::Vec tangential = c.force - c.force.dot(n) * n;
            const double kt = 8.0 * effectiveShear_ * std::sqrt(c.effectiveRadius * c.overlap);
            for (int a = 0; a < D; ++a)
                pair.shear[a] = -tangential[a] / kt;
            pairs_.push_back(pair);
        }
    }

    std::size_t contacts() const { return pairs_.size(); }

    /// One pass over every frozen contact: the forces and torques summed from zero, each
    /// spring's new history written beside the frozen one.
    void pass() {
        for (auto& f : force_)
            f = {};
        for (auto& t : torque_)
            t = {};
        for (Pair& c : pairs_) {
            const Body& bi = bodies_[c.i];
            const Body& bj = bodies_[c.j];
            double n[D];
            double distance2 = 0.0;
            for (int a = 0; a < D; ++a) {
                n[a] = bj.x[a] - bi.x[a];
                distance2 += n[a] * n[a];
            }
            const double distance = std::sqrt(distance2);
            const double overlap = bi.r + bj.r - distance;
            for (int a = 0; a < D; ++a)
                n[a] /= distance;

            double v[D];
            if constexpr (D == 2) {
                const double s = bi.r * bi.w[0] + bj.r * bj.w[0];
                v[0] = bj.v[0] - bi.v[0] + s * n[1];
                v[1] = bj.v[1] - bi.v[1] - s * n[0];
            } else {
                double s[3];
                for (int a = 0; a < 3; ++a)
                    s[a] = bi.r * bi.w[a] + bj.r * bj.w[a];
                v[0] = bj.v[0] - bi.v[0] - (s[1] * n[2] - s[2] * n[1]);
                v[1] = bj.v[1] - bi.v[1] - (s[2] * n[0] - s[0] * n[2]);
                v[2] = bj.v[2] - bi.v[2] - (s[0] * n[1] - s[1] * n[0]);
            }
            double vn = 0.0;
            for (int a = 0; a < D; ++a)
                vn += v[a] * n[a];

            const double contactRadius = std::sqrt(c.effectiveRadius * overlap);
            const double kn = 2.0 * effectiveYoung_ * contactRadius;
            const double kt = 8.0 * effectiveShear_ * contactRadius;
            const double fn =
                (2.0 / 3.0) * kn * overlap - normalDamping_ * std::sqrt(kn * c.effectiveMass) * vn;

            double ft[D];
            double ft2 = 0.0;
            for (int a = 0; a < D; ++a) {
                c.next[a] = c.shear[a] + (v[a] - vn * n[a]) * dt_;
                ft[a] = -kt * c.next[a];
                ft2 += ft[a] * ft[a];
            }
            const double limit = friction_ * fn;
            if (ft2 > limit * limit) {
                const double scale = limit / std::sqrt(ft2);
                for (int a = 0; a < D; ++a) {
                    ft[a] *= scale;
                    c.next[a] = -ft[a] / kt;
                }
            }

            for (int a = 0; a < D; ++a) {
                const double f = fn * n[a] + ft[a];
                force_[c.j][a] += f;
                force_[c.i][a] -= f;
            }
            if constexpr (D == 2) {
                const double arm = n[0] * ft[1] - n[1] * ft[0];
                torque_[c.i][0] -= bi.r * arm;
                torque_[c.j][0] -= bj.r * arm;
            } else {
                const double arm[3] = {n[1] * ft[2] - n[2] * ft[1], n[2] * ft[0] - n[0] * ft[2],
                                       n[0] * ft[1] - n[1] * ft[0]};
                for (int a = 0; a < 3; ++a) {
                    torque_[c.i][a] -= bi.r * arm[a];
                    torque_[c.j][a] -= bj.r * arm[a];
                }
            }
        }
        // The sums are the pass's result: keep the compiler from dropping the loop.
        asm volatile("" : : "r"(force_.data()), "r"(torque_.data()), "r"(pairs_.data()) : "memory");
    }

  private:
    struct Body {
        double x[D];
        double v[D];
        double w[spin];
        double r;
    };
    struct Pair {
        std::uint32_t i, j;
        double effectiveRadius, effectiveMass;
        double shear[D];  ///< ξ at the freeze
        double next[D];   ///< ξ' of the last pass
    };

    std::vector<Body> bodies_;
    std::vector<std::array<double, D>> force_;
    std::vector<std::array<double, spin>> torque_;
    std::vector<Pair> pairs_;
    double dt_;
    double effectiveYoung_ = 0.0, effectiveShear_ = 0.0, normalDamping_ = 0.0, friction_ = 0.0;
};

}  // namespace graincal::bench
