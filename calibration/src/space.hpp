#pragma once
// The searched parameter space of a calibration. Search coordinates are φ_μ [deg], ln E_p, ν_p
// and μ_r: E_p spans decades, so it is searched (and sampled, and compared) in log space. The
// free dimensions (lower < upper) are scaled to the unit box [0, 1]^d the search works in;
// fixed ones keep their value.

#include <array>
#include <span>
#include <string>
#include <vector>

#include "graincal/calibration/calibration.hpp"

namespace graincal::calibration::detail {

enum Dimension : int { kFriction = 0, kLogModulus = 1, kPoisson = 2, kRolling = 3 };
inline constexpr int kDimensionCount = 4;

using Coordinates = std::array<double, kDimensionCount>;

Coordinates toCoordinates(const ParticleParameters& parameters);
ParticleParameters toParameters(const Coordinates& coordinates);

/// The JSON name of a dimension's bounds, e.g. "bounds.friction_deg".
std::string boundsName(int dimension);

class SearchSpace {
  public:
    explicit SearchSpace(const ParameterBounds& bounds);

    /// Free dimensions, in Dimension order.
    const std::vector<int>& free() const { return free_; }
    std::size_t size() const { return free_.size(); }
    double lower(int dimension) const { return lower_[dimension]; }
    double upper(int dimension) const { return upper_[dimension]; }
    bool isFree(int dimension) const { return upper_[dimension] > lower_[dimension]; }

    ParticleParameters parameters(std::span<const double> unit) const;
    /// Unit coordinates of the free dimensions (outside [0, 1] for a point outside the bounds).
    std::vector<double> unit(const ParticleParameters& parameters) const;
    /// Inside the bounds, up to `slack` of each free range (and equal on fixed dimensions up to
    /// a relative 1e-9).
    bool contains(const ParticleParameters& parameters, double slack = 1e-9) const;

  private:
    double lowerModulusPa_;
    double upperModulusPa_;
    Coordinates lower_{};
    Coordinates upper_{};
    std::vector<int> free_;
};

}  // namespace graincal::calibration::detail
