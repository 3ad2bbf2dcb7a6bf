#include "spikes.hpp"

#include <algorithm>
#include <cmath>

namespace graincal::interpretation::detail {

std::vector<std::size_t> findSpikes(std::span<const double> x, std::span<const double> y,
                                    const std::function<double(double)>& model) {
    std::vector<double> residual(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        residual[i] = std::abs(y[i] - model(x[i]));
    std::vector<double> sorted = residual;
    const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
    std::nth_element(sorted.begin(), middle, sorted.end());
    const double robustSigma = 1.4826 * *middle;
    std::vector<std::size_t> spikes;
    if (!(robustSigma > 0.0)) return spikes;
    for (std::size_t i = 0; i < residual.size(); ++i) {
        if (residual[i] > kSpikeThreshold * robustSigma) spikes.push_back(i);
    }
    return spikes;
}

std::vector<double> without(std::span<const double> values,
                            const std::vector<std::size_t>& excluded) {
    std::vector<double> kept;
    std::size_t next = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (next < excluded.size() && excluded[next] == i) {
            ++next;
            continue;
        }
        kept.push_back(values[i]);
    }
    return kept;
}

}  // namespace graincal::interpretation::detail
