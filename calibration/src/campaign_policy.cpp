// The campaign's policy (campaign.hpp): when the answer is settled and the loop may stop (the
// model's verdict, checked by the DEM runs at the answer), which verification is the best
// answer, which targets to give up when they conflict, and the other end of a trade-off to
// verify next. Where the next runs go is allocation.cpp.

#include "graincal/calibration/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "campaign.hpp"
#include "statistics.hpp"

namespace graincal::calibration {

namespace detail {

namespace {

double square(double x) {
    return x * x;
}

}  // namespace

double Campaign::targetLevel(bool keptOnly) const {
    int count = 0;
    for (std::size_t t = 0; t < targets_.size(); ++t)
        count += calibrated(keptOnly ? judged_[t] : targets_[t]) ? 1 : 0;
    return 1.0 - (1.0 - kVerdictLevel) / std::max(1, count);
}

double Campaign::probabilityWithin(std::size_t t, const ParticleParameters& p) const {
    const KrigingPrediction post = model_->target(t).posterior(p, reference());
    const auto [low, high] = toleranceBand(targets_[t], p);
    return probabilityBetween(post, low, high);
}

bool Campaign::settledWithin(const Verification& v, bool keptOnly) const {
    if (!std::isfinite(v.error)) return false;
    const std::vector<TargetVerdict> verdicts = judge(v);
    bool any = false;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (!calibrated(keptOnly ? judged_[t] : targets_[t])) continue;
        if (verdicts[t].settled != Settlement::Within) return false;
        if (keptOnly && relaxed_[t]) continue;
        any = true;
    }
    return any;
}

std::vector<TargetVerdict> Campaign::judge(const Verification& v) const {
    // Judged against the level of every calibrated target: a target given up is still judged
    // (and reported) as the others are.
    const double level = targetLevel(false);
    std::vector<TargetVerdict> verdicts;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        const TargetSurrogate& model = model_->target(t);
        ModelJudgement j;
        j.posterior = model.posterior(v.parameters, reference());
        j.band = toleranceBand(targets_[t], v.parameters);
        j.replicateVariance =
            model.replicateVariance(v.parameters, reference()) * square(model.scale());
        j.demMean = v.mean[t];
        j.demCount = v.count[t];
        j.replicates = request_.budget.replicates;
        verdicts.push_back(judgeByModel(targets_[t], j, level));
        verdicts.back().expected = responseValue(targets_[t], j.posterior.mean, v.parameters);
    }
    return verdicts;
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
    const double scale = isModulus(spec.kind) ? std::log1p(spec.tolerance) : spec.tolerance;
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

namespace {

// The other definitions of a target's quantity, each with the request field that asks for it.
std::vector<std::pair<TargetSpec, std::string>> otherDefinitions(const TargetSpec& target) {
    std::vector<std::pair<TargetSpec, std::string>> out;
    const auto each = [&](const auto& all, auto TargetSpec::*member, const char* field) {
        for (const auto definition : all) {
            if (definition == target.*member) continue;
            TargetSpec other = target;
            other.*member = definition;
            out.emplace_back(other, std::string(field) + " " + std::string(toString(definition)));
        }
    };
    switch (target.kind) {
        case TargetKind::PeakFriction: {
            // The residual is another quantity, with a target of its own.
            constexpr FrictionDefinition peaks[] = {FrictionDefinition::MeasuredPeak,
                                                    FrictionDefinition::FittedPeak};
            each(peaks, &TargetSpec::friction, "friction_definition");
            break;
        }
        case TargetKind::ResidualFriction:
            break;
        case TargetKind::Modulus:
            each(kModulusDefinitions, &TargetSpec::modulus, "E_definition");
            break;
        case TargetKind::Poisson:
            each(kPoissonDefinitions, &TargetSpec::poisson, "poisson_definition");
            break;
        case TargetKind::Dilatancy:
            break;
        case TargetKind::StressExponent:
        case TargetKind::OedometerModulus:
            break;
    }
    return out;
}

}  // namespace

std::optional<UnmeasuredDefinition> Campaign::unmeasuredDefinition() const {
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        // m is measured wherever E50 is at both stresses (E50's own check): a reference run
        // without its twin (an earlier calibration's) is not a hole in m's definition; nor is
        // one without its oedometer twin in E_oed^ref's.
        if (!calibrated(targets_[t]) || targets_[t].kind == TargetKind::StressExponent ||
            targets_[t].kind == TargetKind::OedometerModulus)
            continue;
        UnmeasuredDefinition found;
        found.target = t;
        const auto others = otherDefinitions(targets_[t]);
        std::vector<int> measured(others.size(), 0);
        for (const Measurement& m : data_) {
            // Runs at another stress and failed runs say nothing of the definition.
            if (!m.response.ok || !atReference(m.request)) continue;
            ++found.runs;
            if (!observedValue(targets_[t], m.response)) ++found.missing;
            for (std::size_t o = 0; o < others.size(); ++o)
                if (observedValue(others[o].first, m.response)) ++measured[o];
        }
        if (found.runs < kUnmeasuredRuns || found.missing < kUnmeasuredShare * found.runs) continue;
        for (std::size_t o = 0; o < others.size(); ++o)
            found.alternatives.push_back(
                {others[o].second, describeTarget(others[o].first), measured[o]});
        std::stable_sort(found.alternatives.begin(), found.alternatives.end(),
                         [](const auto& a, const auto& b) { return a.measured > b.measured; });
        return found;
    }
    return std::nullopt;
}

}  // namespace detail

}  // namespace graincal::calibration
