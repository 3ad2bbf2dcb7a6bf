#pragma once
// The calibration's surrogate: one model per target, fitted to every usable measurement, that
// knows how noisy DEM is and how much it does not know.
//
// Model variable. y is the friction angle, ν, or ln(E/E_p) for a modulus: dimensional analysis of
// Hertzian grains (no other stiffness in the problem; gravity and inertia kept small by the
// laboratory) makes every dimensionless response a function of the particle parameters and of
// σ_c/E_p alone.
//
// Trend, with a prior from the study (SPEC §3):
//     y = β0 + β1 s + β2 L + β3 (ν_p − 0.25) + β4 t,
//     s = φ_μ/(φ_μ + h),  L = ln(σ_c/E_p),  t = μ_r/(μ_r + 0.1),   β ~ N(μ, diag τ²).
// s is the saturating form of the study's friction laws a + b φ/(c + d φ) (eq. 4.17: h = c/d =
// 29.07°, b/d = 47.3°, so ≈ 42° at 89°; eq. 4.18: h = 4.27°); for a modulus β2 = m of
// E ∝ E_p^(1−m) σ_c^m (prior 1/3 ± 0.15, the Hertzian value, kept when the data have no spread in
// σ_c/E_p). h is chosen by marginal likelihood, with a log-normal prior around the study's
// value, once four distinct φ_μ are in the data.
//
// Noise and packings. Every run is its own observation (kriging.hpp): its noise is V(x), the
// heteroscedastic noise model of noise.hpp (a kernel pool of the replicate variances nearby,
// with a prior of half a degree of freedom at a typical DEM scatter), of which a share ρ is the
// packing's (seed's) own effect, shared by every run on that packing whatever its parameters.
// A packing is a seed and a sample size (the study size's or the small one's).
//
// Two fidelities. Runs on the small sample (half the width and height) feed the same model
// through a learnt link (kriging.hpp: y_small = λ y_study + γ + d(z), d a Gaussian process of its
// own), each fidelity with its own heteroscedastic noise model and its own packings; λ, σ_d,
// ℓ_d are chosen with the other hyperparameters. The model's expected response is always the
// study size's.
//
// Correction and uncertainty. A Gaussian process with a squared-exponential kernel in
// z = (φ_μ/30°, L/ln 10, ν_p/0.25, μ_r/0.1) on top of the trend, the trend's coefficients and
// the overall scale integrated out (a Student t predictive, kriging.hpp). Its variance σ_f²,
// length ℓ, packing share ρ (and h) maximise the marginal likelihood times log-normal priors
// (a grid, coordinate-wise; reused while the data grow by less than a quarter). The posterior
// gives the expected response's location, scale and degrees of freedom anywhere: it follows the
// runs where they are dense (the correction may be as large as the trend's misfit) and falls
// back on the trend, with a growing variance, where they are not. The location is what the
// search minimises on; location, scale and degrees of freedom make the verdicts and intervals.

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "kriging.hpp"
#include "noise.hpp"
#include "objective.hpp"

namespace graincal::calibration::detail {

/// The surrogate's prior replicate variance of a target kind (model variable): a typical DEM
/// scatter between packings, for when the data have none to tell.
double typicalReplicateVariance(TargetKind kind);

/// The model's chosen hyperparameters, to reuse while the data grow a little.
struct ModelHyperparameters {
    double saturationDeg = 0.0;
    double signalVariance = 0.0;
    double length = 1.0;
    double packingShare = 0.0;  ///< ρ
    FidelityLink link;          ///< the small sample's (kriging.hpp)
    std::size_t fittedOn = 0;   ///< the runs they were chosen on
};

class TargetSurrogate {
  public:
    /// The most runs the model holds (its cost grows as their cube): those at the focus stress
    /// first, then the others, the latest point first.
    static constexpr std::size_t kModelPoints = 400;
    /// The most runs the hyperparameters are chosen on (the same order).
    static constexpr std::size_t kHyperparameterPoints = 120;

    /// Fits to the measurements that report this target (failed runs and unusable fields are
    /// skipped). With no usable data the model is the prior trend.
    /// `small`: the small sample's runs (Fidelity::Small), which the model links to the study
    /// size's.
    TargetSurrogate(const TargetSpec& target, std::span<const Measurement> data,
                    double focusConfiningPa, const ModelHyperparameters* reuse = nullptr,
                    std::span<const Measurement> small = {});

    /// The target in its own units (Pa for a modulus: E_p exp(mean)).
    double predict(const ParticleParameters& parameters, double confiningPa) const;
    /// Mean and variance of the expected response, in the model variable (ln(E/E_p) for a
    /// modulus).
    KrigingPrediction posterior(const ParticleParameters& parameters, double confiningPa) const;
    /// The variance of one replicate at these parameters (model variable), prior included.
    double replicateVariance(const ParticleParameters& parameters, double confiningPa) const;
    /// The data's own pooled replicate variance there and its effective degrees of freedom.
    PooledVariance pooledScatter(const ParticleParameters& parameters, double confiningPa) const;
    /// A run not yet made at these parameters on `seed` (of the small sample with `small`),
    /// for the model's influence().
    KrigingRun prospectiveRun(const ParticleParameters& parameters, double confiningPa,
                              std::uint64_t seed, bool small = false) const;
    const Kriging& kriging() const { return kriging_; }
    TrendFeatures trendFeatures(const ParticleParameters& parameters, double confiningPa) const {
        return features(parameters, confiningPa, saturationDeg_);
    }
    const ModelHyperparameters& hyperparameters() const { return hyper_; }
    /// ρ: the share of a run's scatter that is its packing's, shared across parameters.
    double packingShare() const { return hyper_.packingShare; }
    /// ŝ: the scale the data put on the noise model and σ_f.
    double scale() const { return std::sqrt(kriging_.scale()); }

    /// β̂2: m for a modulus (d ln E / d ln σ_c at fixed E_p), the σ_c/E_p sensitivity otherwise.
    double stressExponent() const { return kriging_.trend()[2]; }
    /// Whether the data had spread in σ_c/E_p (else β2 is its prior).
    bool stressRatioSpread() const { return stressRatioSpread_; }
    /// The smallest and largest E_p among the data.
    std::array<double, 2> modulusRangePa() const { return modulusRangePa_; }
    std::size_t pointCount() const { return pointCount_; }
    /// The small sample's runs in the model.
    std::size_t smallPointCount() const { return smallPointCount_; }
    /// λ, σ_d, ℓ_d: how the small sample's response relates to the study size's.
    const FidelityLink& link() const { return link_; }
    /// The chosen hyperparameters: h [deg], σ_f, ℓ.
    double saturationDeg() const { return saturationDeg_; }
    double correctionScale() const { return std::sqrt(signalVariance_); }
    double correctionLength() const { return length_; }

  private:
    TrendFeatures features(const ParticleParameters& parameters, double confiningPa,
                           double saturationDeg, bool small = false, double linkScale = 1.0) const;
    int packingOf(std::uint64_t seed, bool small);
    int packingIndex(std::uint64_t seed, bool small) const;  ///< −1: not among the data's

    TargetKind kind_;
    ModelHyperparameters hyper_;
    std::vector<std::pair<std::uint64_t, bool>> packings_;  ///< (seed, small) of each packing
    double saturationDeg_ = 0.0;
    double signalVariance_ = 0.0;
    double length_ = 1.0;
    FidelityLink link_;
    NoiseModel noise_;
    NoiseModel smallNoise_;
    Kriging kriging_;
    std::size_t pointCount_ = 0;
    std::size_t smallPointCount_ = 0;
    bool stressRatioSpread_ = false;
    std::array<double, 2> modulusRangePa_{0.0, 0.0};
};

class Surrogate {
  public:
    /// `reuse`: per target, hyperparameters to keep instead of choosing them (empty: choose).
    /// `small`: the small sample's runs (see TargetSurrogate).
    Surrogate(std::span<const TargetSpec> targets, std::span<const Measurement> data,
              double focusConfiningPa, std::span<const ModelHyperparameters> reuse = {},
              std::span<const Measurement> small = {});

    /// Every target's prediction, in target order.
    std::vector<double> predict(const ParticleParameters& parameters, double confiningPa) const;
    const TargetSurrogate& target(std::size_t index) const { return models_[index]; }
    std::size_t size() const { return models_.size(); }

  private:
    std::vector<TargetSurrogate> models_;
};

}  // namespace graincal::calibration::detail
