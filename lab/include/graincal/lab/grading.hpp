#pragma once
// A soil grading: sieve diameters and the cumulative fraction passing each, by mass (a grading
// curve as a laboratory reports it). Two readings of the curve:
//  - discrete (the study's, as Yade's PSD factory with PSDcalculateMass): the grains have exactly
//    the sieve sizes, the mass of each size being the step of the curve at it;
//  - continuous: diameters spread between sieves, the mass passing varying linearly in log d.
// Particles are drawn by number, so each size's number fraction is its mass fraction over d³.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace graincal::lab {

enum class GradingKind { Discrete, Continuous };

struct Grading {
    std::vector<double> diameters;        ///< m, strictly increasing, > 0
    std::vector<double> passingFraction;  ///< (0, 1], non-decreasing, last = 1
    GradingKind kind = GradingKind::Discrete;

    /// The study's coarse sand (SPEC §2, Table 3.2).
    static Grading study();
    /// Throws InvalidParameter naming the field (grading.diameters_mm, grading.passing_percent).
    void validate() const;
    double minDiameter() const { return diameters.front(); }
    double maxDiameter() const { return diameters.back(); }
    /// Mean diameter by number, the d of the inertial number.
    double meanDiameter() const;
};

/// Draws diameters with the grading's number distribution, reproducibly from a seed.
class GradingSampler {
  public:
    GradingSampler(const Grading& grading, std::uint64_t seed);
    double next();

  private:
    double uniform();
    Grading grading_;
    std::vector<double> cumulativeNumber_;  ///< per size (discrete) or per interval (continuous)
    std::mt19937_64 random_;
};

}  // namespace graincal::lab
