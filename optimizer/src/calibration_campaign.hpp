#pragma once
// The state of one calibration while it runs: the request, the laboratory, every measurement
// (known and new), the verifications and the run ledger. calibration.cpp drives the loop;
// calibration_measurements.cpp asks the laboratory (initial design, cache look-ups, adopting
// what earlier calibrations verified); calibration_verdict.cpp turns the end state into the
// result.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calibration_explanation.hpp"
#include "calibration_objective.hpp"
#include "calibration_search.hpp"
#include "calibration_space.hpp"
#include "calibration_surrogate.hpp"
#include "calibration_verification.hpp"
#include "graincal/optimizer/calibration.hpp"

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
// When the answer has settled on a verified point that misses by no more than this many
// standard errors beyond tolerance, the miss may be noise: more packings are run there, up to
// this many times the requested replicates.
constexpr double kNoiseStandardErrors = 2.0;
constexpr int kMaxReplicateBlocks = 3;
// When the targets conflict, the ones given up keep this fraction of their weight in the
// search: enough to take them as close as the others allow, too little to trade the others.
constexpr double kRelaxedWeight = 0.01;

class Campaign {
  public:
    /// Reads the laboratory's known() measurements; runs nothing yet. The request, laboratory
    /// and callbacks must outlive the campaign.
    Campaign(const CalibrationRequest& request, VirtualLaboratory& laboratory,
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
    /// Whether a settled verification deserves more packings: its miss may be noise, and it has
    /// not had kMaxReplicateBlocks times the replicates yet.
    bool mayAddPackings(const Verification& v) const;
    /// Runs `replicates` more packings (the next seeds) at a verified point and re-judges it.
    void addPackings(std::size_t verification);
    std::vector<TargetRange> reachableRanges(const Surrogate& surrogate) const;
    /// How far beyond its tolerance the surrogate may miss a target before that reads as a
    /// conflict rather than noise (in tolerances).
    double conflictMargin(const Surrogate& surrogate, std::size_t target) const;
    /// When the surrogate's best compromise misses a target by more than its conflict margin,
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
    /// Every calibrated target that is not relaxed is within tolerance on the replicate mean.
    bool meetsKeptTargets(const Verification& v) const;
    /// The weighted normalised error with the relaxed targets' reduced weights (∞ when a kept
    /// target has no usable value).
    double score(const Verification& v) const;
    /// Whether `v` is a better answer than `w`: a verification on every replicate beats one the
    /// budget cut short, then the smaller score wins.
    bool better(const Verification& v, const Verification& w) const;
    CalibrationResult verdict(StopReason stop, const std::optional<SurrogateAnswer>& last);

    const CalibrationRequest& request_;
    VirtualLaboratory& laboratory_;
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
