#include "verlet_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace graincal::detail {

namespace {

/// Copies the history of entries present in both sorted lists (by `key`) into `fresh`.
template <int D, class Key>
void carryHistory(const std::vector<ContactState<D>>& old, std::vector<ContactState<D>>& fresh,
                  Key key) {
    auto o = old.begin();
    for (auto& entry : fresh) {
        const auto k = key(entry);
        while (o != old.end() && key(*o) < k)
            ++o;
        if (o == old.end()) break;
        if (key(*o) == k) entry.inherit(*o);
    }
}

std::uint64_t pairKey(std::uint32_t major, std::uint32_t minor) {
    return (std::uint64_t(major) << 32) | minor;
}

}  // namespace

template <int D>
void VerletList<D>::rebuild(const Particles<D>& particles, const std::vector<Wall<D>>& walls,
                            double skin, std::vector<ContactState<D>>& pairs,
                            std::vector<ContactState<D>>& wallPairs) {
    buildPairs(particles, skin);
    carryHistory<D>(pairs, fresh_,
                    [](const ContactState<D>& c) { return pairKey(c.first, c.second); });
    pairs.swap(fresh_);

    buildWallPairs(particles, walls, skin);
    carryHistory<D>(wallPairs, fresh_,
                    [](const ContactState<D>& c) { return pairKey(c.second, c.first); });
    wallPairs.swap(fresh_);

    reference_ = particles.position;
    wallReference_.resize(walls.size());
    for (std::size_t w = 0; w < walls.size(); ++w)
        wallReference_[w] = walls[w].position;
    valid_ = true;
    ++rebuilds_;
}

template <int D>
void VerletList<D>::buildPairs(const Particles<D>& particles, double skin) {
    fresh_.clear();
    const std::size_t n = particles.size();
    if (n < 2) return;

    Vec lo = particles.position[0], hi = particles.position[0];
    double maxRadius = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        lo = lo.cwiseMin(particles.position[i]);
        hi = hi.cwiseMax(particles.position[i]);
        maxRadius = std::max(maxRadius, particles.radius[i]);
    }
    // A cell as wide as the farthest reach of any pair: neighbours are in adjacent cells. In a
    // sparse gas the grid would be huge, so cells grow until there are at most ~2 per particle.
    double cell = 2.0 * maxRadius + skin;
    std::array<std::size_t, D> count{};
    for (;;) {
        std::size_t total = 1;
        for (int a = 0; a < D; ++a) {
            count[a] = std::size_t((hi[a] - lo[a]) / cell) + 1;
            total *= count[a];
        }
        if (total <= 2 * n + 8) break;
        cell *= 1.5;
    }
    std::size_t totalCells = 1;
    for (int a = 0; a < D; ++a)
        totalCells *= count[a];

    cellOf_.resize(n);
    cellStart_.assign(totalCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t index = 0;
        for (int a = D - 1; a >= 0; --a) {
            const auto c =
                std::min(count[a] - 1, std::size_t((particles.position[i][a] - lo[a]) / cell));
            index = index * count[a] + c;
        }
        cellOf_[i] = std::uint32_t(index);
        ++cellStart_[index + 1];
    }
    for (std::size_t c = 0; c < totalCells; ++c)
        cellStart_[c + 1] += cellStart_[c];
    sorted_.resize(n);
    {
        std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            sorted_[fill[cellOf_[i]]++] = std::uint32_t(i);
    }

    std::array<std::size_t, D> stride{};
    stride[0] = 1;
    for (int a = 1; a < D; ++a)
        stride[a] = stride[a - 1] * count[a - 1];

    for (std::size_t i = 0; i < n; ++i) {
        std::array<std::size_t, D> home{};
        std::size_t rest = cellOf_[i];
        for (int a = 0; a < D; ++a) {
            home[a] = rest % count[a];
            rest /= count[a];
        }
        neighbours_.clear();
        const Vec& xi = particles.position[i];
        const double ri = particles.radius[i];
        constexpr int shells = D == 2 ? 9 : 27;
        for (int s = 0; s < shells; ++s) {
            std::size_t index = 0;
            bool inside = true;
            int code = s;
            for (int a = 0; a < D; ++a) {
                const int offset = code % 3 - 1;
                code /= 3;
                const auto c = std::ptrdiff_t(home[a]) + offset;
                if (c < 0 || c >= std::ptrdiff_t(count[a])) {
                    inside = false;
                    break;
                }
                index += std::size_t(c) * stride[a];
            }
            if (!inside) continue;
            for (auto k = cellStart_[index]; k < cellStart_[index + 1]; ++k) {
                const std::uint32_t j = sorted_[k];
                if (j <= i) continue;
                const double reach = ri + particles.radius[j] + skin;
                if ((particles.position[j] - xi).squaredNorm() < reach * reach)
                    neighbours_.push_back(j);
            }
        }
        std::sort(neighbours_.begin(), neighbours_.end());
        for (const auto j : neighbours_) {
            ContactState<D> entry;
            entry.first = std::uint32_t(i);
            entry.second = j;
            const double rj = particles.radius[j], mi = particles.mass[i], mj = particles.mass[j];
            entry.effectiveRadius = ri * rj / (ri + rj);
            entry.effectiveMass = mi * mj / (mi + mj);
            fresh_.push_back(entry);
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
