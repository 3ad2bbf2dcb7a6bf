#pragma once
// The state of one calibration while it runs: the request, the laboratory, every measurement
// (known and new), the verifications and the run ledger. campaign.cpp drives the loop;
// campaign_policy.cpp decides when it stops, how many packings a point deserves and what to
// verify next; measurements.cpp asks the laboratory (initial design, cache look-ups, adopting
// what earlier calibrations verified); verdict.cpp turns the end state into the result.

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

namespace graincal::optimizer::detail {

// A verification loop that has not converged in this many steps is not going to.
constexpr int kMaxIterations = 40;
// The answer has stopped moving when the next one would change no target by more than this
// fraction of its tolerance from a point already verified.
constexpr double kSettledFraction = 0.25;
// Maximin Latin hypercubes tried for the initial design.
constexpr std::uint64_t kDesignCandidates = 32;
// Stresses within this relative difference count as the reference stress.
constexpr double kSameStress = 1e-6;
// Targets conflict when the surrogate's best compromise misses one by more than its tolerance
// plus this many standard errors of a replicate mean: closer misses may be noise.
constexpr double kConflictStandardErrors = 2.0;
// The one-sided level of the verdicts' t-tests (Settlement) and of the intervals.
constexpr double kVerdictLevel = 0.9;
constexpr double kIntervalLevel = 0.9;
// When the answer has settled on a verified point that the t-tests cannot settle (and no target
// is settled outside), more packings are run there: blocks of the requested replicates up to
// this many, then what would settle it if the budget allows.
constexpr int kMaxReplicateBlocks = 3;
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

    /// Design, search and verify until converged, settled, out of budget or cancelled.
    CalibrationResult run();

  private:
    double reference() const { return request_.targets.referenceConfiningPa; }
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    int remainingRuns() const { return request_.budget.maxRuns - runsUsed_; }
    bool cancelled() const { return cancelled_ && cancelled_(); }
    void report(const std::string& phase) const;

    /// Answers from the data held, then asks the laboratory for the rest in one call, at most
    /// remainingRuns() of them; returns what it got, in request order.
    std::vector<Measurement> measure(const std::vector<MeasurementRequest>& requests);
    void adoptKnownVerifications();
    void consider(std::size_t verification);
    void runInitialDesign();
    std::vector<ParticleParameters> searchStarts() const;
    std::optional<std::size_t> settledOn(const Surrogate& surrogate,
                                         const ParticleParameters& answer) const;
    /// How many more packings a settled verification deserves: none when a kept target is
    /// settled outside or none is unsettled; a block of `replicates` while it has had fewer
    /// than kMaxReplicateBlocks blocks; then as many as would settle every target, if the
    /// budget has them.
    int packingsToAdd(const Verification& v) const;
    /// Per target, the t-tests at a verification, its scatter pooled from every measurement held.
    std::vector<TargetVerdict> judge(const Verification& v) const;
    /// Every calibrated target (not given up, with `keptOnly`) is settled within tolerance.
    bool settledWithin(const Verification& v, bool keptOnly = false) const;
    /// Runs `count` more packings (the next seeds) at a verified point and re-judges it.
    void addPackings(std::size_t verification, int count);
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
    /// DEM at `answer` on the first `replicates` seeds, judged and considered for best.
    const Verification& verify(const SurrogateAnswer& answer);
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
    std::vector<Measurement> data_;
    std::vector<Verification> verifications_;
    int runsUsed_ = 0;
    int runsFromCache_ = 0;
    int iterations_ = 0;
    bool challenged_ = false;  ///< the other end of a trade-off was verified once
    /// A verification that met only the kept targets: the next round challenges it.
    std::optional<std::size_t> challengeNext_;
    std::optional<std::size_t> best_;
};

}  // namespace graincal::optimizer::detail
