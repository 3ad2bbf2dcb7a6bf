#include "graincal/calibration/design.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "graincal/interpretation/argument_checks.hpp"

namespace graincal::calibration {

namespace {

/// SplitMix64 (Steele, Lea & Flood 2014): tiny, fast, and the same sequence everywhere.
class SplitMix64 {
  public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    /// Uniform in [0, n), without modulo bias.
    std::uint64_t below(std::uint64_t n) {
        const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
        std::uint64_t r = next();
        while (r >= limit)
            r = next();
        return r % n;
    }

  private:
    std::uint64_t state_;
};

void requireInRange(const char* name, std::span<const double> values, double low, double high,
                    bool lowOpen, bool highOpen) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double v = values[i];
        const bool below = lowOpen ? !(v > low) : !(v >= low);
        const bool above = highOpen ? !(v < high) : !(v <= high);
        if (!std::isfinite(v) || below || above) {
            throw std::invalid_argument(std::string(name) + "[" + std::to_string(i) +
                                        "] = " + interpretation::detail::formatNumber(v) +
                                        " is outside the parameter's physical range");
        }
    }
}

std::vector<double> orDefault(const std::vector<double>& values, double fallback) {
    return values.empty() ? std::vector<double>{fallback} : values;
}

}  // namespace

std::vector<ParticleParameters> gridDesign(const ParameterLists& lists) {
    requireInRange("frictionDeg", lists.frictionDeg, 0.0, 90.0, false, true);
    requireInRange("youngModulusPa", lists.youngModulusPa, 0.0, INFINITY, true, true);
    requireInRange("poissonRatio", lists.poissonRatio, -1.0, 0.5, true, true);
    requireInRange("rollingResistance", lists.rollingResistance, 0.0, INFINITY, false, true);
    const ParticleParameters defaults;
    const std::vector<double> friction = orDefault(lists.frictionDeg, defaults.frictionDeg);
    const std::vector<double> modulus = orDefault(lists.youngModulusPa, defaults.youngModulusPa);
    const std::vector<double> poisson = orDefault(lists.poissonRatio, defaults.poissonRatio);
    const std::vector<double> rolling =
        orDefault(lists.rollingResistance, defaults.rollingResistance);
    std::vector<ParticleParameters> design;
    design.reserve(friction.size() * modulus.size() * poisson.size() * rolling.size());
    for (double f : friction) {
        for (double e : modulus) {
            for (double nu : poisson) {
                for (double mu : rolling)
                    design.push_back({f, e, nu, mu});
            }
        }
    }
    return design;
}

std::vector<ParticleParameters> latinHypercube(int runs, const ParameterBounds& bounds,
                                               std::uint64_t seed) {
    if (runs < 1) throw std::invalid_argument("runs = " + std::to_string(runs) + " must be ≥ 1");
    // The calibration's bounds check, with a placeholder target.
    CalibrationRequest probe;
    probe.targets.peakFrictionDeg = 30.0;
    probe.bounds = bounds;
    validateCalibrationRequest(probe);

    // Stratified coordinates: φ_μ, ln E_p, ν_p, μ_r.
    const double low[4] = {bounds.frictionDeg[0], std::log(bounds.youngModulusPa[0]),
                           bounds.poissonRatio[0], bounds.rollingResistance[0]};
    const double high[4] = {bounds.frictionDeg[1], std::log(bounds.youngModulusPa[1]),
                            bounds.poissonRatio[1], bounds.rollingResistance[1]};
    SplitMix64 generator(seed);
    const auto n = static_cast<std::size_t>(runs);
    std::vector<std::vector<double>> columns(4, std::vector<double>(n));
    for (int d = 0; d < 4; ++d) {
        std::vector<std::size_t> strata(n);
        for (std::size_t i = 0; i < n; ++i)
            strata[i] = i;
        for (std::size_t i = n - 1; i > 0; --i)  // Fisher–Yates
            std::swap(strata[i], strata[generator.below(i + 1)]);
        for (std::size_t i = 0; i < n; ++i) {
            const double u = (static_cast<double>(strata[i]) + generator.uniform()) / runs;
            columns[d][i] = low[d] + u * (high[d] - low[d]);
        }
    }
    std::vector<ParticleParameters> design(n);
    for (std::size_t i = 0; i < n; ++i) {
        design[i].frictionDeg = columns[0][i];
        design[i].youngModulusPa = bounds.youngModulusPa[0] == bounds.youngModulusPa[1]
                                       ? bounds.youngModulusPa[0]
                                       : std::exp(columns[1][i]);
        design[i].poissonRatio = columns[2][i];
        design[i].rollingResistance = columns[3][i];
    }
    return design;
}

std::vector<MeasurementRequest> sweepRequests(std::span<const ParticleParameters> design,
                                              std::span<const double> confiningPa,
                                              std::span<const std::uint64_t> seeds) {
    interpretation::detail::requirePositive("confiningPa", confiningPa);
    std::vector<MeasurementRequest> requests;
    requests.reserve(design.size() * confiningPa.size() * seeds.size());
    for (const ParticleParameters& p : design) {
        for (double s : confiningPa) {
            for (std::uint64_t seed : seeds)
                requests.push_back({p, s, seed});
        }
    }
    return requests;
}

}  // namespace graincal::calibration
