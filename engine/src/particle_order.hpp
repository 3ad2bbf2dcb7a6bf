#pragma once
// Where each particle sits in the engine's arrays. At every Verlet rebuild the arrays are
// re-ordered cell by cell (verlet_list.cpp), so that the grains one contact reads sit near each
// other in memory, whatever order the packing placed them in. Outside the engine a particle
// keeps the id it was added with: what a caller sees (particles(), the contact lists, the
// diagnostics' sums) is in the order of those ids, as if nothing had moved.
//
// A slot is a place in the engine's arrays, an id a particle's name; the contact lists hold
// slots, oriented as the ids are (first has the smaller id), so that each pair is computed with
// the same signs as in id order and its history means the same after any re-ordering.

#include "graincal/engine/contact_state.hpp"
#include "graincal/engine/particles.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace graincal::detail {

/// Calls f(a's, b's) on each pair of per-particle arrays, so that a re-ordering or a copy in
/// another order leaves none behind (a new array of Particles is added here too).
template <int D, class Other, class F>
void forEachArray(Particles<D>& a, Other& b, F&& f) {
    f(a.position, b.position), f(a.velocity, b.velocity);
    f(a.angularVelocity, b.angularVelocity), f(a.force, b.force), f(a.torque, b.torque);
    f(a.radius, b.radius), f(a.mass, b.mass), f(a.inverseMass, b.inverseMass);
    f(a.inverseInertia, b.inverseInertia), f(a.material, b.material), f(a.blocked, b.blocked);
}

template <int D>
class ParticleOrder {
  public:
    std::uint32_t slotOf(std::size_t id) const { return slot_[id]; }
    std::uint32_t idAt(std::size_t slot) const { return id_[slot]; }

    /// A new particle, at the end of the arrays.
    void append() {
        const auto n = std::uint32_t(id_.size());
        id_.push_back(n);
        slot_.push_back(n);
    }

    /// Moves the particle in slot from[k] to slot k, in `p` and in the maps; `scratch` is the
    /// caller's, kept to reuse its memory.
    void permute(Particles<D>& p, const std::vector<std::uint32_t>& from, Particles<D>& scratch) {
        auto gather = [&](auto& out, const auto& in) {
            out.resize(in.size());
            for (std::size_t k = 0; k < from.size(); ++k)
                out[k] = in[from[k]];
        };
        forEachArray<D>(scratch, std::as_const(p), gather);
        std::swap(p, scratch);
        gather(idScratch_, id_);
        id_.swap(idScratch_);
        for (std::size_t k = 0; k < id_.size(); ++k)
            slot_[id_[k]] = std::uint32_t(k);
    }

    /// `p` in id order.
    void inIdOrder(const Particles<D>& p, Particles<D>& out) const {
        forEachArray<D>(out, p, [&](auto& to, const auto& from) {
            to.resize(from.size());
            for (std::size_t id = 0; id < slot_.size(); ++id)
                to[id] = from[slot_[id]];
        });
    }

    /// Particle pairs with ids for slots, sorted by (first, second): the list a rebuild in id
    /// order makes.
    void pairsInIdOrder(const std::vector<ContactState<D>>& pairs,
                        std::vector<ContactState<D>>& out) {
        named_.assign(pairs.begin(), pairs.end());
        for (auto& c : named_) {
            c.first = id_[c.first];
            c.second = id_[c.second];
        }
        sortBy(named_, out, id_.size(), [](const ContactState<D>& c) { return c.second; });
        sortBy(out, named_, id_.size(), [](const ContactState<D>& c) { return c.first; });
        out.swap(named_);
    }

    /// Particle–wall pairs with ids for slots, sorted by (wall, particle).
    void wallPairsInIdOrder(const std::vector<ContactState<D>>& pairs, std::size_t walls,
                            std::vector<ContactState<D>>& out) {
        named_.assign(pairs.begin(), pairs.end());
        for (auto& c : named_)
            c.first = id_[c.first];
        sortBy(named_, out, id_.size(), [](const ContactState<D>& c) { return c.first; });
        sortBy(out, named_, walls, [](const ContactState<D>& c) { return c.second; });
        out.swap(named_);
    }

  private:
    /// A stable counting sort of `in` into `out` by key(entry) in [0, range).
    template <class Key>
    void sortBy(const std::vector<ContactState<D>>& in, std::vector<ContactState<D>>& out,
                std::size_t range, Key key) {
        start_.assign(range + 1, 0);
        for (const auto& c : in)
            ++start_[key(c) + 1];
        for (std::size_t k = 0; k < range; ++k)
            start_[k + 1] += start_[k];
        out.resize(in.size());
        for (const auto& c : in)
            out[start_[key(c)]++] = c;
    }

    std::vector<std::uint32_t> id_;    ///< id of the particle in each slot
    std::vector<std::uint32_t> slot_;  ///< slot of each id
    std::vector<std::uint32_t> idScratch_, start_;
    std::vector<ContactState<D>> named_;
};

}  // namespace graincal::detail
