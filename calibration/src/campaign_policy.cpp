// The campaign's policy (campaign.hpp): when a verified point is settled and the loop may stop,
// how many more packings a point deserves, which verification is the best answer, which
// targets to give up when they conflict, and the other end of a trade-off to verify next.

#include "graincal/calibration/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "campaign.hpp"

namespace graincal::optimizer {

namespace detail {

bool Campaign::settledWithin(const Verification& v, bool keptOnly) const {
    if (!std::isfinite(v.error)) return false;
    const std::vector<TargetVerdict> verdicts = judge(v);
    bool any = false;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (!calibrated(keptOnly ? judged_[t] : targets_[t])) continue;
        if (verdicts[t].settled != Settlement::Within) return false;
        any = true;
    }
    return any;
}

std::vector<TargetVerdict> Campaign::judge(const Verification& v) const {
    std::vector<TargetVerdict> verdicts;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        const NoiseModel scatter(targets_[t], data_);
        verdicts.push_back(judgeTarget(targets_[t], v.mean[t], v.count[t],
                                       scatter.pooled(surrogateLocation(v.parameters, reference())),
                                       typicalReplicateVariance(targets_[t].kind), kVerdictLevel));
    }
    return verdicts;
}

int Campaign::packingsToAdd(const Verification& v) const {
    if (!std::isfinite(v.error) || remainingRuns() <= 0) return 0;
    const std::vector<TargetVerdict> verdicts = judge(v);
    int needed = 0;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (!calibrated(judged_[t])) continue;
        if (verdicts[t].settled == Settlement::Outside) return 0;
        if (verdicts[t].settled != Settlement::Unsettled) continue;
        // A mean on the tolerance's edge: no number settles it there, but more packings move
        // the mean.
        needed =
            std::max(needed, verdicts[t].replicatesToSettle < 0 ? std::numeric_limits<int>::max()
                                                                : verdicts[t].replicatesToSettle);
    }
    if (needed == 0) return 0;
    const int runs = *std::min_element(v.count.begin(), v.count.end());
    // Blocks of `replicates` first (the mean of three packings is too rough to say how many
    // would settle it), then at once as many as would settle every target if the budget has
    // them.
    if (runs < kMaxReplicateBlocks * request_.budget.replicates)
        return std::min(request_.budget.replicates, remainingRuns());
    if (needed == std::numeric_limits<int>::max() || needed - runs > remainingRuns()) return 0;
    return needed - runs;
}

std::optional<std::size_t> Campaign::settledOn(const Surrogate& surrogate,
                                               const ParticleParameters& answer) const {
    const std::vector<double> next = surrogate.predict(answer, reference());
    for (std::size_t i = 0; i < verifications_.size(); ++i) {
        const Verification& v = verifications_[i];
        const std::vector<double> there = surrogate.predict(v.parameters, reference());
        bool close = true;
        for (std::size_t t = 0; t < targets_.size(); ++t) {
            if (!calibrated(judged_[t])) continue;
            const double change =
                targets_[t].kind == TargetKind::Modulus
                    ? std::abs(std::log(next[t] / there[t])) / std::log1p(targets_[t].tolerance)
                    : std::abs(next[t] - there[t]) / targets_[t].tolerance;
            close = close && change < kSettledFraction;
        }
        if (close) return i;
    }
    return std::nullopt;
}

double Campaign::score(const Verification& v) const {
    double sum = 0.0;
    double weights = 0.0;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (!calibrated(targets_[t])) continue;
        if (!std::isfinite(v.mean[t])) {
            if (relaxed_[t]) continue;
            return std::numeric_limits<double>::infinity();
        }
        const double e = normalisedError(targets_[t], v.mean[t]);
        sum += searchWeights_[t] * e * e;
        weights += searchWeights_[t];
    }
    return weights > 0.0 ? std::sqrt(sum / weights) : std::numeric_limits<double>::infinity();
}

bool Campaign::better(const Verification& v, const Verification& w) const {
    auto full = [this](const Verification& x) {
        return !x.count.empty() &&
               *std::min_element(x.count.begin(), x.count.end()) >= request_.budget.replicates;
    };
    if (full(v) != full(w)) return full(v);
    return score(v) < score(w);
}

void Campaign::consider(std::size_t index) {
    const Verification& v = verifications_[index];
    if (!std::isfinite(v.error)) return;
    if (!best_ || better(v, verifications_[*best_])) best_ = index;
}

void Campaign::setRelaxed(std::vector<bool> relaxed) {
    relaxed_ = std::move(relaxed);
    searchWeights_ = weights_;
    judged_ = targets_;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (!relaxed_[t]) continue;
        searchWeights_[t] *= kRelaxedWeight;
        judged_[t].weight = 0.0;
    }
    best_.reset();
    for (std::size_t i = 0; i < verifications_.size(); ++i)
        consider(i);
}

bool Campaign::anyRelaxed() const {
    return std::find(relaxed_.begin(), relaxed_.end(), true) != relaxed_.end();
}

double Campaign::conflictMargin(std::size_t t, const ParticleParameters& at) const {
    const TargetSpec& spec = targets_[t];
    const double scale =
        spec.kind == TargetKind::Modulus ? std::log1p(spec.tolerance) : spec.tolerance;
    const PooledVariance pooled =
        NoiseModel(spec, data_).pooled(surrogateLocation(at, reference()));
    const double scatter = std::sqrt(
        pooled.degreesOfFreedom >= 1.0 ? pooled.variance : typicalReplicateVariance(spec.kind));
    return 1.0 + kConflictStandardErrors * scatter /
                     (scale * std::sqrt(static_cast<double>(request_.budget.replicates)));
}

std::optional<Campaign::GivingUp> Campaign::giveUpFewest(
    const Surrogate& surrogate, const std::vector<std::size_t>& candidates, bool keepOne,
    const std::vector<ParticleParameters>& starts,
    const std::function<bool(const SurrogateAnswer&, const std::vector<bool>&)>& accept) const {
    const std::size_t n = candidates.size();
    if (n == 0 || n > 8) return std::nullopt;
    // Subsets to give up, in the order they are tried: fewer targets first, then the least
    // weight given up, then the ones a geotechnical calibration holds least dear (the later in
    // target order: ν before E before residual before peak friction).
    auto cost = [&](unsigned mask) {
        int count = 0;
        double weight = 0.0;
        unsigned dearness = 0;
        for (std::size_t k = 0; k < n; ++k) {
            if (!(mask & (1u << k))) continue;
            ++count;
            weight += weights_[candidates[k]];
            dearness += 1u << (n - 1 - k);
        }
        return std::tuple(count, weight, dearness);
    };
    std::vector<unsigned> masks;
    const unsigned all = (1u << n) - 1;
    for (unsigned mask = 1; mask <= all; ++mask) {
        if (!(keepOne && mask == all)) masks.push_back(mask);
    }
    std::sort(masks.begin(), masks.end(),
              [&](unsigned x, unsigned y) { return cost(x) < cost(y); });
    for (const unsigned mask : masks) {
        std::vector<bool> givenUp(targets_.size(), false);
        std::vector<double> weights = weights_;
        for (std::size_t k = 0; k < n; ++k) {
            if (!(mask & (1u << k))) continue;
            givenUp[candidates[k]] = true;
            weights[candidates[k]] *= kRelaxedWeight;
        }
        SurrogateAnswer answer =
            searchAnswer(surrogate, targets_, weights, space_, reference(), starts);
        if (accept(answer, givenUp)) return GivingUp{std::move(answer), std::move(givenUp)};
    }
    return std::nullopt;
}

bool Campaign::meetsTheRest(const SurrogateAnswer& answer, const std::vector<bool>& givenUp) const {
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (!calibrated(targets_[t]) || givenUp[t]) continue;
        if (std::abs(normalisedError(targets_[t], answer.predicted[t])) > 1.0) return false;
    }
    return true;
}

void Campaign::relaxConflictingTargets(const Surrogate& surrogate, SurrogateAnswer& answer) {
    // A target beyond the reach of the bounds by more than kFarOutOfReach tolerances sits on the
    // linear tail of ρ, whose constant pull still drags the reachable targets out of tolerance
    // wherever it shares a parameter with them (E50 rises with φ_μ as peak friction does). It is
    // given up, so that the answer meets the others and takes it only as close as they allow.
    // Targets nearer their reach keep their weight: the surrogate may yet be wrong about them.
    const std::vector<TargetRange> ranges = reachableRanges(surrogate);
    std::vector<bool> farOut(targets_.size(), false);
    bool anyFarOut = false;
    bool anyReachable = false;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (!calibrated(targets_[t])) continue;
        const TargetSpec& spec = targets_[t];
        const double nearest = spec.value > ranges[t].max ? ranges[t].max : ranges[t].min;
        farOut[t] = !(spec.value >= ranges[t].min && spec.value <= ranges[t].max) &&
                    std::abs(normalisedError(spec, nearest)) > kFarOutOfReach;
        anyFarOut = anyFarOut || farOut[t];
        anyReachable = anyReachable || !farOut[t];
    }
    if (anyFarOut && anyReachable) {
        std::vector<double> weights = weights_;
        for (std::size_t t = 0; t < targets_.size(); ++t) {
            if (farOut[t]) weights[t] *= kRelaxedWeight;
        }
        SurrogateAnswer candidate =
            searchAnswer(surrogate, targets_, weights, space_, reference(), searchStarts());
        if (meetsTheRest(candidate, farOut)) {
            setRelaxed(farOut);
            answer = std::move(candidate);
            return;
        }
    }

    std::vector<std::size_t> candidates;
    bool conflict = false;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (!calibrated(targets_[t])) continue;
        candidates.push_back(t);
        conflict = conflict || std::abs(normalisedError(targets_[t], answer.predicted[t])) >
                                   conflictMargin(t, answer.parameters);
    }
    std::optional<GivingUp> relaxed;
    if (conflict && candidates.size() >= 2) {
        // Worth it only when the compromise traded a kept target and this answer meets them
        // all.
        relaxed = giveUpFewest(
            surrogate, candidates, true, searchStarts(),
            [&](const SurrogateAnswer& candidate, const std::vector<bool>& givenUp) {
                return meetsTheRest(candidate, givenUp) && !meetsTheRest(answer, givenUp);
            });
    }
    if (!relaxed) {
        setRelaxed(std::vector<bool>(targets_.size(), false));
        return;
    }
    setRelaxed(relaxed->givenUp);
    answer = std::move(relaxed->answer);
}

std::optional<SurrogateAnswer> Campaign::otherEndOfTradeOff(const Surrogate& surrogate,
                                                            const Verification& there) {
    std::vector<std::size_t> met;
    bool missed = false;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (!calibrated(targets_[t])) continue;
        if (withinTolerance(targets_[t], there.mean[t])) {
            met.push_back(t);
        } else {
            missed = true;
        }
    }
    if (!missed) return std::nullopt;
    // The fewest of the targets met there to give up so that the surrogate meets the missed
    // ones with the rest.
    std::optional<GivingUp> other =
        giveUpFewest(surrogate, met, false, {},
                     [&](const SurrogateAnswer& candidate, const std::vector<bool>& givenUp) {
                         return !sameParameters(candidate.parameters, there.parameters) &&
                                meetsTheRest(candidate, givenUp);
                     });
    if (!other) return std::nullopt;
    return std::move(other->answer);
}

}  // namespace detail

}  // namespace graincal::optimizer
