#include "surrogate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graincal::calibration::detail {

namespace {

/// Prior of one target kind: the φ_μ saturation h, the typical replicate scatter, the typical
/// size of what the trend misses, and the means and spreads of β (1, s, L, ν_p − 0.25, t).
struct Prior {
    double saturationDeg;
    double noise;
    double correction;
    TrendFeatures mean;
    TrendFeatures spread;
    /// The prior spread of the small sample's offset γ (kriging.hpp).
    double offsetSpread;
    /// The small sample's scatter over the study size's (SPEC §4: 1.5–3° against 0.5° of peak
    /// friction, 8–30 % against 9 % of E50), as a factor on the standard deviation.
    double smallNoiseFactor;
};

// Peak and residual friction follow the same saturating law, a + b φ/(h + φ), and scatter alike
// between replicates; only the study's a, b and h differ.
Prior frictionPrior(double offsetDeg, double riseDeg, double saturationDeg) {
    Prior p{};
    p.saturationDeg = saturationDeg;
    p.noise = 0.7;
    p.correction = 1.5;
    p.mean << offsetDeg, riseDeg, 0.0, 0.0, 0.0;
    p.spread << 30.0, 60.0, 2.0, 20.0, 60.0;
    p.offsetSpread = 3.0;
    p.smallNoiseFactor = 3.0;
    return p;
}

Prior priorFor(TargetKind kind) {
    Prior p{};
    switch (kind) {
        case TargetKind::PeakFriction:
            // Eq. 4.17 of the study: 4.97 + 17.49 φ/(10.756 + 0.37 φ) = 4.97 + 47.3 φ/(29.07 + φ).
            return frictionPrior(4.97, 17.49 / 0.37, 10.756 / 0.37);
        case TargetKind::ResidualFriction:
            // Eq. 4.18: 5.00 + 270.4 φ/(91.5 + 21.41 φ) = 5.00 + 12.6 φ/(4.27 + φ).
            return frictionPrior(5.0, 270.404 / 21.41, 91.5 / 21.41);
        case TargetKind::Modulus:
        case TargetKind::OedometerModulus:
            // ln(E/E_p) = β0 + β1 s + m ln(σ_c/E_p): the study's E_i rises ~40-fold from
            // φ_μ = 0 to 30° and little after (its Table 4.5), hence a small h.
            // E_oed^ref has E50's trend: on the DEM (the study-sized dense sand at φ_μ 30°,
            // E_p 800 MPa, D_r 0.9) E_oed^ref was 15.87 ± 0.39 MPa beside E50^ref 17.85 ± 0.48
            // (SE over 3 packings), a ratio of 0.89 (ln: −0.12, well inside β0's spread) from
            // contacts of the same Hertzian law, so the same slope m about 1/3. Its scatter:
            // 4.3 % per packing there (E50's 4.7 %); 0.05 with room for looser samples.
            p.saturationDeg = 10.0;
            p.noise = kind == TargetKind::OedometerModulus ? 0.05 : 0.08;
            p.correction = 0.15;
            p.mean << 0.0, 0.0, 1.0 / 3.0, 0.0, 0.0;
            p.spread << 10.0, 10.0, 0.15, 5.0, 5.0;
            p.offsetSpread = 0.3;
            p.smallNoiseFactor = 2.0;
            break;
        case TargetKind::Poisson:
            p.saturationDeg = 10.756 / 0.37;
            p.noise = 0.04;
            p.correction = 0.03;
            p.mean << 0.4, -0.2, 0.0, 0.0, 0.0;
            p.spread << 1.0, 1.0, 0.05, 1.0, 1.0;
            p.offsetSpread = 0.05;
            p.smallNoiseFactor = 1.5;
            break;
        case TargetKind::Dilatancy:
            // ψ = β0 + β1 s + β2 L + … in degrees, with the peak's saturation h: Bolton's
            // ψ ≈ (φ_peak − φ_cv)/0.8 on the study's eq. 4.17 (peak) and 4.18 (residual, as φ_cv)
            // gives ψ ≈ 0 at φ_μ = 0 and 16.2° at 30° (s = 0.51), hence β1 ≈ 32°; the soil report
            // on the study-sized dense sample (φ_μ 30°, E_p 800 MPa, D_r 0.9) measured
            // 15.5 ± 0.5° (SE, 3 packings). Softer grains (L up) and rolling resistance act as on
            // friction, signs unknown to the prior: the spreads are friction's, weak. Its scatter
            // between study packings: SD ≈ 0.9° (that report's SE × √3); the small sample has a
            // quarter of the grains, twice the SD.
            p.saturationDeg = 10.756 / 0.37;
            p.noise = 0.9;
            p.correction = 1.5;
            p.mean << 0.0, 32.0, 0.0, 0.0, 0.0;
            p.spread << 30.0, 60.0, 2.0, 20.0, 60.0;
            p.offsetSpread = 3.0;
            p.smallNoiseFactor = 2.0;
            break;
        case TargetKind::StressExponent:
            // m = β0 + β1 s + β2 L + …: Hertz's 1/3 in the elastic range, more where sliding
            // contacts and a rebuilding network add to the stiffening (the study's E_i over its
            // stresses: about 0.3–0.5). The paired ratio cancels most of the packing's own
            // stiffness: about 0.05 between packings at σ2 = 2 p_ref (9 % of E50 per packing,
            // most of it shared by the seed's two runs). β0 is broad: L ≈ −7 to −14 over the
            // default bounds, and β2 is the drift of m with it.
            p.saturationDeg = 10.0;
            p.noise = 0.05;
            p.correction = 0.05;
            p.mean << 1.0 / 3.0, 0.05, 0.0, 0.0, 0.0;
            p.spread << 0.5, 0.3, 0.05, 0.3, 0.3;
            p.offsetSpread = 0.1;
            p.smallNoiseFactor = 2.0;
            break;
    }
    return p;
}

// Pseudo degrees of freedom of the noise prior: half a replicate pair's worth, so that the first
// replicated point (two degrees of freedom) already weighs four times the guess.
constexpr double kNoisePriorDegrees = 0.5;
// Pseudo degrees of freedom of the overall scale's prior (kriging.hpp): the noise model and σ_f
// are believed about as much as four runs' worth; the data soon decide.
constexpr double kScaleDegrees = 4.0;
// A floor on V(x), as a fraction of the typical variance: keeps C well conditioned when
// replicates agree exactly.
constexpr double kNoiseFloorFraction = 1e-6;
// Log-normal hyperpriors: h around the study's value (one e-fold per standard deviation), σ_f
// around the prior's correction (one e-fold), ℓ around 1 (half an e-fold).
constexpr double kSaturationLogSpread = 1.0;
constexpr double kCorrectionLogSpread = 1.0;
constexpr double kLengthLogSpread = 0.5;
constexpr double kSaturationMinDeg = 1.0;
constexpr double kSaturationMaxDeg = 300.0;
constexpr int kSaturationGrid = 41;
constexpr int kCorrectionGrid = 11;  // σ_f = correction · e^{(k − 5)/2}, k = 0..10
// Down to a quarter: a response that flattens within 10° of φ_μ (peak friction above ~35° on a
// small sample) is a short-range departure from any saturating trend.
constexpr double kLengths[] = {0.25, 0.35, 0.5, 0.71, 1.0, 1.41, 2.0};
// The packing's share of a run's scatter (ρ), flat prior over the grid.
constexpr double kPackingShares[] = {0.0, 0.25, 0.5, 0.7, 0.85};
// The small sample's link (kriging.hpp): λ on a grid with a log-normal prior around 1 (a fifth
// of an e-fold: λ between 0.67 and 1.5 at two standard deviations, so with few study runs the
// small runs are read as the same response), σ_d around the prior's correction (one e-fold),
// ℓ_d as ℓ.
constexpr double kLinkScales[] = {0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.25};
constexpr double kLinkLogSpread = 0.2;
constexpr int kBiasGrid = 7;  // σ_d = correction · e^{(k − 3)/2}, k = 0..6
// Distinct φ_μ needed before h is fitted rather than taken from the study.
constexpr std::size_t kPointsToFitSaturation = 4;
constexpr double kRollingScale = 0.1;

double square(double x) {
    return x * x;
}

}  // namespace

double typicalReplicateVariance(TargetKind kind) {
    return square(priorFor(kind).noise);
}

TrendFeatures TargetSurrogate::features(const ParticleParameters& p, double confiningPa,
                                        double saturationDeg, bool small, double linkScale) const {
    const double friction = std::max(p.frictionDeg, 0.0);
    const double rolling = std::max(p.rollingResistance, 0.0);
    TrendFeatures f;
    f << 1.0, friction / (friction + saturationDeg), std::log(confiningPa / p.youngModulusPa),
        p.poissonRatio - 0.25, rolling / (rolling + kRollingScale);
    if (small) f *= linkScale;
    return f;
}

TargetSurrogate::TargetSurrogate(const TargetSpec& target, std::span<const Measurement> data,
                                 double focusConfiningPa, const ModelHyperparameters* reuse,
                                 std::span<const Measurement> small)
    : kind_(target.kind) {
    const Prior prior = priorFor(kind_);
    saturationDeg_ = prior.saturationDeg;
    signalVariance_ = square(prior.correction);
    link_ = {1.0, square(prior.offsetSpread), square(prior.correction), 1.0};
    double share = 0.0;

    // Each fidelity's points, grouped by parameters and stress; the study size's then the small
    // sample's, each the focus stress first, then the latest first.
    struct Group {
        MeasuredPoint point;
        ReplicateGroup replicates;
        bool small = false;
    };
    std::vector<Group> groups;
    for (const bool isSmall : {false, true}) {
        std::vector<MeasuredPoint> points = groupByPoint(target, isSmall ? small : data);
        std::stable_sort(
            points.begin(), points.end(), [&](const MeasuredPoint& a, const MeasuredPoint& b) {
                const bool aFocus = std::abs(a.confiningPa / focusConfiningPa - 1.0) < 1e-6;
                const bool bFocus = std::abs(b.confiningPa / focusConfiningPa - 1.0) < 1e-6;
                if (aFocus != bFocus) return aFocus;
                return a.latest > b.latest;
            });
        for (MeasuredPoint& g : points) {
            (isSmall ? smallPointCount_ : pointCount_) += g.values.size();
            const ReplicateGroup r = summarise(g);
            groups.push_back({std::move(g), r, isSmall});
        }
    }

    if (!groups.empty()) {
        double lowRatio = std::numeric_limits<double>::infinity();
        double highRatio = 0.0;
        modulusRangePa_ = {std::numeric_limits<double>::infinity(), 0.0};
        for (const Group& group : groups) {
            const MeasuredPoint& g = group.point;
            const double e = g.parameters.youngModulusPa;
            lowRatio = std::min(lowRatio, g.confiningPa / e);
            highRatio = std::max(highRatio, g.confiningPa / e);
            modulusRangePa_ = {std::min(modulusRangePa_[0], e), std::max(modulusRangePa_[1], e)};
        }
        // A tenth of a decade of σ_c/E_p is spread enough to see m.
        stressRatioSpread_ = highRatio > lowRatio * 1.25;
    }

    // Each fidelity's own scatter (a packing of the small sample scatters more).
    std::vector<ReplicateGroup> studyReplicates;
    std::vector<ReplicateGroup> smallReplicates;
    for (const Group& g : groups)
        (g.small ? smallReplicates : studyReplicates).push_back(g.replicates);
    noise_ = NoiseModel(studyReplicates, square(prior.noise), kNoisePriorDegrees);
    smallNoise_ = NoiseModel(smallReplicates, square(prior.noise * prior.smallNoiseFactor),
                             kNoisePriorDegrees);
    const double noiseFloor = kNoiseFloorFraction * square(prior.noise);

    // Packings by seed and fidelity, in order of first appearance.
    for (const Group& g : groups) {
        for (const std::uint64_t seed : g.point.seeds)
            packingOf(seed, g.small);
    }
    const bool anySmall = smallPointCount_ > 0;

    auto pointsFor = [&](double saturationDeg, double packingShare, double linkScale,
                         std::size_t limit) {
        std::vector<KrigingPoint> points;
        // The study size's runs first: they are what the answer is about.
        for (std::size_t k = 0; k < groups.size() && points.size() < limit; ++k) {
            const Group& group = groups[k];
            const MeasuredPoint& g = group.point;
            const double v = std::max(
                (group.small ? smallNoise_ : noise_).variance(group.replicates.z), noiseFloor);
            for (std::size_t r = 0; r < g.values.size() && points.size() < limit; ++r) {
                KrigingPoint p;
                p.z = group.replicates.z;
                p.small = group.small;
                p.f = features(g.parameters, g.confiningPa, saturationDeg, group.small, linkScale);
                p.mean = g.values[r];
                p.meanVariance = (1.0 - packingShare) * v;
                p.packing = packingIndex(g.seeds[r], group.small);
                p.packingDeviation = std::sqrt(packingShare * v);
                points.push_back(p);
            }
        }
        return points;
    };
    const TrendFeatures trendVariance = prior.spread.cwiseProduct(prior.spread);
    auto score = [&](double saturationDeg, double correction, double length, double packingShare,
                     const FidelityLink& link) {
        const Kriging k(pointsFor(saturationDeg, packingShare, link.scale, kHyperparameterPoints),
                        prior.mean, trendVariance, square(correction), length, kScaleDegrees, link);
        double s =
            k.logMarginalLikelihood() -
            0.5 * square(std::log(saturationDeg / prior.saturationDeg) / kSaturationLogSpread) -
            0.5 * square(std::log(correction / prior.correction) / kCorrectionLogSpread) -
            0.5 * square(std::log(length) / kLengthLogSpread);
        if (anySmall)
            s -= 0.5 * square(std::log(link.scale) / kLinkLogSpread) +
                 0.5 * square(0.5 * std::log(link.biasVariance / square(prior.correction)) /
                              kCorrectionLogSpread) +
                 0.5 * square(std::log(link.biasLength) / kLengthLogSpread);
        return s;
    };

    std::vector<double> distinctFriction;
    for (const Group& g : groups) {
        if (std::none_of(distinctFriction.begin(), distinctFriction.end(), [&](double f) {
                return std::abs(f - g.point.parameters.frictionDeg) < 1e-9;
            }))
            distinctFriction.push_back(g.point.parameters.frictionDeg);
    }
    const bool fitSaturation = distinctFriction.size() >= kPointsToFitSaturation;
    auto chooseSaturation = [&] {
        if (!fitSaturation) return;
        double best = -std::numeric_limits<double>::infinity();
        for (int k = 0; k < kSaturationGrid; ++k) {
            const double h = kSaturationMinDeg * std::pow(kSaturationMaxDeg / kSaturationMinDeg,
                                                          double(k) / (kSaturationGrid - 1));
            const double s = score(h, std::sqrt(signalVariance_), length_, share, link_);
            if (s > best) {
                best = s;
                saturationDeg_ = h;
            }
        }
    };
    auto chooseCorrection = [&] {
        double best = -std::numeric_limits<double>::infinity();
        for (int k = 0; k < kCorrectionGrid; ++k) {
            const double correction = prior.correction * std::exp(0.5 * (k - kCorrectionGrid / 2));
            for (const double length : kLengths) {
                const double s = score(saturationDeg_, correction, length, share, link_);
                if (s > best) {
                    best = s;
                    signalVariance_ = square(correction);
                    length_ = length;
                }
            }
        }
    };
    auto chooseShare = [&] {
        // The packing effect is seen only where one packing ran at two points or more.
        if (packings_.size() >= pointCount_ + smallPointCount_) return;
        double best = -std::numeric_limits<double>::infinity();
        for (const double rho : kPackingShares) {
            const double s = score(saturationDeg_, std::sqrt(signalVariance_), length_, rho, link_);
            if (s > best) {
                best = s;
                share = rho;
            }
        }
    };
    auto chooseLink = [&] {
        if (!anySmall) return;
        double best = -std::numeric_limits<double>::infinity();
        FidelityLink chosen = link_;
        for (const double lambda : kLinkScales) {
            FidelityLink l = link_;
            l.scale = lambda;
            const double s = score(saturationDeg_, std::sqrt(signalVariance_), length_, share, l);
            if (s > best) {
                best = s;
                chosen = l;
            }
        }
        link_ = chosen;
        for (int k = 0; k < kBiasGrid; ++k) {
            for (const double length : kLengths) {
                FidelityLink l = link_;
                l.biasVariance = square(prior.correction * std::exp(0.5 * (k - kBiasGrid / 2)));
                l.biasLength = length;
                const double s =
                    score(saturationDeg_, std::sqrt(signalVariance_), length_, share, l);
                if (s > best) {
                    best = s;
                    chosen = l;
                }
            }
        }
        link_ = chosen;
    };
    if (reuse && reuse->fittedOn > 0) {
        saturationDeg_ = reuse->saturationDeg;
        signalVariance_ = reuse->signalVariance;
        length_ = reuse->length;
        share = reuse->packingShare;
        link_ = reuse->link;
        hyper_ = *reuse;
    } else if (!groups.empty()) {
        chooseSaturation();
        chooseCorrection();
        chooseShare();
        chooseLink();
        chooseSaturation();
        chooseCorrection();
        chooseLink();
        hyper_ = {saturationDeg_, signalVariance_, length_,
                  share,          link_,           pointCount_ + smallPointCount_};
    } else {
        hyper_ = {saturationDeg_, signalVariance_, length_, share, link_, 0};
    }
    kriging_ = Kriging(pointsFor(saturationDeg_, share, link_.scale, kModelPoints), prior.mean,
                       trendVariance, signalVariance_, length_,
                       groups.empty() ? 0.0 : kScaleDegrees, link_);
}

int TargetSurrogate::packingOf(std::uint64_t seed, bool small) {
    const int known = packingIndex(seed, small);
    if (known >= 0) return known;
    packings_.push_back({seed, small});
    return static_cast<int>(packings_.size() - 1);
}

int TargetSurrogate::packingIndex(std::uint64_t seed, bool small) const {
    for (std::size_t i = 0; i < packings_.size(); ++i) {
        if (packings_[i].first == seed && packings_[i].second == small) return static_cast<int>(i);
    }
    return -1;
}

KrigingRun TargetSurrogate::prospectiveRun(const ParticleParameters& parameters, double confiningPa,
                                           std::uint64_t seed, bool small) const {
    KrigingRun run;
    run.z = surrogateLocation(parameters, confiningPa);
    run.small = small;
    run.f = features(parameters, confiningPa, saturationDeg_, small, link_.scale);
    const double v = (small ? smallNoise_ : noise_).variance(run.z);
    run.packing = packingIndex(seed, small);
    run.packingDeviation = std::sqrt(hyper_.packingShare * v);
    run.noiseVariance = (1.0 - hyper_.packingShare) * v;
    return run;
}

KrigingPrediction TargetSurrogate::posterior(const ParticleParameters& parameters,
                                             double confiningPa) const {
    return kriging_.predict(surrogateLocation(parameters, confiningPa),
                            features(parameters, confiningPa, saturationDeg_));
}

double TargetSurrogate::predict(const ParticleParameters& parameters, double confiningPa) const {
    const double y = kriging_
                         .predict(surrogateLocation(parameters, confiningPa),
                                  features(parameters, confiningPa, saturationDeg_), false)
                         .mean;
    return isModulus(kind_) ? parameters.youngModulusPa * std::exp(y) : y;
}

double TargetSurrogate::replicateVariance(const ParticleParameters& parameters,
                                          double confiningPa) const {
    return noise_.variance(surrogateLocation(parameters, confiningPa));
}

PooledVariance TargetSurrogate::pooledScatter(const ParticleParameters& parameters,
                                              double confiningPa) const {
    return noise_.pooled(surrogateLocation(parameters, confiningPa));
}

Surrogate::Surrogate(std::span<const TargetSpec> targets, std::span<const Measurement> data,
                     double focusConfiningPa, std::span<const ModelHyperparameters> reuse,
                     std::span<const Measurement> small) {
    models_.reserve(targets.size());
    for (std::size_t t = 0; t < targets.size(); ++t)
        models_.emplace_back(targets[t], data, focusConfiningPa,
                             t < reuse.size() ? &reuse[t] : nullptr, small);
}

std::vector<double> Surrogate::predict(const ParticleParameters& parameters,
                                       double confiningPa) const {
    std::vector<double> values;
    values.reserve(models_.size());
    for (const TargetSurrogate& m : models_)
        values.push_back(m.predict(parameters, confiningPa));
    return values;
}

}  // namespace graincal::calibration::detail
