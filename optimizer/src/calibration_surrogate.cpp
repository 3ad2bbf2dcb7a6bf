#include "calibration_surrogate.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace graincal::optimizer::detail {

namespace {

using Vector5 = Eigen::Matrix<double, 5, 1>;
using Matrix5 = Eigen::Matrix<double, 5, 5>;

/// Prior of one target kind: the φ_μ saturation h, the typical replicate scatter, and the means
/// and spreads of β (1, s, L, ν_p − 0.25, t).
struct Prior {
    double saturationDeg;
    double noise;
    Vector5 mean;
    Vector5 spread;
};

Prior priorFor(TargetKind kind) {
    Prior p{};
    switch (kind) {
        case TargetKind::PeakFriction:
            // Eq. 4.17 of the study: 4.97 + 17.49 φ/(10.756 + 0.37 φ) = 4.97 + 47.3 φ/(29.07 + φ).
            p.saturationDeg = 10.756 / 0.37;
            p.noise = 0.5;
            p.mean << 4.97, 17.49 / 0.37, 0.0, 0.0, 0.0;
            p.spread << 30.0, 60.0, 2.0, 20.0, 60.0;
            break;
        case TargetKind::ResidualFriction:
            // Eq. 4.18: 5.00 + 270.4 φ/(91.5 + 21.41 φ) = 5.00 + 12.6 φ/(4.27 + φ).
            p.saturationDeg = 91.5 / 21.41;
            p.noise = 0.5;
            p.mean << 5.0, 270.404 / 21.41, 0.0, 0.0, 0.0;
            p.spread << 30.0, 60.0, 2.0, 20.0, 60.0;
            break;
        case TargetKind::Modulus:
            // ln(E/E_p) = β0 + β1 s + m ln(σ_c/E_p): the study's E_i rises ~40-fold from
            // φ_μ = 0 to 30° and little after (its Table 4.5), hence a small h.
            p.saturationDeg = 10.0;
            p.noise = 0.05;
            p.mean << 0.0, 0.0, 1.0 / 3.0, 0.0, 0.0;
            p.spread << 10.0, 10.0, 0.15, 5.0, 5.0;
            break;
        case TargetKind::Poisson:
            p.saturationDeg = 10.756 / 0.37;
            p.noise = 0.02;
            p.mean << 0.4, -0.2, 0.0, 0.0, 0.0;
            p.spread << 1.0, 1.0, 0.05, 1.0, 1.0;
            break;
    }
    return p;
}

// The log-normal prior on h: one e-fold is one standard deviation.
constexpr double kSaturationLogSpread = 1.0;
constexpr double kSaturationMinDeg = 1.0;
constexpr double kSaturationMaxDeg = 300.0;
constexpr int kSaturationGrid = 41;
// Distinct φ_μ needed before h is fitted rather than taken from the study.
constexpr std::size_t kPointsToFitSaturation = 4;
// The floor of the nugget, as a fraction of the typical scatter: keeps the kernel matrix
// well conditioned when replicates agree exactly.
constexpr double kNoiseFloorFraction = 0.2;
constexpr double kRollingScale = 0.1;

double modelVariable(TargetKind kind, double value, const ParticleParameters& p) {
    return kind == TargetKind::Modulus ? std::log(value / p.youngModulusPa) : value;
}

struct Ridge {
    Vector5 beta;
    double objective;
};

Ridge solveRidge(const std::vector<Vector5>& features, const std::vector<double>& y,
                 double noiseVariance, const Prior& prior) {
    Matrix5 a = Matrix5::Zero();
    Vector5 b = Vector5::Zero();
    for (std::size_t i = 0; i < y.size(); ++i) {
        a += features[i] * features[i].transpose() / noiseVariance;
        b += features[i] * y[i] / noiseVariance;
    }
    for (int j = 0; j < 5; ++j) {
        const double precision = 1.0 / (prior.spread[j] * prior.spread[j]);
        a(j, j) += precision;
        b[j] += precision * prior.mean[j];
    }
    Ridge r;
    r.beta = a.ldlt().solve(b);
    double objective = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double e = y[i] - features[i].dot(r.beta);
        objective += e * e / noiseVariance;
    }
    for (int j = 0; j < 5; ++j) {
        const double e = (r.beta[j] - prior.mean[j]) / prior.spread[j];
        objective += e * e;
    }
    r.objective = objective;
    return r;
}

/// Pooled within-group variance of replicates (same parameters and stress, other seeds), and
/// its degrees of freedom.
std::pair<double, int> pooledReplicateVariance(const std::vector<ParticleParameters>& parameters,
                                               const std::vector<double>& confining,
                                               const std::vector<double>& y) {
    using Key = std::tuple<double, double, double, double, double>;
    std::map<Key, std::vector<double>> groups;
    for (std::size_t i = 0; i < y.size(); ++i) {
        const ParticleParameters& p = parameters[i];
        groups[{p.frictionDeg, p.youngModulusPa, p.poissonRatio, p.rollingResistance, confining[i]}]
            .push_back(y[i]);
    }
    double sum = 0.0;
    int dof = 0;
    for (const auto& [key, values] : groups) {
        if (values.size() < 2) continue;
        double mean = 0.0;
        for (double v : values)
            mean += v;
        mean /= static_cast<double>(values.size());
        for (double v : values)
            sum += (v - mean) * (v - mean);
        dof += static_cast<int>(values.size()) - 1;
    }
    return {dof > 0 ? sum / dof : 0.0, dof};
}

}  // namespace

TargetSurrogate::Point TargetSurrogate::makePoint(const ParticleParameters& p, double confiningPa,
                                                  double y, double saturationDeg) const {
    const double friction = std::max(p.frictionDeg, 0.0);
    const double stressRatio = std::log(confiningPa / p.youngModulusPa);
    const double rolling = std::max(p.rollingResistance, 0.0);
    Point point;
    point.features << 1.0, friction / (friction + saturationDeg), stressRatio,
        p.poissonRatio - 0.25, rolling / (rolling + kRollingScale);
    point.z << p.frictionDeg / 30.0, stressRatio / std::log(10.0), p.poissonRatio / 0.25,
        p.rollingResistance / kRollingScale;
    point.y = y;
    return point;
}

TargetSurrogate::TargetSurrogate(const TargetSpec& target, std::span<const Measurement> data,
                                 double focusConfiningPa)
    : kind_(target.kind) {
    const Prior prior = priorFor(kind_);
    std::vector<ParticleParameters> parameters;
    std::vector<double> confining;
    std::vector<double> y;
    for (const Measurement& m : data) {
        const std::optional<double> value = observedValue(target, m.response);
        if (!value || !(m.request.confiningPa > 0.0) ||
            !(m.request.parameters.youngModulusPa > 0.0))
            continue;
        parameters.push_back(m.request.parameters);
        confining.push_back(m.request.confiningPa);
        y.push_back(modelVariable(kind_, *value, m.request.parameters));
    }

    if (!parameters.empty()) {
        double lowRatio = 1e300;
        double highRatio = -1e300;
        modulusRangePa_ = {1e300, 0.0};
        for (std::size_t i = 0; i < parameters.size(); ++i) {
            const double e = parameters[i].youngModulusPa;
            lowRatio = std::min(lowRatio, confining[i] / e);
            highRatio = std::max(highRatio, confining[i] / e);
            modulusRangePa_ = {std::min(modulusRangePa_[0], e), std::max(modulusRangePa_[1], e)};
        }
        // A tenth of a decade of σ_c/E_p is spread enough to see m.
        stressRatioSpread_ = highRatio > lowRatio * 1.25;
    }

    const auto [pooled, dof] = pooledReplicateVariance(parameters, confining, y);
    const double floor = kNoiseFloorFraction * prior.noise;
    noiseVariance_ = dof >= 2 ? std::max(pooled, floor * floor) : prior.noise * prior.noise;

    std::vector<double> distinctFriction;
    for (const ParticleParameters& p : parameters) {
        if (std::none_of(distinctFriction.begin(), distinctFriction.end(),
                         [&](double f) { return std::abs(f - p.frictionDeg) < 1e-9; }))
            distinctFriction.push_back(p.frictionDeg);
    }

    auto featuresFor = [&](double saturationDeg) {
        std::vector<Vector5> features;
        for (std::size_t i = 0; i < y.size(); ++i)
            features.push_back(
                makePoint(parameters[i], confining[i], y[i], saturationDeg).features);
        return features;
    };

    saturationDeg_ = prior.saturationDeg;
    Ridge best = solveRidge(featuresFor(saturationDeg_), y, noiseVariance_, prior);
    if (distinctFriction.size() >= kPointsToFitSaturation) {
        double bestObjective = std::numeric_limits<double>::infinity();
        for (int k = 0; k < kSaturationGrid; ++k) {
            const double logH = std::log(kSaturationMinDeg) +
                                (std::log(kSaturationMaxDeg) - std::log(kSaturationMinDeg)) * k /
                                    (kSaturationGrid - 1);
            const Ridge r = solveRidge(featuresFor(std::exp(logH)), y, noiseVariance_, prior);
            const double e = (logH - std::log(prior.saturationDeg)) / kSaturationLogSpread;
            if (r.objective + e * e < bestObjective) {
                bestObjective = r.objective + e * e;
                best = r;
                saturationDeg_ = std::exp(logH);
            }
        }
    }
    beta_ = best.beta;

    pointCount_ = y.size();
    std::vector<std::size_t> order(y.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = order.size() - 1 - i;  // the latest first
    std::stable_partition(order.begin(), order.end(), [&](std::size_t i) {
        return std::abs(confining[i] / focusConfiningPa - 1.0) < 1e-6;
    });
    order.resize(std::min(order.size(), kCorrectionPoints));
    for (std::size_t i : order)
        points_.push_back(makePoint(parameters[i], confining[i], y[i], saturationDeg_));
    if (points_.empty()) return;

    const auto n = static_cast<Eigen::Index>(points_.size());
    Eigen::VectorXd residuals(n);
    double meanSquare = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const Point& p = points_[static_cast<std::size_t>(i)];
        residuals[i] = p.y - p.features.dot(beta_);
        meanSquare += residuals[i] * residuals[i];
    }
    meanSquare /= static_cast<double>(n);
    signalVariance_ = std::max(meanSquare, noiseVariance_);
    Eigen::MatrixXd kernel(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index j = 0; j < n; ++j) {
            const double d2 =
                (points_[static_cast<std::size_t>(i)].z - points_[static_cast<std::size_t>(j)].z)
                    .squaredNorm();
            kernel(i, j) = signalVariance_ * std::exp(-0.5 * d2);
        }
        kernel(i, i) += noiseVariance_;
    }
    weights_ = kernel.ldlt().solve(residuals);
}

double TargetSurrogate::modelValue(const ParticleParameters& parameters, double confiningPa) const {
    const Point x = makePoint(parameters, confiningPa, 0.0, saturationDeg_);
    double value = x.features.dot(beta_);
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const double d2 = (x.z - points_[i].z).squaredNorm();
        value += weights_[static_cast<Eigen::Index>(i)] * signalVariance_ * std::exp(-0.5 * d2);
    }
    return value;
}

double TargetSurrogate::predict(const ParticleParameters& parameters, double confiningPa) const {
    const double y = modelValue(parameters, confiningPa);
    return kind_ == TargetKind::Modulus ? parameters.youngModulusPa * std::exp(y) : y;
}

Surrogate::Surrogate(std::span<const TargetSpec> targets, std::span<const Measurement> data,
                     double focusConfiningPa) {
    models_.reserve(targets.size());
    for (const TargetSpec& t : targets)
        models_.emplace_back(t, data, focusConfiningPa);
}

std::vector<double> Surrogate::predict(const ParticleParameters& parameters,
                                       double confiningPa) const {
    std::vector<double> values;
    values.reserve(models_.size());
    for (const TargetSurrogate& m : models_)
        values.push_back(m.predict(parameters, confiningPa));
    return values;
}

}  // namespace graincal::optimizer::detail
