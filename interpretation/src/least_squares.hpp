#pragma once
// Bounded, multi-start nonlinear least squares for the curve models: Levenberg–Marquardt
// (Eigen's unsupported module, analytic Jacobian) run from several starting points, the best
// sum of squares kept.
//
// Bounds are honoured by reparameterisation rather than by projection, so that LM stays an
// unconstrained method: each parameter p is mapped from an unbounded coordinate u by
//     z = z_lo + (z_hi − z_lo) (1 + tanh u) / 2,   p = z (linear scale) or p = exp z (log scale).
// The log scale is used for parameters that only make sense positive and span decades
// (moduli, strains, exponents); it also makes LM's steps relative rather than absolute.

#include <Eigen/Core>
#include <functional>
#include <span>
#include <vector>

namespace graincal::interpretation::detail {

enum class ParameterScale { Linear, Logarithmic };

struct ParameterRange {
    double lower;
    double upper;
    ParameterScale scale;
};

/// A curve y = f(x; p) with its gradient ∂f/∂p, both in natural parameters.
struct CurveModelFunctions {
    std::function<double(double x, const Eigen::VectorXd& p)> value;
    std::function<void(double x, const Eigen::VectorXd& p, Eigen::Ref<Eigen::VectorXd> gradient)>
        gradient;
};

struct LeastSquaresSolution {
    Eigen::VectorXd parameters;
    double sumOfSquares = 0.0;
    /// LM stopped on a tolerance (not on its evaluation budget) for the best start.
    bool converged = false;
    bool found = false;
};

/// Runs LM from every start (each clamped into its bounds) and returns the best.
LeastSquaresSolution fitBoundedLeastSquares(const CurveModelFunctions& model,
                                            std::span<const double> x, std::span<const double> y,
                                            const std::vector<ParameterRange>& ranges,
                                            const std::vector<Eigen::VectorXd>& starts);

}  // namespace graincal::interpretation::detail
