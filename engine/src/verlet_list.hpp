#pragma once
// Contact detection: a cell list builds a Verlet list of every pair closer than r1 + r2 + skin,
// and of every particle closer than r + skin to a wall. It is rebuilt only when some particle or
// wall has moved more than half the skin since the last build — then no pair that is missing can
// have come into contact. A rebuild first re-orders the particles cell by cell
// (particle_order.hpp), so that a cell is a run of slots and the pairs of neighbouring cells are
// near in memory; each pair is then found once, from the cell of one of its grains and the half of
// the stencil ahead of it (5 cells in plane strain, 14 in 3D). The history of the pairs that remain
// is carried over by looking each one up among its first grain's old pairs.

#include "graincal/engine/contact_state.hpp"
#include "graincal/engine/particles.hpp"
#include "graincal/engine/walls.hpp"
#include "particle_order.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace graincal::detail {

template <int D>
class VerletList {
  public:
    using Vec = typename Space<D>::Vec;

    /// Re-orders `particles` (and `order`, and the slots in the old lists) cell by cell, then
    /// builds both lists anew with the history of the pairs they keep.
    void rebuild(Particles<D>& particles, ParticleOrder<D>& order,
                 const std::vector<Wall<D>>& walls, double skin,
                 std::vector<ContactState<D>>& pairs, std::vector<ContactState<D>>& wallPairs);

    /// True when the lists may miss a contact: some particle or wall moved > skin / 2.
    bool stale(double maxParticleDisplacement2, double skin,
               const std::vector<Wall<D>>& walls) const;

    void invalidate() { valid_ = false; }
    bool valid() const { return valid_; }
    const std::vector<Vec>& referencePositions() const { return reference_; }
    std::int64_t rebuilds() const { return rebuilds_; }

  private:
    void sortIntoCells(const Particles<D>& particles, double skin);
    void reorder(Particles<D>& particles, ParticleOrder<D>& order,
                 std::vector<ContactState<D>>& pairs, std::vector<ContactState<D>>& wallPairs);
    void buildPairs(const Particles<D>& particles, const ParticleOrder<D>& order, double skin);
    void buildWallPairs(const Particles<D>& particles, const std::vector<Wall<D>>& walls,
                        double skin);
    void carryHistory(const std::vector<ContactState<D>>& old, std::size_t particles);

    std::vector<Vec> reference_;
    std::vector<double> wallReference_;
    /// The cell grid's axes from the fastest-varying cell index to the slowest (the particles'
    /// longest extent), and the cells along each of them, in that order.
    std::array<int, D> axis_{};
    int longest_ = D - 1;
    std::array<std::size_t, D> count_{};
    std::vector<std::uint32_t> cellOf_;
    std::vector<std::uint32_t> cellStart_;  ///< after reorder(): cell c is slots [start c, c + 1)
    std::vector<std::uint32_t> sorted_;     ///< the slots, cell by cell
    std::vector<std::uint32_t> newSlot_;
    std::vector<std::uint32_t> oldStart_, oldByFirst_;
    Particles<D> scratch_;
    std::vector<ContactState<D>> fresh_;
    bool valid_ = false;
    std::int64_t rebuilds_ = 0;
};

extern template class VerletList<2>;
extern template class VerletList<3>;

}  // namespace graincal::detail
