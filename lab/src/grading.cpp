#include "graincal/lab/grading.hpp"

#include "graincal/engine/material.hpp"

#include <algorithm>
#include <cmath>

namespace graincal::lab {

namespace {
/// Number per unit mass of grains between d1 and d2 whose mass passing grows linearly in log d:
/// ∫ d⁻³ dm with dm ∝ dlog d, i.e. (d1⁻³ − d2⁻³) / (3 ln(d2/d1)) per unit mass fraction.
double numberPerMassInInterval(double d1, double d2) {
    return (std::pow(d1, -3) - std::pow(d2, -3)) / (3.0 * std::log(d2 / d1));
}
}  // namespace

Grading Grading::study() {
    Grading g;
    g.diameters = {0.6e-3, 0.9e-3, 1.2e-3, 1.5e-3, 1.8e-3, 2.1e-3, 2.4e-3};
    g.passingFraction = {0.001, 0.073, 0.413, 0.768, 0.935, 0.985, 1.0};
    return g;
}

void Grading::validate() const {
    if (diameters.size() != passingFraction.size())
        throw InvalidParameter("grading.passing_percent",
                               "one value per diameter (" + std::to_string(diameters.size()) + ")",
                               double(passingFraction.size()));
    if (diameters.empty())
        throw InvalidParameter("grading.diameters_mm", "at least one diameter", 0.0);
    for (std::size_t k = 0; k < diameters.size(); ++k) {
        if (!(diameters[k] > 0) || !std::isfinite(diameters[k]))
            throw InvalidParameter("grading.diameters_mm", "(0, inf), strictly increasing",
                                   diameters[k] * 1e3);
        if (k > 0 && !(diameters[k] > diameters[k - 1]))
            throw InvalidParameter("grading.diameters_mm", "strictly increasing values",
                                   diameters[k] * 1e3);
        if (!(passingFraction[k] >= 0 && passingFraction[k] <= 1))
            throw InvalidParameter("grading.passing_percent", "[0, 100], non-decreasing",
                                   passingFraction[k] * 100);
        if (k > 0 && passingFraction[k] < passingFraction[k - 1])
            throw InvalidParameter("grading.passing_percent", "non-decreasing values",
                                   passingFraction[k] * 100);
    }
    if (std::abs(passingFraction.back() - 1.0) > 1e-9)
        throw InvalidParameter("grading.passing_percent", "a curve ending at 100 %",
                               passingFraction.back() * 100);
    if (kind == GradingKind::Discrete && passingFraction.front() <= 0 && diameters.size() == 1)
        throw InvalidParameter("grading.passing_percent", "(0, 100]", 0.0);
    if (diameters.front() * 40 < diameters.back())
        throw InvalidParameter("grading.diameters_mm", "a size ratio d_max / d_min of at most 40",
                               diameters.back() / diameters.front());
}

double Grading::meanDiameter() const {
    // Mean by number: Σ N_k d_k / Σ N_k over the sizes (discrete) or intervals (continuous).
    double number = 0, sum = 0;
    if (kind == GradingKind::Discrete) {
        for (std::size_t k = 0; k < diameters.size(); ++k) {
            const double mass = passingFraction[k] - (k ? passingFraction[k - 1] : 0.0);
            const double n = mass / std::pow(diameters[k], 3);
            number += n;
            sum += n * diameters[k];
        }
    } else {
        for (std::size_t k = 1; k < diameters.size(); ++k) {
            const double mass = passingFraction[k] - passingFraction[k - 1];
            const double d1 = diameters[k - 1], d2 = diameters[k];
            const double n = mass * numberPerMassInInterval(d1, d2);
            // ∫ d · d⁻³ dlog d / ∫ d⁻³ dlog d over the interval
            const double mean = (1.5 * (std::pow(d1, -2) - std::pow(d2, -2))) /
                                (std::pow(d1, -3) - std::pow(d2, -3));
            number += n;
            sum += n * mean;
        }
    }
    return sum / number;
}

GradingSampler::GradingSampler(const Grading& grading, std::uint64_t seed)
    : grading_(grading), random_(seed) {
    double total = 0;
    if (grading.kind == GradingKind::Discrete) {
        for (std::size_t k = 0; k < grading.diameters.size(); ++k) {
            const double mass =
                grading.passingFraction[k] - (k ? grading.passingFraction[k - 1] : 0.0);
            total += mass / std::pow(grading.diameters[k], 3);
            cumulativeNumber_.push_back(total);
        }
    } else {
        for (std::size_t k = 1; k < grading.diameters.size(); ++k) {
            const double mass = grading.passingFraction[k] - grading.passingFraction[k - 1];
            total += mass * numberPerMassInInterval(grading.diameters[k - 1], grading.diameters[k]);
            cumulativeNumber_.push_back(total);
        }
    }
    for (auto& c : cumulativeNumber_)
        c /= total;
}

double GradingSampler::uniform() {
    // 53 random bits: the same numbers on every platform (std::uniform_real_distribution is not).
    return double(random_() >> 11) * 0x1.0p-53;
}

double GradingSampler::next() {
    const double u = uniform();
    const std::size_t k = std::min<std::size_t>(
        std::upper_bound(cumulativeNumber_.begin(), cumulativeNumber_.end(), u) -
            cumulativeNumber_.begin(),
        cumulativeNumber_.size() - 1);
    if (grading_.kind == GradingKind::Discrete) return grading_.diameters[k];
    // Inverse of the number distribution in [d1, d2]: N(d) ∝ d1⁻³ − d⁻³.
    const double d1 = grading_.diameters[k], d2 = grading_.diameters[k + 1];
    const double v = uniform();
    const double inverseCube = std::pow(d1, -3) - v * (std::pow(d1, -3) - std::pow(d2, -3));
    return std::pow(inverseCube, -1.0 / 3.0);
}

}  // namespace graincal::lab
