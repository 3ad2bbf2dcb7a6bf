#pragma once
// The state of one calibration while it runs: the request, the laboratory, every measurement
// (known and new), the verifications (points with runs that were an answer) and the run ledger.
// campaign.cpp drives the loop; campaign_policy.cpp decides when it stops (the model's verdict)
// and which targets to give up; allocation.cpp where the next runs go; measurements.cpp asks the
// laboratory (initial design, cache look-ups, adopting what earlier calibrations verified);
// verdict.cpp turns the end state into the result.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "explanation.hpp"
#include "graincal/calibration/calibration.hpp"
#include "objective.hpp"
#include "search.hpp"
#include "space.hpp"
#include "surrogate.hpp"
#include "verification.hpp"

namespace graincal::calibration::detail {

// The loop hands out runs in batches of the laboratory's parallelism; it ends after this many
// batches beyond the run budget's worth (a laboratory that answers only from its cache).
constexpr int kMaxIdleBatches = 40;
// The answer moves to a point already run when that point's probability of meeting every
// target is within this much of the search's new answer (or every target's prediction there is
// within kSettledFraction of a tolerance of it): runs at the answer accumulate, instead of each
// new candidate paying its replicates again.
constexpr double kSnapProbability = 0.05;
constexpr double kSettledFraction = 0.25;
// Maximin Latin hypercubes tried for the initial design.
constexpr std::uint64_t kDesignCandidates = 32;
// Stresses within this relative difference count as the reference stress.
constexpr double kSameStress = 1e-6;
// Targets conflict when the surrogate's best compromise misses one by more than its tolerance
// plus this many standard errors of a replicate mean: closer misses may be noise.
constexpr double kConflictStandardErrors = 2.0;
// The verdict's level: the model's probability that every calibrated target's expected response
// at the answer lies within its tolerance, Bonferroni over the targets (each at
// 1 − (1 − level)/T); the intervals' level, Bonferroni the same way.
constexpr double kVerdictLevel = 0.9;
constexpr double kIntervalLevel = 0.9;
// A run whose expected gain (allocation.cpp) is below this fraction of the uncertainty P(1 − P)
// left at the best answer decides nothing: when no run would gain more, the calibration has
// settled.
constexpr double kNegligibleGain = 1e-4;
// A target's definition that gives no value on this share of the runs that measured anything,
// once this many have, cannot be calibrated on this sample: the campaign stops and says so
// (Unmeasurable) rather than spend its budget on runs the model cannot read.
constexpr double kUnmeasuredShare = 0.75;
constexpr int kUnmeasuredRuns = 4;
// Infeasibility rests on the DEM at this many of the best verified candidates.
constexpr std::size_t kEvidenceCandidates = 2;
// When the targets conflict, the ones given up keep this fraction of their weight in the
// search: enough to take them as close as the others allow, too little to trade the others.
constexpr double kRelaxedWeight = 0.01;
// A target whose nearest reachable value misses it by more than this many tolerances is out of
// reach for the search too: where ρ turns linear (search.cpp).
constexpr double kFarOutOfReach = 3.0;

class Campaign {
  public:
    /// Reads the laboratory's known() measurements; runs nothing yet. The request, laboratory
    /// and callbacks must outlive the campaign.
    Campaign(const CalibrationRequest& request, MeasurementSource& laboratory,
             const std::function<void(const CalibrationProgress&)>& progress,
             const std::function<bool()>& cancelled);

    /// Design, then model, choose and run one batch of runs at a time until converged, settled,
    /// out of budget or cancelled.
    CalibrationResult run();

  private:
    double reference() const { return request_.targets.referenceConfiningPa; }
    /// With an m target: every reference run has a twin at the second stress (measure()).
    bool pairsStresses() const { return request_.targets.stressExponent.has_value(); }
    double secondStress() const { return secondConfiningPaOf(request_.targets); }
    MeasurementRequest twinOf(const MeasurementRequest& r) const;
    bool atReference(const MeasurementRequest& r) const;
    /// Sets MacroResponse::stressExponent on the reference runs of `data` whose twin it holds.
    void pairStresses(std::vector<Measurement>& data) const;
    /// With an E_oed^ref target: every reference run has an oedometer twin (measure()).
    bool pairsOedometer() const { return request_.targets.oedometerModulusPa.has_value(); }
    /// Sets MacroResponse::oedometerModulusPa on the reference runs of `data` whose oedometer
    /// twin oedometerData_ holds.
    void pairOedometers(std::vector<Measurement>& data) const;
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    int remainingRuns() const { return request_.budget.maxRuns - runsUsed_; }
    bool cancelled() const { return cancelled_ && cancelled_(); }
    void report(const std::string& phase) const;

    /// Answers from the data held, then asks the laboratory for the rest in one call, at most
    /// remainingRuns() of them (with the reference runs' twins, pairsStresses() and
    /// pairsOedometer()); returns what it got, in request order.
    std::vector<Measurement> measure(const std::vector<MeasurementRequest>& requests);
    void adoptKnownVerifications();
    void consider(std::size_t verification);
    void runInitialDesign();
    std::vector<ParticleParameters> searchStarts() const;
    /// Refits the model to every run held (the hyperparameters chosen again once the runs have
    /// grown by a quarter since they last were).
    void refit();
    /// Whether a batch started now is expected to end within max_seconds (its length estimated
    /// from the batches so far).
    bool timeForABatch() const;
    /// The verification (point with runs) the answer is: `candidate`, or a point already run
    /// that is as good (kSnapProbability); added when new.
    std::size_t answerPoint(const SurrogateAnswer& candidate);
    /// The verification of `parameters` rebuilt from every run held there at the reference
    /// stress.
    Verification verificationAt(const ParticleParameters& parameters,
                                std::vector<double> predicted) const;
    void refreshVerifications();
    /// The lowest packing seed not yet run (nor planned) at these parameters on this sample.
    std::uint64_t nextSeed(const ParticleParameters& parameters,
                           const std::vector<MeasurementRequest>& planned,
                           Fidelity fidelity = Fidelity::Study) const;
    /// A small run's expected cost in study-sized runs: the mean seconds of the new runs of
    /// each sample so far, or the laboratory's ratio (grains × steps) before both were measured.
    double smallCostRatio() const;
    /// The next batch (allocation.cpp): the answer first up to `replicates` runs, then the runs
    /// of the largest expected gain in the probability that the answer meets every target, per
    /// run; `gain` says the first's. Empty when no run gains kNegligibleGain.
    std::vector<MeasurementRequest> nextRuns(std::size_t answer, std::size_t slots,
                                             double& gain) const;
    /// The model's probability that target t's expected response at `p` is within tolerance.
    double probabilityWithin(std::size_t t, const ParticleParameters& p) const;
    /// The one-sided level each target is held to: 1 − (1 − kVerdictLevel)/T over the T
    /// calibrated (kept, with `keptOnly`) targets.
    double targetLevel(bool keptOnly) const;
    /// Per target, the model's verdict at a verification (see judgeByModel).
    std::vector<TargetVerdict> judge(const Verification& v) const;
    /// Converged at `v`: every calibrated target (not given up, with `keptOnly`) has its
    /// model probability ≥ targetLevel() and at least `replicates` runs at `v` whose mean is
    /// within its tolerance.
    bool settledWithin(const Verification& v, bool keptOnly = false) const;
    std::vector<TargetRange> reachableRanges(const Surrogate& surrogate) const;
    /// How far beyond its tolerance the surrogate may miss a target at `at` before that reads
    /// as a conflict rather than noise (in tolerances): two standard errors of a replicate mean,
    /// the scatter pooled from the replicates nearby (a typical one without any).
    double conflictMargin(std::size_t target, const ParticleParameters& at) const;
    /// Gives up the targets out of reach by more than kFarOutOfReach tolerances when the rest
    /// can be met without them. Otherwise, when the surrogate's best compromise misses a target
    /// by more than its conflict margin,
    /// gives up the fewest targets that lets it meet the rest (the least weight first, then ν,
    /// E, residual friction before peak friction), searches again and replaces `answer`;
    /// otherwise relaxes nothing.
    void relaxConflictingTargets(const Surrogate& surrogate, SurrogateAnswer& answer);
    struct GivingUp {
        SurrogateAnswer answer;
        std::vector<bool> givenUp;  ///< per target
    };
    /// Searches with subsets of `candidates` given up (kRelaxedWeight of their weight) — the
    /// fewest, the least weight, then the least dear first; all of them unless `keepOne` — and
    /// returns the first answer `accept` takes.
    std::optional<GivingUp> giveUpFewest(
        const Surrogate& surrogate, const std::vector<std::size_t>& candidates, bool keepOne,
        const std::vector<ParticleParameters>& starts,
        const std::function<bool(const SurrogateAnswer&, const std::vector<bool>&)>& accept) const;
    /// The surrogate meets every calibrated target not given up, within tolerance.
    bool meetsTheRest(const SurrogateAnswer& answer, const std::vector<bool>& givenUp) const;
    void setRelaxed(std::vector<bool> relaxed);
    /// Where the surrogate meets the targets missed at `there`, giving up the fewest of those
    /// met there (nothing when it cannot, or the answer is `there` itself).
    std::optional<SurrogateAnswer> otherEndOfTradeOff(const Surrogate& surrogate,
                                                      const Verification& there);
    bool anyRelaxed() const;
    /// The weighted normalised error with the relaxed targets' reduced weights (∞ when a kept
    /// target has no usable value).
    double score(const Verification& v) const;
    /// Whether `v` is a better answer than `w`: a verification on every replicate beats one the
    /// budget cut short, then the smaller score wins.
    bool better(const Verification& v, const Verification& w) const;
    /// The kEvidenceCandidates best verifications with their verdicts, the best first.
    std::vector<CandidateEvidence> nearestCandidates() const;
    /// The first calibrated target whose definition keeps giving no value (kUnmeasuredShare of
    /// at least kUnmeasuredRuns runs), with what its other definitions gave on the same runs.
    std::optional<UnmeasuredDefinition> unmeasuredDefinition() const;
    CalibrationResult verdict(StopReason stop, const std::optional<SurrogateAnswer>& last);

    const CalibrationRequest& request_;
    MeasurementSource& laboratory_;
    const std::function<void(const CalibrationProgress&)>& progress_;
    const std::function<bool()>& cancelled_;
    std::chrono::steady_clock::time_point start_;
    std::vector<TargetSpec> targets_;
    std::vector<double> weights_;
    std::vector<bool> relaxed_;          ///< targets given up because they conflict with the rest
    std::vector<double> searchWeights_;  ///< weights_, the relaxed ones times kRelaxedWeight
    std::vector<TargetSpec> judged_;     ///< targets_, the relaxed ones monitored (weight 0)
    SearchSpace space_;
    std::vector<Measurement> data_;  ///< the study size's runs
    /// The small sample's runs (Fidelity::Small): they feed the model only (the verdicts, the
    /// verifications and the noise behind the t-tests are the study size's).
    std::vector<Measurement> smallData_;
    /// The oedometer twins (both sizes): read only through the reference runs they pair with,
    /// never a shear test's data.
    std::vector<Measurement> oedometerData_;
    int oedometerRuns_ = 0;  ///< of runsUsed_
    /// Whether the calibration may spend runs on the small sample (asked for and offered).
    bool lowFidelity_ = false;
    CalibrationResult::FidelitySpend studySpend_;
    CalibrationResult::FidelitySpend smallSpend_;
    std::optional<Surrogate> model_;
    std::vector<ModelHyperparameters> hyperparameters_;
    double batchSeconds_ = 0.0;  ///< wall time of the batches of new runs so far
    int batches_ = 0;
    std::vector<Verification> verifications_;
    int runsUsed_ = 0;
    int runsFromCache_ = 0;
    int iterations_ = 0;
    bool challenged_ = false;  ///< the other end of a trade-off was verified once
    /// The other end of a trade-off, being verified: it gets `replicates` runs before the
    /// model chooses again.
    std::optional<std::size_t> pinned_;
    std::optional<std::size_t> best_;
    std::optional<UnmeasuredDefinition> unmeasured_;
};

}  // namespace graincal::calibration::detail
