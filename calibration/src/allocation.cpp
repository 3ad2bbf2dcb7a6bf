// Where the next runs go (Campaign::nextRuns): one run at a time, by a knowledge gradient
// (Frazier, Powell & Dayanik 2008) on the answer's probability of meeting every target.
//
// The answer the calibration would give is the point of A (the current answer, the points
// already run, its neighbours and a small space-filling set) with the largest
// P(a) = Π_t P(target t's expected response at a within tolerance) under the model. A run
// (x, seed) changes each target's posterior linearly in its outcome: the location at a moves by
// c_t(a) Z_t, c_t(a) = cov(m_t(a), y_t) / sd(y_t), Z_t standard normal, and the variance falls by
// c_t(a)² (kriging.hpp, influence(); the seed matters: a packing already run elsewhere carries
// its learnt effect, so a run on it is a paired comparison). The run's value is
//     G(x, seed) = E[(max_a P'(a))²] − (max_a P(a))²,
// the expected gain in the squared probability of the best answer. P itself is a martingale
// (its expected change at one answer is zero), so its square is the utility: it rewards a run
// that may find a better answer (the max) and one that sharpens the verdict at the best answer
// (E[P'²] − P² = Var P', the expected fall of the uncertainty P(1 − P) of "the answer meets
// every target": stepwise uncertainty reduction, Bect et al. 2012). The expectation is by
// Gauss–Hermite quadrature (3 nodes per target, the targets' outcomes taken as independent and
// the t as normal). Per second of cost: a run of the small sample (when the calibration may use
// it) is scored too, with its own noise and packings and the model's link to the study size
// (kriging.hpp), and every run's gain is divided by its expected cost in study-sized runs
// (Campaign::smallCostRatio: the laboratory's grains × steps, so that the choice does not depend
// on the machine's load). The
// answer needs `replicates` runs before it may converge; those come first. When no run gains
// kNegligibleGain · P(1 − P) at the best answer, nothing more would decide, and the calibration has
// settled (a target far out of reach gives P ≈ 0 everywhere, and no run changes that).
//
// A batch of k runs (the laboratory's parallelism) takes the k best candidates, one run per
// point and seed (below the negligible gain too, once one is worth a run: an idle worker costs
// the batch's time all the same); the model is refitted between batches.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "campaign.hpp"
#include "statistics.hpp"

namespace graincal::calibration::detail {

namespace {

// Gauss–Hermite (probabilists') nodes and weights, 3 points: exact for polynomials of degree 5.
constexpr double kNodes[] = {-1.7320508075688772, 0.0, 1.7320508075688772};
constexpr double kWeights[] = {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0};
// The space-filling part of A and of the candidate points: a Halton sequence over the free box.
constexpr int kFillPoints = 12;
// Candidate points around the answer, this fraction of each free range away on either side.
constexpr double kNeighbourStep = 0.08;

double halton(int index, int base) {
    double f = 1.0;
    double r = 0.0;
    for (int i = index; i > 0; i /= base) {
        f /= base;
        r += f * (i % base);
    }
    return r;
}

double normalInterval(double mean, double sd, double low, double high) {
    if (!(sd > 0.0)) return mean >= low && mean <= high ? 1.0 : 0.0;
    const double a = (low - mean) / (sd * std::numbers::sqrt2);
    const double b = (high - mean) / (sd * std::numbers::sqrt2);
    return std::max(0.0, 0.5 * (std::erfc(a) - std::erfc(b)));
}

}  // namespace

std::vector<MeasurementRequest> Campaign::nextRuns(std::size_t answer, std::size_t slots,
                                                   double& gain) const {
    std::vector<MeasurementRequest> batch;
    gain = 0.0;
    const Verification& at = verifications_[answer];
    // The answer's own replicates first, study-sized: no verdict without them.
    const int held = at.runs.empty() ? 0 : static_cast<int>(at.runs.size());
    for (int k = held; k < request_.budget.replicates && batch.size() < slots; ++k)
        batch.push_back({at.parameters, reference(), nextSeed(at.parameters, batch)});
    if (batch.size() >= slots) {
        gain = 1.0;
        return batch;
    }

    std::vector<std::size_t> kept;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (calibrated(judged_[t])) kept.push_back(t);
    }
    if (kept.empty()) return batch;

    // A: the answers the calibration could give; the candidate runs' points are the same.
    std::vector<ParticleParameters> points = {at.parameters};
    auto add = [&](const ParticleParameters& p) {
        if (!space_.contains(p, 1e-9)) return;
        for (const ParticleParameters& q : points) {
            if (sameParameters(p, q)) return;
        }
        points.push_back(p);
    };
    for (const Verification& v : verifications_)
        add(v.parameters);
    const std::vector<double> centre = space_.unit(at.parameters);
    for (std::size_t k = 0; k < space_.size(); ++k) {
        for (const double side : {-1.0, 1.0}) {
            std::vector<double> u = centre;
            u[k] = std::clamp(u[k] + side * kNeighbourStep, 0.0, 1.0);
            add(space_.parameters(u));
        }
    }
    constexpr int kPrimes[] = {2, 3, 5, 7};
    for (int i = 1; i <= kFillPoints && space_.size() > 0; ++i) {
        std::vector<double> u(space_.size());
        for (std::size_t k = 0; k < u.size(); ++k)
            u[k] = halton(i, kPrimes[k]);
        add(space_.parameters(u));
    }

    // Per kept target: the posterior at A, whitened once, and the tolerance band there.
    struct TargetAt {
        std::vector<Kriging::Whitened> whitened;
        std::vector<double> mean;
        std::vector<double> variance;
        std::vector<std::pair<double, double>> band;
    };
    std::vector<TargetAt> models;
    std::vector<double> probability(points.size(), 1.0);
    for (const std::size_t t : kept) {
        const TargetSurrogate& model = model_->target(t);
        TargetAt m;
        for (std::size_t a = 0; a < points.size(); ++a) {
            const KrigingPrediction post = model.posterior(points[a], reference());
            m.whitened.push_back(
                model.kriging().whiten(surrogateLocation(points[a], reference()),
                                       model.trendFeatures(points[a], reference())));
            m.mean.push_back(post.mean);
            m.variance.push_back(post.variance);
            m.band.push_back(toleranceBand(targets_[t], points[a]));
            probability[a] *= normalInterval(post.mean, std::sqrt(post.variance),
                                             m.band.back().first, m.band.back().second);
        }
        models.push_back(std::move(m));
    }
    const double now = *std::max_element(probability.begin(), probability.end());

    // Every combination of the targets' quadrature nodes.
    std::size_t combinations = 1;
    for (std::size_t k = 0; k < kept.size(); ++k)
        combinations *= 3;

    struct Scored {
        MeasurementRequest run;
        double gain;
    };
    std::vector<Scored> scored;
    std::vector<Fidelity> fidelities = {Fidelity::Study};
    if (lowFidelity_) fidelities.push_back(Fidelity::Small);
    const double smallCost = smallCostRatio();
    for (const ParticleParameters& x : points) {
        for (const Fidelity fidelity : fidelities) {
            const bool small = fidelity == Fidelity::Small;
            const std::uint64_t seed = nextSeed(x, batch, fidelity);
            std::vector<Kriging::RunInfluence> influence;
            for (std::size_t k = 0; k < kept.size(); ++k) {
                const TargetSurrogate& model = model_->target(kept[k]);
                influence.push_back(model.kriging().influence(
                    models[k].whitened, model.prospectiveRun(x, reference(), seed, small)));
            }
            double expected = 0.0;
            for (std::size_t c = 0; c < combinations; ++c) {
                double weight = 1.0;
                std::size_t code = c;
                double best = 0.0;
                std::vector<int> node(kept.size());
                for (std::size_t k = 0; k < kept.size(); ++k) {
                    node[k] = static_cast<int>(code % 3);
                    code /= 3;
                    weight *= kWeights[node[k]];
                }
                for (std::size_t a = 0; a < points.size(); ++a) {
                    double p = 1.0;
                    for (std::size_t k = 0; k < kept.size() && p > best; ++k) {
                        const double sdRun = std::sqrt(influence[k].runVariance);
                        const double c1 =
                            influence[k].covariance[static_cast<Eigen::Index>(a)] / sdRun;
                        const double mean = models[k].mean[a] + c1 * kNodes[node[k]];
                        const double variance = std::max(0.0, models[k].variance[a] - c1 * c1);
                        p *= normalInterval(mean, std::sqrt(variance), models[k].band[a].first,
                                            models[k].band[a].second);
                    }
                    best = std::max(best, p);
                }
                expected += weight * best * best;
            }
            // Per second of cost, in study-sized runs.
            scored.push_back({{x, reference(), seed, fidelity},
                              (expected - now * now) / (small ? smallCost : 1.0)});
        }
    }
    std::stable_sort(scored.begin(), scored.end(),
                     [](const Scored& a, const Scored& b) { return a.gain > b.gain; });
    // Negligible: against the uncertainty left at the best answer, P(1 − P) (a verdict that is
    // nearly sure either way has little to gain, and a hopeless one nothing).
    const double negligible = std::max(1e-9, kNegligibleGain * now * (1.0 - now));
    std::size_t next = 0;
    for (; next < scored.size() && batch.size() < slots; ++next) {
        if (scored[next].gain < negligible) break;
        if (batch.empty() || gain == 0.0) gain = std::max(gain, scored[next].gain);
        batch.push_back(scored[next].run);
    }
    // A worker left idle costs the batch's wall time all the same: once one run is worth
    // making, the others get the next best ones.
    for (; !batch.empty() && next < scored.size() && batch.size() < slots; ++next)
        batch.push_back(scored[next].run);
    return batch;
}

}  // namespace graincal::calibration::detail
