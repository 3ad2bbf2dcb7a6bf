#pragma once
// The gather half of "compute, then gather" (contact_loop.hpp): each grain's force, torque and
// stiffness summed from the shares of its contacts.
//
// A single loop over the pair list, then the wall list, adds a contact's share to a grain when it
// meets the contact; so each grain's sum runs over its pair contacts in list order, then its wall
// contacts in list order. The incidence lists below hold exactly that order for every grain
// (they are made by walking the lists once), so the gather repeats the loop's additions one for
// one, whatever the lists' order and however the grains are split over threads.

#include "contact_loop.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace graincal::detail {

/// Which contacts touch each grain, in list order: rebuilt with the Verlet list.
struct Incidence {
    /// 2 k + side for entry k of the pair list (side 0: the grain is `first`, 1: `second`), the
    /// entries of grain i at [pairStart[i], pairStart[i + 1]).
    std::vector<std::uint32_t> pairStart, pair;
    /// The inverse of `pair`: where 2 k + side stands in it, so that a contact writes what it
    /// adds to each grain into that grain's run of shares (GrainShare).
    std::vector<std::uint32_t> slot;
    /// Entry indices of the wall list, grain i's at [wallStart[i], wallStart[i + 1]).
    std::vector<std::uint32_t> wallStart, wall;

    template <int D>
    void rebuild(std::size_t particles, const std::vector<ContactState<D>>& pairs,
                 const std::vector<ContactState<D>>& wallPairs) {
        if (pairs.size() >= (std::size_t(1) << 31) || wallPairs.size() >= (std::size_t(1) << 32))
            throw std::length_error("more Verlet entries than the gather can index");
        pairStart.assign(particles + 1, 0);
        for (const auto& c : pairs) {
            ++pairStart[c.first + 1];
            ++pairStart[c.second + 1];
        }
        for (std::size_t i = 0; i < particles; ++i)
            pairStart[i + 1] += pairStart[i];
        pair.resize(2 * pairs.size());
        slot.resize(2 * pairs.size());
        fill_.assign(pairStart.begin(), pairStart.end() - 1);
        for (std::size_t k = 0; k < pairs.size(); ++k) {
            slot[2 * k] = fill_[pairs[k].first]++;
            slot[2 * k + 1] = fill_[pairs[k].second]++;
            pair[slot[2 * k]] = std::uint32_t(2 * k);
            pair[slot[2 * k + 1]] = std::uint32_t(2 * k + 1);
        }

        wallStart.assign(particles + 1, 0);
        for (const auto& c : wallPairs)
            ++wallStart[c.first + 1];
        for (std::size_t i = 0; i < particles; ++i)
            wallStart[i + 1] += wallStart[i];
        wall.resize(wallPairs.size());
        fill_.assign(wallStart.begin(), wallStart.end() - 1);
        for (std::size_t k = 0; k < wallPairs.size(); ++k)
            wall[fill_[wallPairs[k].first]++] = std::uint32_t(k);
    }

  private:
    std::vector<std::uint32_t> fill_;
};

/// How a step's passes are cut over `parts` threads, rebuilt with the Verlet list. In the
/// contact pass part c owns the grains [grainBegin[c], grainBegin[c + 1]) (the grains are in
/// cell order, so a part is a slab across the sample's longest extent, verlet_list.cpp): it clears
/// and adds onto them, computes the pair entries [pairBegin[c], pairBegin[c + 1]) (those whose
/// lower slot is its own: the list is made cell by cell, in slot order, so they are one run of it)
/// and the wall entries of its grains (wallRanges[c], in list order). A grain is `shared` when one
/// of its pair entries joins it to a grain of another part: its contacts are computed by two parts,
/// so they write shares, which the integrate pass gathers in list order. Every other grain's
/// contacts are all in its own part's run, in list order: they add onto it as the one-thread loop
/// does. The integrate pass has cuts of its own, integrateBegin (it reads what the contact pass
/// left and writes only its own grains), a few grains off the contact pass's.
///
/// Each set of cuts is moved, every few steps, towards where the parts would take equal time
/// (rebalance, from the time each part took): the same number of entries costs more in one part
/// than in another (more of them touch, the walls' entries, what crosses between cores). Which
/// part computes what changes no result.
struct Split {
    int parts = 0;
    std::vector<std::uint32_t> grainBegin, integrateBegin;
    std::vector<std::size_t> pairBegin;
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> wallRanges;
    std::vector<std::uint8_t> shared;
    /// The integrate pass's share of the walls' sums: part c gathers walls
    /// [wallBegin[c], wallBegin[c + 1]), wall w from the entries [wallEntry[w], wallEntry[w + 1])
    /// (the wall list is made wall by wall), cut where the entries before are a c-th of them.
    std::vector<std::uint32_t> wallBegin, wallEntry;

    template <int D>
    void rebuild(int partCount, std::size_t particles, std::size_t walls,
                 const std::vector<ContactState<D>>& pairs,
                 const std::vector<ContactState<D>>& wallPairs) {
        // The parts' measured densities carry over a rebuild (the re-ordering moves a grain by
        // a few slots at most): where the last cuts ran equal, the new ones do.
        if (partCount != parts || contact_.weight.size() != particles) {
            contact_ = Cuts{};
            integrate_ = Cuts{};
        }
        parts = partCount;
        // In the contact pass a grain weighs its pair entries and an eighth of one more, so that
        // a run of grains without entries is cut too.
        contact_.weight.assign(particles, 1);
        std::uint32_t previous = 0;
        for (const auto& c : pairs) {
            const std::uint32_t lower = std::min(c.first, c.second);
            if (lower < previous)
                throw std::logic_error(
                    "Split: the pair list is not in the order of its lower slot");
            previous = lower;
            contact_.weight[lower] += 8;
        }
        contact_.cut(parts, grainBegin, 1.0);
        assign(particles, pairs, wallPairs);
        integrate_.cut(parts, integrateBegin, 1.0);
        cutWalls(walls, wallPairs);
    }

    /// Moves both sets of cuts half way (against oscillation) towards where the parts would
    /// have taken equal time, from each part's measured seconds in each pass over the same steps.
    template <int D>
    void rebalance(const std::vector<double>& contactSeconds,
                   const std::vector<double>& integrateSeconds,
                   const std::vector<ContactState<D>>& pairs,
                   const std::vector<ContactState<D>>& wallPairs) {
        contact_.measure(grainBegin, contactSeconds);
        integrate_.measure(integrateBegin, integrateSeconds);
        contact_.cut(parts, grainBegin, 0.5);
        assign(grainBegin.back(), pairs, wallPairs);
        integrate_.cut(parts, integrateBegin, 0.5);
    }

  private:
    template <int D>
    void cutWalls(std::size_t walls, const std::vector<ContactState<D>>& wallPairs) {
        wallEntry.assign(walls + 1, std::uint32_t(wallPairs.size()));
        for (std::size_t k = wallPairs.size(); k-- > 0;) {
            if (k > 0 && wallPairs[k - 1].second > wallPairs[k].second)
                throw std::logic_error("Split: the wall list is not in the order of its walls");
            wallEntry[wallPairs[k].second] = std::uint32_t(k);
        }
        for (std::size_t w = walls; w-- > 0;)  // a wall without entries: where the next begins
            wallEntry[w] = std::min(wallEntry[w], wallEntry[w + 1]);
        wallBegin.assign(std::size_t(parts) + 1, std::uint32_t(walls));
        wallBegin[0] = 0;
        for (int c = 1; c < parts; ++c) {
            const std::uint64_t goal = wallPairs.size() * std::uint64_t(c) / std::uint64_t(parts);
            std::uint32_t w = wallBegin[c - 1];
            while (w < walls && wallEntry[w] < goal)
                ++w;
            wallBegin[c] = w;
        }
    }

    /// A grain's weight in a pass, and the seconds per unit of weight each part took.
    struct Cuts {
        std::vector<std::uint32_t> weight;
        std::vector<double> density;

        /// Each part's density from its seconds (a part with none measured: the mean).
        void measure(const std::vector<std::uint32_t>& begin, const std::vector<double>& seconds) {
            const std::size_t parts = begin.size() - 1;
            density.assign(parts, 0.0);
            double mean = 0.0;
            int known = 0;
            for (std::size_t c = 0; c < parts; ++c) {
                std::uint64_t w = 0;
                for (std::uint32_t i = begin[c]; i < begin[c + 1]; ++i)
                    w += weight[i];
                if (w > 0 && seconds[c] > 0) {
                    density[c] = seconds[c] / double(w);
                    mean += density[c];
                    ++known;
                }
            }
            for (double& d : density)
                d = known == 0 ? 1.0 : d > 0 ? d : mean / known;
        }

        /// Moves `begin` `step` of the way to where the cumulative weight times the density of
        /// the part each grain is in now is split evenly (all of the way when there are no cuts
        /// yet).
        void cut(int parts, std::vector<std::uint32_t>& begin, double step) {
            const std::size_t n = weight.size();
            const bool had = begin.size() == std::size_t(parts) + 1 && begin.back() == n &&
                             density.size() == std::size_t(parts);
            if (!had) {
                begin.assign(std::size_t(parts) + 1, std::uint32_t(n));
                begin[0] = 0;
                density.assign(std::size_t(parts), 1.0);
                step = 1.0;
            }
            sum_.assign(n + 1, 0.0);
            std::size_t part = 0;
            for (std::size_t i = 0; i < n; ++i) {
                while (part + 1 < std::size_t(parts) && i >= begin[part + 1])
                    ++part;
                sum_[i + 1] = sum_[i] + double(weight[i]) * density[part];
            }
            const double total = sum_[n];
            std::vector<std::uint32_t> next(std::size_t(parts) + 1, std::uint32_t(n));
            next[0] = 0;
            for (int c = 1; c < parts; ++c) {
                const double goal = total * double(c) / double(parts);
                auto target =
                    double(std::lower_bound(sum_.begin(), sum_.end(), goal) - sum_.begin());
                if (had) target = begin[c] + step * (target - double(begin[c]));
                next[c] =
                    std::max(next[c - 1], std::min(std::uint32_t(n), std::uint32_t(target + 0.5)));
            }
            begin = next;
        }

      private:
        std::vector<double> sum_;
    };

    template <int D>
    void assign(std::size_t particles, const std::vector<ContactState<D>>& pairs,
                const std::vector<ContactState<D>>& wallPairs) {
        owner_.resize(particles);
        for (int c = 0; c < parts; ++c)
            for (std::uint32_t i = grainBegin[c]; i < grainBegin[c + 1]; ++i)
                owner_[i] = std::uint16_t(c);
        pairBegin.assign(std::size_t(parts) + 1, pairs.size());
        shared.assign(particles, 0);
        int part = 0;
        pairBegin[0] = 0;
        for (std::size_t k = 0; k < pairs.size(); ++k) {
            const std::uint32_t i = pairs[k].first, j = pairs[k].second;
            const int lower = owner_[std::min(i, j)];
            while (part < lower)
                pairBegin[++part] = k;
            if (owner_[i] != owner_[j]) shared[i] = shared[j] = 1;
        }
        while (part < parts - 1)
            pairBegin[++part] = pairs.size();
        wallRanges.assign(std::size_t(parts), {});
        for (std::size_t k = 0; k < wallPairs.size(); ++k) {
            auto& ranges = wallRanges[owner_[wallPairs[k].first]];
            if (!ranges.empty() && ranges.back().second == k)
                ++ranges.back().second;
            else
                ranges.emplace_back(std::uint32_t(k), std::uint32_t(k + 1));
        }
        // In the integrate pass a grain weighs one, and a shared one three (its gather).
        integrate_.weight.resize(particles);
        for (std::size_t i = 0; i < particles; ++i)
            integrate_.weight[i] = 1 + 2 * std::uint32_t(shared[i]);
    }

    Cuts contact_, integrate_;
    std::vector<std::uint16_t> owner_;
};

/// Grain i's contact force and torque, as the single loop would have summed them.
template <int D, class Rolling>
[[gnu::always_inline]] inline void gatherForce(const Incidence& incidence,
                                               const GrainShare<D>* grainShares,
                                               const typename Space<D>::Ang* grainRolling,
                                               const WallShare<D>* wallShares, std::size_t i,
                                               typename Space<D>::Vec& forceOut,
                                               typename Space<D>::Ang& torqueOut) {
    constexpr bool rolling = !std::is_same_v<Rolling, NoRolling>;
    // Summed in locals, stored once: the outputs may alias the shares as far as the compiler
    // knows, and would be reloaded and stored at every addition.
    typename Space<D>::Vec force = Space<D>::zero();
    typename Space<D>::Ang torque = Space<D>::zeroAng();
    for (std::uint32_t e = incidence.pairStart[i]; e < incidence.pairStart[i + 1]; ++e) {
        const std::uint32_t side = incidence.pair[e] & 1u;
        const GrainShare<D>& s = grainShares[e];
        // Subtracting, not adding the negation: the loop's own operation, down to a NaN's sign.
        if (side)
            force += s.force;
        else
            force -= s.force;
        torque -= s.lever;
        if constexpr (rolling) {
            if (side)
                torque -= grainRolling[e];
            else
                torque += grainRolling[e];
        }
    }
    for (std::uint32_t e = incidence.wallStart[i]; e < incidence.wallStart[i + 1]; ++e) {
        const WallShare<D>& s = wallShares[incidence.wall[e]];
        force -= s.force;
        torque -= s.lever;
        if constexpr (rolling) torque += s.rolling;
    }
    forceOut = force;
    torqueOut = torque;
}

/// Grain i's stiffness sums for the time step estimate, as the single loop would have summed them.
template <int D>
inline void gatherStiffness(const Incidence& incidence, const StiffnessShare<D>* pairShares,
                            const StiffnessShare<D>* wallShares, std::size_t i,
                            StiffnessSums<D>& sums) {
    typename Space<D>::Vec translation = Space<D>::zero();
    typename Space<D>::Ang rotation = Space<D>::zeroAng();
    for (std::uint32_t e = incidence.pairStart[i]; e < incidence.pairStart[i + 1]; ++e) {
        const std::uint32_t code = incidence.pair[e];
        const StiffnessShare<D>& s = pairShares[code >> 1];
        translation += s.translation;
        rotation += s.rotation[code & 1u];
    }
    for (std::uint32_t e = incidence.wallStart[i]; e < incidence.wallStart[i + 1]; ++e) {
        const StiffnessShare<D>& s = wallShares[incidence.wall[e]];
        translation += s.translation;
        rotation += s.rotation[0];
    }
    sums.translation[i] = translation;
    sums.rotation[i] = rotation;
}

/// The measured force, normal force and stiffness of walls [split.wallBegin[part],
/// split.wallBegin[part + 1]), each summed over its entries in list order (the additions of a
/// loop over the whole list: a wall's entries are one run of it).
template <int D>
void gatherWalls(std::vector<Wall<D>>& walls, const Split& split, const WallShare<D>* shares,
                 int part) {
    for (std::uint32_t wi = split.wallBegin[part]; wi < split.wallBegin[part + 1]; ++wi) {
        Wall<D>& w = walls[wi];
        typename Space<D>::Vec force = Space<D>::zero();
        double normalForce = 0.0, stiffness = 0.0;
        for (std::uint32_t k = split.wallEntry[wi]; k < split.wallEntry[wi + 1]; ++k) {
            force += shares[k].force;
            normalForce += shares[k].normalForce;
            stiffness += shares[k].normalStiffness;
        }
        w.force = force;
        w.normalForce = normalForce;
        w.contactStiffness = stiffness;
    }
}

}  // namespace graincal::detail
