#pragma once
// Single-point spikes in a DEM record — a particle shooting off a wall when a strongly loaded
// contact lets go (SPEC §3, φμ ≥ 60°) — carry a least-squares fit away from the curve, and a
// spike several times the peak makes every model look equally bad, so the parsimony rule then
// picks the wrong one. The curve fits therefore make one rejection pass: points whose residual
// from the richer fitted model exceeds kSpikeThreshold robust standard deviations
// (1.4826 × the median absolute residual) are left out and the fit is repeated. Gaussian noise
// exceeds 6 σ with probability 2·10⁻⁹, so clean records are never touched.

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace graincal::interpretation::detail {

inline constexpr double kSpikeThreshold = 6.0;

/// Indices (into x, y) of the points far off `model`; empty when the residuals have no spread.
std::vector<std::size_t> findSpikes(std::span<const double> x, std::span<const double> y,
                                    const std::function<double(double)>& model);

/// `values` without the entries at `excluded` (sorted ascending).
std::vector<double> without(std::span<const double> values,
                            const std::vector<std::size_t>& excluded);

}  // namespace graincal::interpretation::detail
