#pragma once
// Stochastic kriging with a Bayesian linear trend: the calibration surrogate's mathematics.
//
// Observations are replicate means ȳ_i at locations z_i with known, point-specific variances
// N_i = V(x_i)/n_i (stochastic kriging: Ankenman, Nelson & Staum 2010, "Stochastic kriging for
// simulation metamodeling", Oper. Res. 58(2)), and the response is
//     y(x) = f(x)ᵀβ + g(x),   β ~ N(b, B),   g ~ GP(0, σ_f² exp(−|z − z'|² / (2ℓ²)))
// with B diagonal (the trend's prior). Integrating β out gives the predictive mean and the
// variance of the *expected* response (Rasmussen & Williams 2006, §2.7, eq. 2.41–2.42):
//     C = σ_f² K + diag(N),   A = B⁻¹ + Fᵀ C⁻¹ F,   β̂ = A⁻¹ (Fᵀ C⁻¹ ȳ + B⁻¹ b)
//     m(x) = f(x)ᵀ β̂ + r(x)ᵀ C⁻¹ (ȳ − F β̂),   r(x) = σ_f² k(z, Z)
//     v(x) = σ_f² − rᵀ C⁻¹ r + uᵀ A⁻¹ u,        u = f(x) − Fᵀ C⁻¹ r
// so v carries both the correction's uncertainty and the trend's (large where the data never
// went: extrapolating in E_p with the stiffness exponent only known to its prior, say). The log
// marginal likelihood of ȳ ~ N(F b, C + F B Fᵀ), by Woodbury's identity, picks σ_f and ℓ.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

namespace graincal::optimizer::detail {

using Location = Eigen::Vector4d;
using TrendFeatures = Eigen::Matrix<double, 5, 1>;

struct KrigingPoint {
    Location z;
    TrendFeatures f;
    double mean = 0.0;          ///< ȳ_i
    double meanVariance = 0.0;  ///< N_i = V(x_i)/n_i
};

struct KrigingPrediction {
    double mean = 0.0;
    double variance = 0.0;  ///< of the expected response, not of one more replicate
};

class Kriging {
  public:
    Kriging() = default;
    /// `trendMean` b and `trendVariance` diag(B); `signalVariance` σ_f², `length` ℓ.
    Kriging(std::vector<KrigingPoint> points, const TrendFeatures& trendMean,
            const TrendFeatures& trendVariance, double signalVariance, double length);

    /// log p(ȳ | σ_f, ℓ, b, B).
    double logMarginalLikelihood() const { return logMarginalLikelihood_; }
    /// β̂, the trend's posterior mean.
    const TrendFeatures& trend() const { return trend_; }

    KrigingPrediction predict(const Location& z, const TrendFeatures& f,
                              bool withVariance = true) const;

  private:
    double kernel(const Location& a, const Location& b) const;

    std::vector<KrigingPoint> points_;
    double signalVariance_ = 0.0;
    double length_ = 1.0;
    Eigen::LLT<Eigen::MatrixXd> covariance_;                  ///< of C
    Eigen::Matrix<double, Eigen::Dynamic, 5> whitenedTrend_;  ///< G = L⁻¹ F
    Eigen::LLT<Eigen::Matrix<double, 5, 5>> trendPrecision_;  ///< of A
    TrendFeatures trend_ = TrendFeatures::Zero();
    Eigen::VectorXd weights_;  ///< C⁻¹ (ȳ − F β̂)
    double logMarginalLikelihood_ = 0.0;
};

}  // namespace graincal::optimizer::detail
