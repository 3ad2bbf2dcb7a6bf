#pragma once
// The scatter between packings, which differs across the parameter space (it grows with φ_μ,
// and with fewer grains): a heteroscedastic noise model for the surrogate and for the verdicts.
//
// Replicates (the same parameters and stress on other packing seeds) form groups j with n_j
// values, a mean and a sum of squared deviations S_j on d_j = n_j − 1 degrees of freedom. The
// variance of one replicate at x is the kernel-weighted pool of the groups nearby,
//     V(x) = (ν₀ V₀ + Σ_j w_j(x) S_j) / (ν₀ + Σ_j w_j(x) d_j),   w_j = exp(−|z − z_j|²/(2ℓ²)),
// a local smoothing of the sample variances (stochastic kriging models V(x) by a regression of
// its own, Ankenman, Nelson & Staum 2010, §3.3; with a handful of groups a kernel pool is the
// sturdier version) with the conjugate scaled-inverse-χ² prior: ν₀ pseudo degrees of freedom at
// the typical scatter V₀. Without the prior (ν₀ = 0) it is the data's own estimate, with
// Σ_j w_j d_j effective degrees of freedom, which the verdicts' t-tests use.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "kriging.hpp"
#include "objective.hpp"

namespace graincal::calibration::detail {

/// Where the surrogate's kernels measure distance: z = (φ_μ/30°, log10(σ_c/E_p), ν_p/0.25,
/// μ_r/0.1), a unit being about what changes a response by a typical amount.
Location surrogateLocation(const ParticleParameters& parameters, double confiningPa);

/// The usable values of one target at one point (parameters and stress), in the model variable.
struct MeasuredPoint {
    ParticleParameters parameters;
    double confiningPa = 0.0;
    std::vector<double> values;
    std::vector<std::uint64_t> seeds;  ///< the packing of each value
    std::size_t latest = 0;            ///< index of the point's last measurement in the data
};

/// The data's usable values of a target grouped by parameters and stress, in data order of first
/// appearance.
std::vector<MeasuredPoint> groupByPoint(const TargetSpec& target,
                                        std::span<const Measurement> data);

struct ReplicateGroup {
    Location z;
    int count = 0;
    double mean = 0.0;
    double sumOfSquares = 0.0;  ///< Σ (y − mean)²
};

ReplicateGroup summarise(const MeasuredPoint& point);

struct PooledVariance {
    double variance = 0.0;          ///< of one replicate
    double degreesOfFreedom = 0.0;  ///< effective; 0 when no group has two replicates
};

class NoiseModel {
  public:
    /// The pooling length, in z units: 15° of φ_μ, half a decade of σ_c/E_p.
    static constexpr double kLength = 0.5;

    NoiseModel() = default;
    NoiseModel(std::vector<ReplicateGroup> groups, double priorVariance, double priorDegrees,
               double length = kLength);
    /// The data's own model of a target's scatter (no prior).
    NoiseModel(const TargetSpec& target, std::span<const Measurement> data);

    /// V(x) with the prior.
    double variance(const Location& z) const;
    /// The data's own pooled variance at z and its effective degrees of freedom (no prior).
    PooledVariance pooled(const Location& z) const;
    const std::vector<ReplicateGroup>& groups() const { return groups_; }

  private:
    std::vector<ReplicateGroup> groups_;
    double priorVariance_ = 0.0;
    double priorDegrees_ = 0.0;
    double length_ = 1.0;
};

}  // namespace graincal::calibration::detail
