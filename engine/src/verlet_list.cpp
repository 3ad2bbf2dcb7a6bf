#include "verlet_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace graincal::detail {

template <int D>
void VerletList<D>::rebuild(Particles<D>& particles, ParticleOrder<D>& order,
                            const std::vector<Wall<D>>& walls, double skin,
                            std::vector<ContactState<D>>& pairs,
                            std::vector<ContactState<D>>& wallPairs) {
    sortIntoCells(particles, skin);
    reorder(particles, order, pairs, wallPairs);

    buildPairs(particles, order, skin);
    carryHistory(pairs, particles.size());
    pairs.swap(fresh_);

    buildWallPairs(particles, walls, skin);
    carryHistory(wallPairs, particles.size());
    wallPairs.swap(fresh_);

    reference_ = particles.position;
    wallReference_.resize(walls.size());
    for (std::size_t w = 0; w < walls.size(); ++w)
        wallReference_[w] = walls[w].position;
    valid_ = true;
    ++rebuilds_;
}

template <int D>
void VerletList<D>::sortIntoCells(const Particles<D>& particles, double skin) {
    const std::size_t n = particles.size();
    sorted_.resize(n);
    if (n == 0) {
        count_.fill(1);
        cellStart_.assign(2, 0);
        return;
    }
    Vec lo = particles.position[0], hi = particles.position[0];
    double maxRadius = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        lo = lo.cwiseMin(particles.position[i]);
        hi = hi.cwiseMax(particles.position[i]);
        maxRadius = std::max(maxRadius, particles.radius[i]);
    }
    // The cells are numbered along the longest extent last, so that a run of slots (a thread's
    // part, gather.hpp) is a slab across the longest extent, and the cut between two parts
    // crosses the bed where it is narrowest: the bench's flat 3D bed (30 x 30 x 8 mm) cut across
    // its height shares a third of its grains, cut across its width 9 %. The other axes keep their
    // order, and a tie the last axis (a sample at least as tall as it is wide is numbered as it
    // always was: the order of the list, so of each grain's sums, is unchanged there). The longest
    // axis moves only to one a tenth longer, so that a square bed is not re-ordered from one axis
    // to the other at every rebuild.
    int longest = D - 1;
    for (int a = D - 2; a >= 0; --a)
        if (hi[a] - lo[a] > hi[longest] - lo[longest]) longest = a;
    if (hi[longest] - lo[longest] > 1.1 * (hi[longest_] - lo[longest_])) longest_ = longest;
    for (int a = 0, k = 0; a < D; ++a)
        if (a != longest_) axis_[k++] = a;
    axis_[D - 1] = longest_;
    // A cell as wide as the farthest reach of any pair: neighbours are in adjacent cells. In a
    // sparse gas the grid would be huge, so cells grow until there are at most ~2 per particle.
    double cell = 2.0 * maxRadius + skin;
    for (;;) {
        std::size_t total = 1;
        for (int k = 0; k < D; ++k) {
            const int a = axis_[k];
            count_[k] = std::size_t((hi[a] - lo[a]) / cell) + 1;
            total *= count_[k];
        }
        if (total <= 2 * n + 8) break;
        cell *= 1.5;
    }
    std::size_t totalCells = 1;
    for (int a = 0; a < D; ++a)
        totalCells *= count_[a];

    cellOf_.resize(n);
    cellStart_.assign(totalCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t index = 0;
        for (int k = D - 1; k >= 0; --k) {
            const int a = axis_[k];
            const auto c =
                std::min(count_[k] - 1, std::size_t((particles.position[i][a] - lo[a]) / cell));
            index = index * count_[k] + c;
        }
        cellOf_[i] = std::uint32_t(index);
        ++cellStart_[index + 1];
    }
    for (std::size_t c = 0; c < totalCells; ++c)
        cellStart_[c + 1] += cellStart_[c];
    std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        sorted_[fill[cellOf_[i]]++] = std::uint32_t(i);
}

template <int D>
void VerletList<D>::reorder(Particles<D>& particles, ParticleOrder<D>& order,
                            std::vector<ContactState<D>>& pairs,
                            std::vector<ContactState<D>>& wallPairs) {
    newSlot_.resize(sorted_.size());
    for (std::size_t k = 0; k < sorted_.size(); ++k)
        newSlot_[sorted_[k]] = std::uint32_t(k);
    order.permute(particles, sorted_, scratch_);
    for (auto& c : pairs) {
        c.first = newSlot_[c.first];
        c.second = newSlot_[c.second];
    }
    for (auto& c : wallPairs)
        c.first = newSlot_[c.first];
}

template <int D>
void VerletList<D>::buildPairs(const Particles<D>& particles, const ParticleOrder<D>& order,
                               double skin) {
    fresh_.clear();
    if (particles.size() < 2) return;
    std::array<std::size_t, D> stride{};
    stride[0] = 1;
    for (int a = 1; a < D; ++a)
        stride[a] = stride[a - 1] * count_[a - 1];
    // The half of the stencil ahead of a cell: the offsets whose last non-zero component is +1
    // (4 in plane strain, 13 in 3D); the cell itself is searched from the next slot on.
    constexpr int shells = D == 2 ? 9 : 27;
    std::array<std::array<int, D>, shells / 2> ahead{};
    {
        int found = 0;
        for (int s = shells / 2 + 1; s < shells; ++s) {
            int code = s;
            for (int a = 0; a < D; ++a) {
                ahead[found][a] = code % 3 - 1;
                code /= 3;
            }
            ++found;
        }
    }
    const std::size_t totalCells = cellStart_.size() - 1;
    std::array<std::uint32_t, shells / 2> rangeStart{}, rangeEnd{};
    for (std::size_t home = 0; home < totalCells; ++home) {
        const auto begin = cellStart_[home], end = cellStart_[home + 1];
        if (begin == end) continue;
        std::array<std::size_t, D> at{};
        std::size_t rest = home;
        for (int a = 0; a < D; ++a) {
            at[a] = rest % count_[a];
            rest /= count_[a];
        }
        int ranges = 0;
        for (const auto& offset : ahead) {
            std::size_t index = 0;
            bool inside = true;
            for (int a = 0; a < D; ++a) {
                const auto c = std::ptrdiff_t(at[a]) + offset[a];
                inside = inside && c >= 0 && c < std::ptrdiff_t(count_[a]);
                index += std::size_t(c) * stride[a];
            }
            if (!inside || cellStart_[index] == cellStart_[index + 1]) continue;
            rangeStart[ranges] = cellStart_[index];
            rangeEnd[ranges] = cellStart_[index + 1];
            ++ranges;
        }
        for (std::uint32_t i = begin; i < end; ++i) {
            const Vec& xi = particles.position[i];
            const double ri = particles.radius[i];
            auto consider = [&](std::uint32_t j) {
                const double reach = ri + particles.radius[j] + skin;
                if ((particles.position[j] - xi).squaredNorm() >= reach * reach) return;
                // Oriented as the ids are: first is the particle added first.
                const bool inIdOrder = order.idAt(i) < order.idAt(j);
                ContactState<D> entry;
                entry.first = inIdOrder ? i : j;
                entry.second = inIdOrder ? j : i;
                const double r1 = particles.radius[entry.first],
                             r2 = particles.radius[entry.second];
                const double m1 = particles.mass[entry.first], m2 = particles.mass[entry.second];
                entry.effectiveRadius = r1 * r2 / (r1 + r2);
                entry.effectiveMass = m1 * m2 / (m1 + m2);
                fresh_.push_back(entry);
            };
            for (std::uint32_t j = i + 1; j < end; ++j)
                consider(j);
            for (int r = 0; r < ranges; ++r)
                for (std::uint32_t j = rangeStart[r]; j < rangeEnd[r]; ++j)
                    consider(j);
        }
    }
}

template <int D>
void VerletList<D>::carryHistory(const std::vector<ContactState<D>>& old, std::size_t particles) {
    // The old entries by their first slot (a grain has a handful): each new entry inherits from
    // the old one of the same pair, if any. Both lists are oriented by id, so a pair's first
    // grain is the same in both.
    oldStart_.assign(particles + 1, 0);
    for (const auto& c : old)
        ++oldStart_[c.first + 1];
    for (std::size_t i = 0; i < particles; ++i)
        oldStart_[i + 1] += oldStart_[i];
    oldByFirst_.resize(old.size());
    for (std::size_t k = 0; k < old.size(); ++k)
        oldByFirst_[oldStart_[old[k].first]++] = std::uint32_t(k);
    // After the fill, oldStart_[i] is where i's entries end (and those of i + 1 start).
    for (auto& entry : fresh_) {
        const auto from = entry.first == 0 ? 0 : oldStart_[entry.first - 1];
        for (auto k = from; k < oldStart_[entry.first]; ++k) {
            const auto& o = old[oldByFirst_[k]];
            if (o.second == entry.second) {
                entry.inherit(o);
                break;
            }
        }
    }
}

template <int D>
void VerletList<D>::buildWallPairs(const Particles<D>& particles, const std::vector<Wall<D>>& walls,
                                   double skin) {
    fresh_.clear();
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const Wall<D>& wall = walls[w];
        for (std::size_t i = 0; i < particles.size(); ++i) {
            const double gap = wall.inward() * (particles.position[i][wall.axis] - wall.position) -
                               particles.radius[i];
            if (gap < skin) {
                ContactState<D> entry;
                entry.first = std::uint32_t(i);
                entry.second = std::uint32_t(w);
                entry.effectiveRadius = particles.radius[i];
                entry.effectiveMass = particles.mass[i];
                fresh_.push_back(entry);
            }
        }
    }
}

template <int D>
bool VerletList<D>::stale(double maxParticleDisplacement2, double skin,
                          const std::vector<Wall<D>>& walls) const {
    if (!valid_ || walls.size() != wallReference_.size()) return true;
    const double half = 0.5 * skin;
    if (maxParticleDisplacement2 > half * half) return true;
    for (std::size_t w = 0; w < walls.size(); ++w)
        if (std::abs(walls[w].position - wallReference_[w]) > half) return true;
    return false;
}

template class VerletList<2>;
template class VerletList<3>;

}  // namespace graincal::detail
