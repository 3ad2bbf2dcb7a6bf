#pragma once
// Searches over the surrogate (it is cheap; DEM is not). NLopt's DIRECT-L (Gablonsky & Kelley
// 2001, locally biased DIRECT) explores the unit box of the free parameters deterministically,
// then BOBYQA (Powell 2009; Nelder–Mead in one dimension, where BOBYQA needs two) polishes from
// its best point and from the given starts (the best points seen so far). Both are
// derivative-free: the surrogate's gradient is not needed, and the global stage keeps the
// answer from sticking in the corner of the box a local method happened to start in.

#include <functional>
#include <span>
#include <vector>

#include "objective.hpp"
#include "space.hpp"
#include "surrogate.hpp"

namespace graincal::calibration::detail {

struct BoxMinimum {
    std::vector<double> unit;
    double value = 0.0;
};

/// Minimises f over [0, 1]^dimensions (a zero-dimensional box is the single point {}).
BoxMinimum minimiseOverUnitBox(std::size_t dimensions,
                               const std::function<double(std::span<const double>)>& f,
                               const std::vector<std::vector<double>>& starts);

struct SurrogateAnswer {
    ParticleParameters parameters;
    std::vector<double> predicted;  ///< every target, in target order
};

/// The minimum of Σ w_t ρ(e_t) (+ the tie-break penalty) over the surrogate at `confiningPa`,
/// ρ(e) = e² up to three tolerances and linear beyond (Huber's loss).
/// `weights` replaces the targets' own (0 leaves a target out), e.g. to ask what one target
/// alone would need.
SurrogateAnswer searchAnswer(const Surrogate& surrogate, std::span<const TargetSpec> targets,
                             std::span<const double> weights, const SearchSpace& space,
                             double confiningPa, const std::vector<ParticleParameters>& starts);

struct TargetRange {
    double min = 0.0;
    double max = 0.0;
    ParticleParameters argMin;
    ParticleParameters argMax;
};

/// The smallest and largest value the surrogate gives a target over the bounds.
TargetRange surrogateRange(const Surrogate& surrogate, std::size_t target, const SearchSpace& space,
                           double confiningPa);

}  // namespace graincal::calibration::detail
