// calibrate(): the campaign's loop of initial design, then model, search and one batch of DEM
// runs at a time, until the answer converges, settles, runs out of budget or is cancelled. What
// it decides on the way — when to stop and which targets to give up — is its policy
// (campaign_policy.cpp), where the runs go is allocation.cpp; the models and searches it drives are
// in surrogate.cpp, search.cpp and objective.cpp; its dealings with the laboratory in
// measurements.cpp; the result and its words in verdict.cpp and explanation.cpp.

#include "graincal/calibration/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "campaign.hpp"

namespace graincal::calibration {

namespace detail {

Campaign::Campaign(const CalibrationRequest& request, MeasurementSource& laboratory,
                   const std::function<void(const CalibrationProgress&)>& progress,
                   const std::function<bool()>& cancelled)
    : request_(request),
      laboratory_(laboratory),
      progress_(progress),
      cancelled_(cancelled),
      start_(std::chrono::steady_clock::now()),
      targets_(targetSpecs(request)),
      space_(request.bounds) {
    for (const TargetSpec& t : targets_)
        weights_.push_back(t.weight);
    setRelaxed(std::vector<bool>(targets_.size(), false));
    lowFidelity_ = request_.budget.lowFidelity && laboratory_.offersSmallSample();
    for (Measurement& m : laboratory_.known()) {
        if (m.request.test == MeasurementTest::Oedometer) {
            if (pairsOedometer()) oedometerData_.push_back(std::move(m));
        } else if (m.request.fidelity == Fidelity::Study) {
            ++studySpend_.known;
            data_.push_back(std::move(m));
        } else if (lowFidelity_) {
            ++smallSpend_.known;
            smallData_.push_back(std::move(m));
        }
    }
    pairStresses(data_);
    pairStresses(smallData_);
    pairOedometers(data_);
    pairOedometers(smallData_);
}

// The laboratory's ratio of grains × steps, not the seconds measured: the runs chosen (and so the
// answer) would otherwise depend on the machine's load, and the same request would not give the
// same answer on ranks and alone, or again. On the DEM the two agree: at φ_μ 60°, E_p 3 GPa,
// D_r 0.9, a 25 × 50 mm run took 0.25 of a 50 × 100 mm run's seconds (9.3 s against 38 s, the
// mean of six packings each).
double Campaign::smallCostRatio() const {
    return laboratory_.smallSampleCostRatio();
}

void Campaign::report(const std::string& phase) const {
    if (!progress_) return;
    CalibrationProgress p;
    p.phase = phase;
    p.runsDone = runsUsed_;
    p.bestError = best_ ? verifications_[*best_].error : -1.0;
    p.iteration = iterations_;
    progress_(p);
}

void Campaign::refit() {
    // Choosing the hyperparameters costs a few hundred factorisations; between choices the
    // model is refitted on the same ones, so one run at a time stays cheap.
    std::size_t runs = 0;
    for (const auto* held : {&data_, &smallData_}) {
        for (const Measurement& m : *held)
            runs += m.response.ok ? 1 : 0;
    }
    const bool choose = hyperparameters_.empty() ||
                        static_cast<double>(runs) >=
                            1.25 * static_cast<double>(hyperparameters_.front().fittedOn) + 1.0;
    model_.emplace(targets_, data_, reference(),
                   choose ? std::span<const ModelHyperparameters>{}
                          : std::span<const ModelHyperparameters>(hyperparameters_),
                   smallData_);
    if (choose) {
        hyperparameters_.clear();
        for (std::size_t t = 0; t < model_->size(); ++t) {
            ModelHyperparameters h = model_->target(t).hyperparameters();
            h.fittedOn = runs;
            hyperparameters_.push_back(h);
        }
    }
}

bool Campaign::timeForABatch() const {
    const double estimate = batches_ > 0 ? batchSeconds_ / batches_ : 0.0;
    return seconds() + estimate <= request_.budget.maxSeconds;
}

Verification Campaign::verificationAt(const ParticleParameters& parameters,
                                      std::vector<double> predicted) const {
    std::vector<Measurement> runs;
    for (const Measurement& m : data_) {
        if (sameParameters(m.request.parameters, parameters) && atReference(m.request))
            runs.push_back(m);
    }
    return summarise(targets_, parameters, std::move(predicted), std::move(runs));
}

void Campaign::refreshVerifications() {
    for (Verification& v : verifications_)
        v = verificationAt(v.parameters, v.predicted);
}

std::uint64_t Campaign::nextSeed(const ParticleParameters& parameters,
                                 const std::vector<MeasurementRequest>& planned,
                                 Fidelity fidelity) const {
    const std::vector<Measurement>& held = fidelity == Fidelity::Study ? data_ : smallData_;
    for (std::uint64_t seed = 1;; ++seed) {
        const MeasurementRequest r{parameters, reference(), seed, fidelity};
        const auto same = [&](const auto& x) {
            if constexpr (std::is_same_v<std::decay_t<decltype(x)>, Measurement>) {
                return sameRequest(x.request, r);
            } else {
                return sameRequest(x, r);
            }
        };
        if (std::none_of(held.begin(), held.end(), same) &&
            std::none_of(planned.begin(), planned.end(), same))
            return seed;
    }
}

std::size_t Campaign::answerPoint(const SurrogateAnswer& candidate) {
    const auto all = [&](const ParticleParameters& p) {
        double product = 1.0;
        for (std::size_t t = 0; t < targets_.size(); ++t) {
            if (calibrated(judged_[t])) product *= probabilityWithin(t, p);
        }
        return product;
    };
    const double fresh = all(candidate.parameters);
    const std::vector<double> there = model_->predict(candidate.parameters, reference());
    std::optional<std::size_t> snap;
    double snapProbability = -1.0;
    for (std::size_t i = 0; i < verifications_.size(); ++i) {
        const Verification& v = verifications_[i];
        if (!space_.contains(v.parameters, 1e-6)) continue;
        const double p = all(v.parameters);
        bool close = true;
        const std::vector<double> here = model_->predict(v.parameters, reference());
        for (std::size_t t = 0; t < targets_.size(); ++t) {
            if (!calibrated(judged_[t])) continue;
            const double change =
                isModulus(targets_[t].kind)
                    ? std::abs(std::log(here[t] / there[t])) / std::log1p(targets_[t].tolerance)
                    : std::abs(here[t] - there[t]) / targets_[t].tolerance;
            close = close && change < kSettledFraction;
        }
        if ((close || p >= fresh - kSnapProbability) && p > snapProbability) {
            snap = i;
            snapProbability = p;
        }
    }
    if (snap) return *snap;
    verifications_.push_back(verificationAt(candidate.parameters, candidate.predicted));
    return verifications_.size() - 1;
}

CalibrationResult Campaign::run() {
    if (cancelled()) return verdict(StopReason::Cancelled, std::nullopt);
    adoptKnownVerifications();
    if (best_) {
        refit();
        if (settledWithin(verifications_[*best_])) {
            report("done");
            return verdict(StopReason::Converged, std::nullopt);
        }
    }
    if (!timeForABatch()) {
        report("done");
        return verdict(StopReason::TimeBudget, std::nullopt);
    }
    runInitialDesign();
    if ((unmeasured_ = unmeasuredDefinition())) {
        report("done");
        refit();
        return verdict(StopReason::DefinitionNotMeasured, std::nullopt);
    }

    std::optional<SurrogateAnswer> last;
    StopReason stop = StopReason::IterationLimit;
    const std::size_t slots = std::max<std::size_t>(1, laboratory_.parallelism());
    int idle = 0;
    for (;;) {
        if (cancelled()) {
            stop = StopReason::Cancelled;
            break;
        }
        report("surrogate search");
        refit();
        last = searchAnswer(*model_, targets_, weights_, space_, reference(), searchStarts());
        relaxConflictingTargets(*model_, *last);
        const std::size_t answer = pinned_ ? *pinned_ : answerPoint(*last);
        best_ = answer;
        const Verification& v = verifications_[answer];
        if (settledWithin(v)) {
            stop = StopReason::Converged;
            break;
        }
        if (!pinned_ && settledWithin(v, true) && (challenged_ || remainingRuns() <= 0)) {
            // The kept targets are met; the relaxed ones are conceded once the other end of the
            // trade-off has been verified too.
            stop = StopReason::Converged;
            break;
        }
        // The clock and the run budget, before every batch is handed out.
        if (remainingRuns() <= 0) {
            stop = StopReason::RunBudget;
            break;
        }
        if (!timeForABatch()) {
            stop = StopReason::TimeBudget;
            break;
        }
        double gain = 0.0;
        std::vector<MeasurementRequest> batch = nextRuns(
            answer, std::min<std::size_t>(slots, static_cast<std::size_t>(remainingRuns())), gain);
        if (batch.empty() && !challenged_ && !settledWithin(v)) {
            // Nothing the model could run would raise the answer's chance: before conceding the
            // targets it misses, DEM at the other end of the trade-off.
            challenged_ = true;
            if (const std::optional<SurrogateAnswer> other = otherEndOfTradeOff(*model_, v)) {
                verifications_.push_back(verificationAt(other->parameters, other->predicted));
                pinned_ = verifications_.size() - 1;
                continue;
            }
        }
        if (batch.empty()) {
            const bool failedThere = !v.failure.empty() && !std::isfinite(v.error);
            stop = failedThere ? StopReason::LaboratoryFailed : StopReason::Settled;
            break;
        }
        if (cancelled()) {
            stop = StopReason::Cancelled;
            break;
        }
        report("verification");
        const int before = runsUsed_;
        const auto started = std::chrono::steady_clock::now();
        measure(batch);
        if (runsUsed_ > before) {
            batchSeconds_ +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            ++batches_;
            idle = 0;
        } else if (++idle > kMaxIdleBatches) {
            break;
        }
        ++iterations_;
        refreshVerifications();
        if ((unmeasured_ = unmeasuredDefinition())) {
            stop = StopReason::DefinitionNotMeasured;
            break;
        }
        if (pinned_ &&
            *std::min_element(verifications_[*pinned_].count.begin(),
                              verifications_[*pinned_].count.end()) >= request_.budget.replicates)
            pinned_.reset();
        const Verification& failed = verifications_[answer];
        if (!failed.runs.empty() &&
            std::none_of(failed.runs.begin(), failed.runs.end(),
                         [](const Measurement& m) { return m.response.ok; }) &&
            static_cast<int>(failed.runs.size()) >= request_.budget.replicates) {
            stop = StopReason::LaboratoryFailed;
            break;
        }
    }
    if (stop != StopReason::Converged && stop != StopReason::Cancelled && remainingRuns() <= 0 &&
        stop != StopReason::Settled && stop != StopReason::DefinitionNotMeasured)
        stop = StopReason::RunBudget;
    report("done");
    refit();
    // An answer chosen but never run (the budget ended first) is no answer: the most probable
    // point that has runs stands in.
    if (best_ && stop != StopReason::Converged && verifications_[*best_].runs.empty()) {
        std::optional<std::size_t> ran;
        double most = -1.0;
        for (std::size_t i = 0; i < verifications_.size(); ++i) {
            if (!std::isfinite(verifications_[i].error)) continue;
            double p = 1.0;
            for (std::size_t t = 0; t < targets_.size(); ++t) {
                if (calibrated(judged_[t])) p *= probabilityWithin(t, verifications_[i].parameters);
            }
            if (p > most) {
                most = p;
                ran = i;
            }
        }
        if (ran) best_ = ran;
    }
    return verdict(stop, last);
}

}  // namespace detail

CalibrationResult calibrate(const CalibrationRequest& request, MeasurementSource& laboratory,
                            const std::function<void(const CalibrationProgress&)>& progress,
                            const std::function<bool()>& cancelled) {
    validateCalibrationRequest(request);
    detail::Campaign campaign(request, laboratory, progress, cancelled);
    return campaign.run();
}

}  // namespace graincal::calibration
