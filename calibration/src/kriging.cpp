#include "kriging.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace graincal::calibration::detail {

namespace {

// Added to C's diagonal, relative to its mean, when round-off leaves it not quite positive
// definite (two points closer than the kernel resolves, with tiny noise).
constexpr double kJitter = 1e-10;

}  // namespace

double Kriging::kernel(const Location& a, const Location& b) const {
    return signalVariance_ * std::exp(-0.5 * (a - b).squaredNorm() / (length_ * length_));
}

double Kriging::covariance(const Location& a, bool aSmall, const Location& b, bool bSmall) const {
    double c = kernel(a, b) * (aSmall ? link_.scale : 1.0) * (bSmall ? link_.scale : 1.0);
    if (aSmall && bSmall)
        c += link_.offsetVariance +
             link_.biasVariance *
                 std::exp(-0.5 * (a - b).squaredNorm() / (link_.biasLength * link_.biasLength));
    return c;
}

Kriging::Kriging(std::vector<KrigingPoint> points, const TrendFeatures& trendMean,
                 const TrendFeatures& trendVariance, double signalVariance, double length,
                 double scaleDegrees, const FidelityLink& link)
    : points_(std::move(points)), signalVariance_(signalVariance), length_(length), link_(link) {
    const auto n = static_cast<Eigen::Index>(points_.size());
    Eigen::MatrixXd c(n, n);
    Eigen::Matrix<double, Eigen::Dynamic, kTrendSize> f(n, kTrendSize);
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const KrigingPoint& p = points_[static_cast<std::size_t>(i)];
        for (Eigen::Index j = 0; j <= i; ++j) {
            const KrigingPoint& q = points_[static_cast<std::size_t>(j)];
            c(i, j) = covariance(p.z, p.small, q.z, q.small);
            if (p.packing >= 0 && p.packing == q.packing)
                c(i, j) += p.packingDeviation * q.packingDeviation;
            c(j, i) = c(i, j);
        }
        c(i, i) += p.meanVariance;
        f.row(i) = p.f.transpose();
        y[i] = p.mean;
    }
    covariance_.compute(c);
    if (n > 0 && covariance_.info() != Eigen::Success) {
        const double jitter = kJitter * c.diagonal().mean();
        c.diagonal().array() += jitter;
        covariance_.compute(c);
    }

    const TrendFeatures priorPrecision = trendVariance.cwiseInverse();
    TrendMatrix a = priorPrecision.asDiagonal();
    Eigen::VectorXd whitenedY = y;
    if (n > 0) {
        whitenedTrend_ = covariance_.matrixL().solve(f);
        whitenedY = covariance_.matrixL().solve(y);
        a += whitenedTrend_.transpose() * whitenedTrend_;
    } else {
        whitenedTrend_.resize(0, kTrendSize);
    }
    trendPrecision_.compute(a);
    const TrendFeatures rhs =
        (n > 0 ? TrendFeatures(whitenedTrend_.transpose() * whitenedY) : TrendFeatures::Zero()) +
        priorPrecision.cwiseProduct(trendMean);
    trend_ = trendPrecision_.solve(rhs);
    weights_ = n > 0 ? Eigen::VectorXd(covariance_.solve(y - f * trend_)) : Eigen::VectorXd();

    // Q = (y − F b)ᵀ Σ⁻¹ (y − F b) by Woodbury: |e|² − (Gᵀe)ᵀ A⁻¹ (Gᵀe) with e = L⁻¹ (y − F b),
    // and log det Σ = log det C + log det B + log det A.
    double quadratic = 0.0;
    double logDeterminant = 0.0;
    if (n > 0) {
        const Eigen::VectorXd e = whitenedY - whitenedTrend_ * trendMean;
        const TrendFeatures ge = whitenedTrend_.transpose() * e;
        quadratic = e.squaredNorm() - ge.dot(trendPrecision_.solve(ge));
        const auto& l = covariance_.matrixLLT();
        for (Eigen::Index i = 0; i < n; ++i)
            logDeterminant += 2.0 * std::log(l(i, i));
    }
    for (int j = 0; j < kTrendSize; ++j)
        logDeterminant += std::log(trendVariance[j]);
    const auto& la = trendPrecision_.matrixLLT();
    for (int j = 0; j < kTrendSize; ++j)
        logDeterminant += 2.0 * std::log(la(j, j));
    const double count = static_cast<double>(n);
    if (scaleDegrees > 0.0) {
        // The multivariate t of ν₀ degrees of freedom, and the scale's posterior.
        const double nu = scaleDegrees;
        logMarginalLikelihood_ = std::lgamma(0.5 * (nu + count)) - std::lgamma(0.5 * nu) -
                                 0.5 * count * std::log(nu * std::numbers::pi) -
                                 0.5 * logDeterminant -
                                 0.5 * (nu + count) * std::log1p(quadratic / nu);
        scale_ = (nu + quadratic) / (nu + count);
        degrees_ = nu + count;
    } else {
        logMarginalLikelihood_ =
            -0.5 * (quadratic + logDeterminant + count * std::log(2.0 * std::numbers::pi));
    }
}

KrigingPrediction Kriging::predict(const Location& z, const TrendFeatures& f,
                                   bool withVariance) const {
    const auto n = static_cast<Eigen::Index>(points_.size());
    KrigingPrediction out;
    out.mean = f.dot(trend_);
    out.degreesOfFreedom = degrees_;
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const KrigingPoint& p = points_[static_cast<std::size_t>(i)];
        r[i] = covariance(z, false, p.z, p.small);
        out.mean += r[i] * weights_[i];
    }
    if (!withVariance) return out;
    TrendFeatures u = f;
    double explained = 0.0;
    if (n > 0) {
        const Eigen::VectorXd w = covariance_.matrixL().solve(r);
        explained = w.squaredNorm();
        u -= whitenedTrend_.transpose() * w;
    }
    out.variance =
        scale_ * std::max(0.0, signalVariance_ - explained + u.dot(trendPrecision_.solve(u)));
    return out;
}

Kriging::Whitened Kriging::whiten(const Location& z, const TrendFeatures& f) const {
    const auto n = static_cast<Eigen::Index>(points_.size());
    Whitened out;
    out.z = z;
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const KrigingPoint& p = points_[static_cast<std::size_t>(i)];
        r[i] = covariance(z, false, p.z, p.small);
    }
    out.u = f;
    if (n > 0) {
        out.w = covariance_.matrixL().solve(r);
        out.u -= whitenedTrend_.transpose() * out.w;
    } else {
        out.w.resize(0);
    }
    return out;
}

Kriging::RunInfluence Kriging::influence(const std::vector<Whitened>& at,
                                         const KrigingRun& run) const {
    const auto n = static_cast<Eigen::Index>(points_.size());
    // The run's covariance with the data: the correction's, and its packing's where shared.
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const KrigingPoint& p = points_[static_cast<std::size_t>(i)];
        r[i] = covariance(run.z, run.small, p.z, p.small);
        if (run.packing >= 0 && run.packing == p.packing)
            r[i] += run.packingDeviation * p.packingDeviation;
    }
    TrendFeatures u = run.f;
    Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
    if (n > 0) {
        w = covariance_.matrixL().solve(r);
        u -= whitenedTrend_.transpose() * w;
    }
    const TrendFeatures au = trendPrecision_.solve(u);
    RunInfluence out;
    out.runVariance =
        scale_ * std::max(1e-300, covariance(run.z, run.small, run.z, run.small) +
                                      run.packingDeviation * run.packingDeviation +
                                      run.noiseVariance - w.squaredNorm() + u.dot(au));
    out.covariance.resize(static_cast<Eigen::Index>(at.size()));
    for (std::size_t k = 0; k < at.size(); ++k) {
        const Whitened& a = at[k];
        // The study size's expected response has no packing term.
        const double prior = covariance(a.z, false, run.z, run.small);
        out.covariance[static_cast<Eigen::Index>(k)] =
            scale_ * (prior - (n > 0 ? a.w.dot(w) : 0.0) + a.u.dot(au));
    }
    return out;
}

}  // namespace graincal::calibration::detail
