#pragma once
// Contact detection: a cell list builds a Verlet list of every pair closer than r1 + r2 + skin,
// and of every particle closer than r + skin to a wall. It is rebuilt only when some particle or
// wall has moved more than half the skin since the last build — then no pair that is missing can
// have come into contact. Both lists come out sorted, so the history of the pairs that remain is
// carried over by one merge, never looked up.

#include "graincal/engine/contact_state.hpp"
#include "graincal/engine/particles.hpp"
#include "graincal/engine/walls.hpp"

#include <cstdint>
#include <vector>

namespace graincal::detail {

template <int D>
class VerletList {
  public:
    using Vec = typename Space<D>::Vec;

    void rebuild(const Particles<D>& particles, const std::vector<Wall<D>>& walls, double skin,
                 std::vector<ContactState<D>>& pairs, std::vector<ContactState<D>>& wallPairs);

    /// True when the lists may miss a contact: some particle or wall moved > skin / 2.
    bool stale(double maxParticleDisplacement2, double skin,
               const std::vector<Wall<D>>& walls) const;

    void invalidate() { valid_ = false; }
    bool valid() const { return valid_; }
    const std::vector<Vec>& referencePositions() const { return reference_; }
    std::int64_t rebuilds() const { return rebuilds_; }

  private:
    void buildPairs(const Particles<D>& particles, double skin);
    void buildWallPairs(const Particles<D>& particles, const std::vector<Wall<D>>& walls,
                        double skin);

    std::vector<Vec> reference_;
    std::vector<double> wallReference_;
    std::vector<std::uint32_t> cellOf_;
    std::vector<std::uint32_t> cellStart_;
    std::vector<std::uint32_t> sorted_;
    std::vector<std::uint32_t> neighbours_;
    std::vector<ContactState<D>> fresh_;
    bool valid_ = false;
    std::int64_t rebuilds_ = 0;
};

extern template class VerletList<2>;
extern template class VerletList<3>;

}  // namespace graincal::detail
