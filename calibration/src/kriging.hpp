#pragma once
// Stochastic kriging with a Bayesian linear trend, a random effect per packing and an unknown
// overall scale: the calibration model's mathematics.
//
// Observations are single DEM runs y_i at locations z_i, each on a packing p_i (its seed: the
// same packing geometry is built for any particle parameters, so it is a common random number
// across the parameter space):
//     y_i = f(z_i)ᵀβ + g(z_i) + a_i u_{p_i} + e_i,
//     β ~ N(b, s² B),  g ~ GP(0, s² σ_f² k),  k = exp(−|z − z'|²/(2ℓ²)),
//     u_p ~ N(0, s²) per packing (a_i² = ρ V_i),  e_i ~ N(0, s² (1 − ρ) V_i),
// V_i the heteroscedastic replicate variance at z_i (noise.hpp) and ρ the share of it that the
// packing carries. So C = σ_f² K + P + diag(N), P_ij = a_i a_j [p_i = p_j], and two candidates
// run on the same packings differ by much less than their scatter: the model learns u_p and
// takes it out of the paired difference (ρ is chosen by marginal likelihood, 0 when the data
// show no packing effect). The quantity of interest is the expected response f(z)ᵀβ + g(z)
// over all packings; its covariance with the data is σ_f² k(z, Z) (no packing term).
//
// The overall scale s² has the conjugate prior s² ~ Inv-Gamma(ν₀/2, ν₀/2) (prior mean ≈ 1: the
// noise model and σ_f are right on average); integrating it out (O'Hagan 1978; Rasmussen &
// Williams 2006 §2.7 for the trend) makes
//     y ~ multivariate t_ν₀(F b, Σ),  Σ = C + F B Fᵀ,   Q = (y − F b)ᵀ Σ⁻¹ (y − F b),
// and the expected response's predictive a Student t on ν₀ + n degrees of freedom with
//     location  m(z) = f(z)ᵀ β̂ + r(z)ᵀ C⁻¹ (y − F β̂),   A = B⁻¹ + Fᵀ C⁻¹ F,
//     scale²    ŝ² v(z),  ŝ² = (ν₀ + Q)/(ν₀ + n),  v = σ_f² − rᵀ C⁻¹ r + uᵀ A⁻¹ u,
//     u = f(z) − Fᵀ C⁻¹ r.
// So the noise level the data show (too scattered for the noise model: ŝ² > 1) widens every
// interval, and its own uncertainty (few runs: few degrees of freedom) fattens the tails. With
// ν₀ = 0 the scale is taken as known (ŝ² = 1, a normal predictive).
//
// Two fidelities (autoregressive co-kriging, Kennedy & O'Hagan 2000, with the fidelities' roles
// turned round). The quantity of interest is the study-sized sample's expected response
// y_H(z) = f(z)ᵀβ + g(z) above; a small sample's run measures
//     y_L(z) = λ y_H(z) + γ + d(z) + its own packing effect and noise,
//     d ~ GP(0, s² σ_d² k_d),  k_d = exp(−|z − z'|²/(2ℓ_d²)),  γ ~ N(0, s² τ_γ²),
// a scaled (λ), shifted (γ) and biased (d, any smooth function of the parameters: the small
// sample's responses flatten and scatter otherwise) view of the same test. So the small
// runs' trend features are (λ f(z), 1) — γ is the trend's sixth coefficient, 0 for study runs —
// and the covariances are
//     cov(y_H, y_H') = σ_f² k,   cov(y_L, y_H') = λ σ_f² k,   cov(y_L, y_L') = λ² σ_f² k + σ_d²
//     k_d.
// Kennedy & O'Hagan write y_H = ρ y_L + δ with δ independent of y_L; here d is independent of
// y_H instead. Both are a bivariate Gaussian process with a proportional cross-covariance; this
// way round the study size keeps its own prior (the study's laws are the study size's) and a
// small sample is an instrument with a bias, which is what it is. λ, σ_d and ℓ_d are chosen by
// the marginal likelihood with log-normal priors that keep them near "the same response, a
// bias of the typical correction's size" until the data say otherwise.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <limits>
#include <vector>

namespace graincal::calibration::detail {

using Location = Eigen::Vector4d;
/// (1, s, L, ν_p − 0.25, t) of the study-sized response.
constexpr int kTrendSize = 5;
using TrendFeatures = Eigen::Matrix<double, kTrendSize, 1>;
using TrendMatrix = Eigen::Matrix<double, kTrendSize, kTrendSize>;

/// The small sample's link to the study size: y_L = λ y_H + γ + d, γ ~ N(0, τ_γ²),
/// d ~ GP(0, σ_d² k_d(ℓ_d)).
struct FidelityLink {
    double scale = 1.0;           ///< λ
    double offsetVariance = 0.0;  ///< τ_γ²
    double biasVariance = 0.0;    ///< σ_d²
    double biasLength = 1.0;      ///< ℓ_d
};

struct KrigingPoint {
    Location z;
    bool small = false;  ///< a run of the small sample (its f already carries λ)
    TrendFeatures f;
    double mean = 0.0;              ///< y_i (a run, or a mean of runs without a packing)
    double meanVariance = 0.0;      ///< N_i: the part of its noise no other point shares
    int packing = -1;               ///< the packing it ran on; −1: none shared
    double packingDeviation = 0.0;  ///< a_i: the packing effect's standard deviation there
};

/// A run not yet made: where, on which packing, and its noise (as KrigingPoint's).
struct KrigingRun {
    Location z;
    bool small = false;
    TrendFeatures f;
    int packing = -1;
    double packingDeviation = 0.0;
    double noiseVariance = 0.0;
};

struct KrigingPrediction {
    double mean = 0.0;
    double variance = 0.0;  ///< of the expected response (the t's scale²), not of one more run
    /// The Student t's degrees of freedom (∞: normal).
    double degreesOfFreedom = std::numeric_limits<double>::infinity();
};

class Kriging {
  public:
    Kriging() = default;
    /// `trendMean` b and `trendVariance` diag(B); `signalVariance` σ_f², `length` ℓ;
    /// `scaleDegrees` ν₀ of the scale's prior (0: the scale is known, s² = 1).
    /// `link`: how the small runs relate to the study size (unused without them).
    Kriging(std::vector<KrigingPoint> points, const TrendFeatures& trendMean,
            const TrendFeatures& trendVariance, double signalVariance, double length,
            double scaleDegrees = 0.0, const FidelityLink& link = {});

    /// log p(y | σ_f, ℓ, ρ, b, B), the scale integrated out.
    double logMarginalLikelihood() const { return logMarginalLikelihood_; }
    /// β̂, the trend's posterior mean.
    const TrendFeatures& trend() const { return trend_; }
    /// ŝ², the scale's posterior estimate (1 when known).
    double scale() const { return scale_; }

    KrigingPrediction predict(const Location& z, const TrendFeatures& f,
                              bool withVariance = true) const;

    /// What a run at `run` would teach about the expected response at each of `at`: the
    /// posterior covariances cov(m(at_k), y_run) and the run's own predictive variance
    /// (both times ŝ²). The knowledge-gradient's ingredients.
    struct RunInfluence {
        Eigen::VectorXd covariance;
        double runVariance = 0.0;
    };
    struct Whitened {
        Eigen::VectorXd w;  ///< L⁻¹ r
        TrendFeatures u;    ///< f − Gᵀ w
        Location z;
    };
    /// L⁻¹ r(z) and u(z) of the expected response at z (reused across runs).
    Whitened whiten(const Location& z, const TrendFeatures& f) const;
    RunInfluence influence(const std::vector<Whitened>& at, const KrigingRun& run) const;

  private:
    /// The study size's kernel σ_f² k.
    double kernel(const Location& a, const Location& b) const;
    /// The covariance of two responses' signal parts (no packing, no noise) by fidelity.
    double covariance(const Location& a, bool aSmall, const Location& b, bool bSmall) const;

    std::vector<KrigingPoint> points_;
    double signalVariance_ = 0.0;
    double length_ = 1.0;
    FidelityLink link_;
    double scale_ = 1.0;
    double degrees_ = std::numeric_limits<double>::infinity();
    Eigen::LLT<Eigen::MatrixXd> covariance_;                           ///< of C
    Eigen::Matrix<double, Eigen::Dynamic, kTrendSize> whitenedTrend_;  ///< G = L⁻¹ F
    Eigen::LLT<TrendMatrix> trendPrecision_;                           ///< of A
    TrendFeatures trend_ = TrendFeatures::Zero();
    Eigen::VectorXd weights_;  ///< C⁻¹ (y − F β̂)
    double logMarginalLikelihood_ = 0.0;
};

}  // namespace graincal::calibration::detail
