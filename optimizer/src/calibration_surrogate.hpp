#pragma once
// The calibration's surrogate: one model per target, fitted to every usable measurement.
//
// Trend. Dimensional analysis of Hertzian grains (no other stiffness in the problem; gravity and
// inertia kept small by the laboratory) makes every dimensionless response a function of the
// particle parameters and of σ_c/E_p alone. Each target's model variable y — the friction angle,
// ν, or ln(E/E_p) for a modulus — has the trend
//     y = β0 + β1 s + β2 L + β3 (ν_p − 0.25) + β4 t,
//     s = φ_μ/(φ_μ + h),  L = ln(σ_c/E_p),  t = μ_r/(μ_r + 0.1),
// fitted by Bayesian ridge regression: Σ (y − ŷ)²/σ² + Σ (β − μ)²/τ² is minimised with prior
// means μ and spreads τ from the study (SPEC §3). s is the saturating form of the study's
// friction laws a + b φ/(c + d φ) (eq. 4.17: h = c/d = 29.07°, b/d = 47.3°, so ≈ 42° at 89°;
// eq. 4.18: h = 4.27°); for a modulus β2 = m of E ∝ E_p^(1−m) σ_c^m (prior 1/3 ± 0.15, the
// Hertzian value, kept when the data have no spread in σ_c/E_p). h is chosen by a 1-D search on
// the same penalised objective, with a log-normal prior around the study's value, once four
// distinct φ_μ are in the data.
//
// Correction. The trend's residuals are interpolated by a Gaussian process with a
// squared-exponential kernel of unit length in z = (φ_μ/30°, L/ln 10, ν_p/0.25, μ_r/0.1), its
// variance the residuals' mean square and its nugget σ² the noise: the pooled variance of
// replicates (same parameters, other seeds) when there are two or more degrees of freedom, else
// a typical DEM scatter (0.5°, 5 % of E, 0.02 of ν). So a verified point pulls the surrogate to
// the DEM mean there and the trend carries the physics between and beyond the data.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "calibration_objective.hpp"
#include "graincal/optimizer/calibration.hpp"

namespace graincal::optimizer::detail {

class TargetSurrogate {
  public:
    /// The most points the Gaussian-process correction interpolates (a 400² kernel solves in
    /// milliseconds; a sweep of thousands would take minutes per fit).
    static constexpr std::size_t kCorrectionPoints = 400;

    /// Fits to the measurements that report this target (failed runs and unusable fields are
    /// skipped). With no usable data the model is the prior trend. The trend uses every point;
    /// the correction at most kCorrectionPoints of them (its cost grows as their cube): those at
    /// `focusConfiningPa`, then the others, the latest first.
    TargetSurrogate(const TargetSpec& target, std::span<const Measurement> data,
                    double focusConfiningPa);

    /// The target in its own units (Pa for a modulus).
    double predict(const ParticleParameters& parameters, double confiningPa) const;

    /// β2: m for a modulus (d ln E / d ln σ_c at fixed E_p), the σ_c/E_p sensitivity otherwise.
    double stressExponent() const { return beta_[2]; }
    /// Whether the data had spread in σ_c/E_p (else β2 is its prior).
    bool stressRatioSpread() const { return stressRatioSpread_; }
    /// The smallest and largest E_p among the data.
    std::array<double, 2> modulusRangePa() const { return modulusRangePa_; }
    /// The noise level used (standard deviation, in the model variable).
    double noise() const { return std::sqrt(noiseVariance_); }
    std::size_t pointCount() const { return pointCount_; }

  private:
    struct Point {
        Eigen::Vector4d z;
        Eigen::Matrix<double, 5, 1> features;
        double y;
    };

    double modelValue(const ParticleParameters& parameters, double confiningPa) const;
    Point makePoint(const ParticleParameters& parameters, double confiningPa, double y,
                    double saturationDeg) const;

    TargetKind kind_;
    double saturationDeg_;
    double noiseVariance_;
    Eigen::Matrix<double, 5, 1> beta_;
    std::vector<Point> points_;
    std::size_t pointCount_ = 0;
    bool stressRatioSpread_ = false;
    std::array<double, 2> modulusRangePa_{0.0, 0.0};
    double signalVariance_ = 0.0;
    Eigen::VectorXd weights_;  ///< (K + σ² I)⁻¹ residuals
};

class Surrogate {
  public:
    Surrogate(std::span<const TargetSpec> targets, std::span<const Measurement> data,
              double focusConfiningPa);

    /// Every target's prediction, in target order.
    std::vector<double> predict(const ParticleParameters& parameters, double confiningPa) const;
    const TargetSurrogate& target(std::size_t index) const { return models_[index]; }

  private:
    std::vector<TargetSurrogate> models_;
};

}  // namespace graincal::optimizer::detail
