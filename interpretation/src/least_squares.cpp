#include "least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/LevenbergMarquardt>

namespace graincal::interpretation::detail {

namespace {

// Keeps tanh away from ±1 so that the inverse map of a start on a bound stays finite.
constexpr double kEdge = 1.0 - 1e-9;
// Stands in for a residual the model could not evaluate: large against the scaled data (order
// one) yet far from overflowing LM's squared norms.
constexpr double kNonFiniteResidual = 1e6;
// Converging starts need well under 200 evaluations for five parameters; a start still going
// at this budget is crawling along a flat valley (a softening term fitted to a curve without
// softening) where more steps buy nothing but time.
constexpr Eigen::Index kEvaluationsPerParameter = 60;

struct BoundedMap {
    const std::vector<ParameterRange>& ranges;

    double low(std::size_t k) const {
        return ranges[k].scale == ParameterScale::Logarithmic ? std::log(ranges[k].lower)
                                                              : ranges[k].lower;
    }
    double high(std::size_t k) const {
        return ranges[k].scale == ParameterScale::Logarithmic ? std::log(ranges[k].upper)
                                                              : ranges[k].upper;
    }

    Eigen::VectorXd toNatural(const Eigen::VectorXd& u) const {
        Eigen::VectorXd p(u.size());
        for (Eigen::Index k = 0; k < u.size(); ++k) {
            const auto i = static_cast<std::size_t>(k);
            const double z = low(i) + (high(i) - low(i)) * 0.5 * (1.0 + std::tanh(u[k]));
            p[k] = ranges[i].scale == ParameterScale::Logarithmic ? std::exp(z) : z;
        }
        return p;
    }

    /// dp/du per parameter, for the chain rule of the Jacobian.
    Eigen::VectorXd derivative(const Eigen::VectorXd& u, const Eigen::VectorXd& p) const {
        Eigen::VectorXd d(u.size());
        for (Eigen::Index k = 0; k < u.size(); ++k) {
            const auto i = static_cast<std::size_t>(k);
            const double t = std::tanh(u[k]);
            const double dz = (high(i) - low(i)) * 0.5 * (1.0 - t * t);
            d[k] = ranges[i].scale == ParameterScale::Logarithmic ? p[k] * dz : dz;
        }
        return d;
    }

    Eigen::VectorXd toUnbounded(const Eigen::VectorXd& p) const {
        Eigen::VectorXd u(p.size());
        for (Eigen::Index k = 0; k < p.size(); ++k) {
            const auto i = static_cast<std::size_t>(k);
            const double clamped = std::clamp(p[k], ranges[i].lower, ranges[i].upper);
            const double z =
                ranges[i].scale == ParameterScale::Logarithmic ? std::log(clamped) : clamped;
            const double t =
                std::clamp(2.0 * (z - low(i)) / (high(i) - low(i)) - 1.0, -kEdge, kEdge);
            u[k] = std::atanh(t);
        }
        return u;
    }
};

struct ResidualFunctor : Eigen::DenseFunctor<double> {
    const CurveModelFunctions& model;
    std::span<const double> x;
    std::span<const double> y;
    BoundedMap map;
    // Residuals are divided by the data's scale so LM's tolerances mean the same for a
    // deviator in Pa and a volumetric strain.
    double inverseScale;

    ResidualFunctor(const CurveModelFunctions& m, std::span<const double> xs,
                    std::span<const double> ys, const std::vector<ParameterRange>& ranges,
                    double scale)
        : DenseFunctor<double>(static_cast<int>(ranges.size()), static_cast<int>(xs.size())),
          model(m),
          x(xs),
          y(ys),
          map{ranges},
          inverseScale(1.0 / scale) {}

    int operator()(const InputType& u, ValueType& residual) const {
        const Eigen::VectorXd p = map.toNatural(u);
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double r = (model.value(x[i], p) - y[i]) * inverseScale;
            residual[static_cast<Eigen::Index>(i)] = std::isfinite(r) ? r : kNonFiniteResidual;
        }
        return 0;
    }

    int df(const InputType& u, JacobianType& jacobian) const {
        const Eigen::VectorXd p = map.toNatural(u);
        const Eigen::VectorXd chain = map.derivative(u, p);
        Eigen::VectorXd gradient(p.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
            model.gradient(x[i], p, gradient);
            for (Eigen::Index k = 0; k < p.size(); ++k) {
                const double g = gradient[k] * chain[k] * inverseScale;
                jacobian(static_cast<Eigen::Index>(i), k) = std::isfinite(g) ? g : 0.0;
            }
        }
        return 0;
    }
};

bool stoppedOnTolerance(Eigen::LevenbergMarquardtSpace::Status status) {
    using namespace Eigen::LevenbergMarquardtSpace;
    switch (status) {
        case RelativeReductionTooSmall:
        case RelativeErrorTooSmall:
        case RelativeErrorAndReductionTooSmall:
        case CosinusTooSmall:
        case FtolTooSmall:
        case XtolTooSmall:
        case GtolTooSmall:
            return true;
        default:
            return false;
    }
}

/// Σ (y − f(x; p))², unscaled, to compare the starts.
double sumOfSquares(const CurveModelFunctions& model, std::span<const double> x,
                    std::span<const double> y, const Eigen::VectorXd& p) {
    double sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double r = model.value(x[i], p) - y[i];
        sum += r * r;
    }
    return std::isfinite(sum) ? sum : std::numeric_limits<double>::infinity();
}

}  // namespace

LeastSquaresSolution fitBoundedLeastSquares(const CurveModelFunctions& model,
                                            std::span<const double> x, std::span<const double> y,
                                            const std::vector<ParameterRange>& ranges,
                                            const std::vector<Eigen::VectorXd>& starts) {
    double scale = 0.0;
    for (double v : y)
        scale = std::max(scale, std::abs(v));
    if (!(scale > 0.0)) scale = 1.0;

    ResidualFunctor functor(model, x, y, ranges, scale);
    LeastSquaresSolution best;
    best.sumOfSquares = std::numeric_limits<double>::infinity();
    for (const Eigen::VectorXd& start : starts) {
        Eigen::VectorXd u = functor.map.toUnbounded(start);
        Eigen::LevenbergMarquardt<ResidualFunctor> lm(functor);
        lm.setMaxfev(kEvaluationsPerParameter * static_cast<Eigen::Index>(ranges.size() + 1));
        lm.setXtol(1e-10);
        lm.setFtol(1e-12);
        const auto status = lm.minimize(u);
        const Eigen::VectorXd p = functor.map.toNatural(u);
        const double sse = sumOfSquares(model, x, y, p);
        if (sse < best.sumOfSquares) {
            best.parameters = p;
            best.sumOfSquares = sse;
            best.converged = stoppedOnTolerance(status);
            best.found = true;
        }
    }
    return best;
}

}  // namespace graincal::interpretation::detail
