// Two fidelities (issue 19): calibrations that may spend runs on a small sample, against a
// two-fidelity laboratory as hard as DEM. The small sample is biased by a function of the
// parameters outside the model's trend family (its peak friction flattens above φ_μ ≈ 35°, where
// the study size's still rises; its E50 is softer by a share that changes with φ_μ and E_p), and
// noisier (peak friction SD 1.5–3° against 0.5°, E50 8–30 % against 9 %, ν_ur 0.07 against
// 0.05); each packing (a seed and a size) has its own effect, shared by every run on it. Over
// many drawn truths and noise streams, each calibrated with the small sample allowed and again
// without it: the truth inside its 90 % intervals at ≥ 85 %, a `converged` answer truly within
// tolerance (on the study size's noise-free laws) in ≥ 90 %, no reachable target called
// infeasible, and the median cost in study-sized run-equivalents lower with the small sample.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "result_lookups.hpp"
#include "surrogate.hpp"
#include "synthetic_measurements.hpp"

namespace graincal::calibration {
namespace {

using testing::interval;
using testing::PackingNoise;
using testing::searchTheStudyBounds;

constexpr double kReferencePa = 100e3;
// What a run costs, in seconds: the small sample about a quarter (not exactly the ratio the
// calibration reckons with, the laboratory's declared 0.25).
constexpr double kStudySeconds = 1.0;
constexpr double kSmallSeconds = 0.27;

struct TwoFidelityModel {
    double packingShare = 0.5;
    std::uint64_t noiseStream = 0;

    // The study size's noise-free laws (what the calibration is about).
    static double peakFriction(const ParticleParameters& p) {
        return 15.0 + 22.0 * std::tanh(p.frictionDeg / 20.0) +
               1.0 * std::log10(p.youngModulusPa / 1e9);
    }
    static double secantModulus(const ParticleParameters& p, double confiningPa) {
        return 1.1 * std::pow(p.youngModulusPa, 0.55) * std::pow(confiningPa, 0.45) *
               std::pow(1.0 - 0.8 * std::exp(-p.frictionDeg / 9.0), 1.5);
    }
    static double poissonUnloadReload(const ParticleParameters& p) {
        return 0.16 + 0.08 * std::exp(-p.frictionDeg / 20.0) +
               0.02 * std::log10(p.youngModulusPa / 1e9);
    }
    // The small sample's: its own laws, not the study size's scaled. Peak friction hardly rises
    // above φ_μ ≈ 35° (0.5° from 35° to 60°) while the study size's rises 2.7° more.
    static double smallPeakFriction(const ParticleParameters& p) {
        return 16.0 + 17.0 * std::tanh(p.frictionDeg / 13.0) +
               0.8 * std::log10(p.youngModulusPa / 1e9);
    }
    static double smallSecantModulus(const ParticleParameters& p, double confiningPa) {
        return secantModulus(p, confiningPa) * 0.8 *
               (1.0 + 0.15 * std::tanh((p.frictionDeg - 25.0) / 15.0)) *
               std::pow(p.youngModulusPa / 1e9, 0.03);
    }
    static double smallPoissonUnloadReload(const ParticleParameters& p) {
        return poissonUnloadReload(p) + 0.02 - 0.015 * std::exp(-p.frictionDeg / 20.0);
    }

    MacroResponse respond(const MeasurementRequest& r) const {
        const ParticleParameters& p = r.parameters;
        const bool small = r.fidelity == Fidelity::Small;
        // The packing's effect: a function of the seed and the size (and the stream) alone.
        MeasurementRequest packingOnly;
        packingOnly.seed = r.seed;
        packingOnly.confiningPa = small ? 1.0 : 0.0;
        packingOnly.parameters = {0.0, 0.0, 0.0, 0.0};
        std::uint64_t shared = PackingNoise::hash(packingOnly, noiseStream + 7777);
        std::uint64_t own = PackingNoise::hash(r, noiseStream + (small ? 31 : 0));
        const double a = std::sqrt(packingShare);
        const double b = std::sqrt(1.0 - packingShare);
        auto draw = [&] {
            return a * PackingNoise::normal(shared) + b * PackingNoise::normal(own);
        };
        const double frictionSd = small ? 1.5 + 1.5 * std::min(p.frictionDeg / 70.0, 1.0) : 0.5;
        const double modulusSd = small ? 0.08 + 0.22 * std::min(p.frictionDeg / 70.0, 1.0) : 0.09;
        const double poissonSd = small ? 0.07 : 0.05;
        MacroResponse out;
        out.ok = true;
        out.peakFrictionDeg =
            (small ? smallPeakFriction(p) : peakFriction(p)) + frictionSd * draw();
        out.residualFrictionDeg = out.peakFrictionDeg - 4.0;
        const double e50 =
            (small ? smallSecantModulus(p, r.confiningPa) : secantModulus(p, r.confiningPa)) *
            std::exp(modulusSd * draw());
        out.secantModulus50Pa = e50;
        out.initialModulusPa = 1.7 * e50;
        out.poissonUnloadReload =
            (small ? smallPoissonUnloadReload(p) : poissonUnloadReload(p)) + poissonSd * draw();
        out.poissonRatio = out.poissonUnloadReload + 0.1;
        out.porosity = 0.18;
        return out;
    }
};

/// The two-fidelity laboratory: it runs either sample, says what each run cost, and answers a
/// repeated request from its cache.
class TwoFidelityLab : public MeasurementSource {
  public:
    explicit TwoFidelityLab(TwoFidelityModel model, std::vector<Measurement> known = {})
        : model_(model), known_(std::move(known)) {}

    std::vector<Measurement> measure(const std::vector<MeasurementRequest>& requests) override {
        std::vector<Measurement> out;
        for (const MeasurementRequest& r : requests) {
            Measurement m;
            m.request = r;
            m.response = model_.respond(r);
            m.fromCache = std::any_of(measured_.begin(), measured_.end(), [&](const auto& held) {
                return sameRequest(held.request, r);
            });
            if (!m.fromCache) {
                m.seconds = r.fidelity == Fidelity::Small ? kSmallSeconds : kStudySeconds;
                (r.fidelity == Fidelity::Small ? smallRuns : studyRuns) += 1;
                measured_.push_back(m);
            }
            out.push_back(m);
        }
        return out;
    }
    std::vector<Measurement> known() override { return known_; }
    bool offersSmallSample() const override { return true; }
    std::vector<Measurement> everything() const {
        std::vector<Measurement> all = known_;
        all.insert(all.end(), measured_.begin(), measured_.end());
        return all;
    }

    int studyRuns = 0;
    int smallRuns = 0;

  private:
    static bool sameRequest(const MeasurementRequest& a, const MeasurementRequest& b) {
        const ParticleParameters& p = a.parameters;
        const ParticleParameters& q = b.parameters;
        return a.seed == b.seed && a.fidelity == b.fidelity && a.confiningPa == b.confiningPa &&
               p.frictionDeg == q.frictionDeg && p.youngModulusPa == q.youngModulusPa &&
               p.poissonRatio == q.poissonRatio && p.rollingResistance == q.rollingResistance;
    }

    TwoFidelityModel model_;
    std::vector<Measurement> known_;
    std::vector<Measurement> measured_;
};

struct Case {
    CalibrationRequest request;
    ParticleParameters truth;
    TwoFidelityModel model;
};

Case drawCase(int k, std::mt19937_64& random) {
    Case c;
    c.model.noiseStream = static_cast<std::uint64_t>(k) + 501;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    c.truth.frictionDeg = 15.0 + 40.0 * unit(random);
    c.truth.youngModulusPa = std::pow(10.0, 8.7 + 1.6 * unit(random));
    c.request = testing::drawnRequest(c.model, c.truth, k, 1.0, random);
    return c;
}

/// Whether the study size's noise-free laws at `p` meet every target of the request.
bool trulyWithin(const Case& c, const ParticleParameters& p) {
    return testing::trulyWithin(c.model, c.request, p);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? std::nan("") : v[v.size() / 2];
}

struct Tally {
    int cases = 0;
    int covered = 0;
    int converged = 0;
    int convergedTrue = 0;
    int infeasible = 0;
    std::vector<double> cost;  ///< study-sized run-equivalents
    std::vector<double> studyRuns;
    std::vector<double> smallRuns;

    void add(const Case& c, const CalibrationResult& result) {
        ++cases;
        const ParameterInterval& f = interval(result, Parameter::Friction);
        const ParameterInterval& e = interval(result, Parameter::Modulus);
        covered += !result.uncertainty.regionEmpty && f.lower <= c.truth.frictionDeg &&
                           c.truth.frictionDeg <= f.upper && e.lower <= c.truth.youngModulusPa &&
                           c.truth.youngModulusPa <= e.upper
                       ? 1
                       : 0;
        if (result.status == CalibrationStatus::Converged) {
            ++converged;
            convergedTrue += trulyWithin(c, result.parameters) ? 1 : 0;
        }
        infeasible += result.status == CalibrationStatus::Infeasible ? 1 : 0;
        // What the runs cost in this laboratory (a small run 0.27 of a study run), not what the
        // calibration reckons (the laboratory's declared grains × steps ratio, 0.25).
        cost.push_back(result.study.runs + result.small.runs * kSmallSeconds / kStudySeconds);
        studyRuns.push_back(result.study.runs);
        smallRuns.push_back(result.small.runs);
    }
    double coverage() const { return double(covered) / cases; }
    double truthRate() const { return converged > 0 ? double(convergedTrue) / converged : 0.0; }
    void print(const char* name) const {
        std::printf(
            "[ fidelity ] %s: %d calibrations: truth inside its 90 %% intervals %d (%.0f %%); "
            "converged %d, truly within tolerance %d (%.0f %%); infeasible %d; median cost %.2f "
            "study-run-equivalents (median runs: study %.0f, small %.0f)\n",
            name, cases, covered, 100.0 * coverage(), converged, convergedTrue, 100.0 * truthRate(),
            infeasible, median(cost), median(studyRuns), median(smallRuns));
    }
};

TEST(CalibrationFidelity, TheSmallSampleCostsLessAndLosesNeitherCoverageNorTruth) {
    constexpr int kCases = 54;
    std::mt19937_64 random(2019);
    Tally with;
    Tally without;
    for (int k = 0; k < kCases; ++k) {
        Case c = drawCase(k, random);
        c.request.budget.lowFidelity = true;
        TwoFidelityLab lab(c.model);
        const CalibrationResult a = calibrate(c.request, lab);
        with.add(c, a);
        // The laboratory's own count and the result's agree, and the cost is what they say.
        EXPECT_EQ(a.study.runs, lab.studyRuns);
        EXPECT_EQ(a.small.runs, lab.smallRuns);
        EXPECT_EQ(a.runsUsed, lab.studyRuns + lab.smallRuns);
        EXPECT_NEAR(a.studyRunEquivalents, a.study.runs + a.small.runs * lab.smallSampleCostRatio(),
                    1e-9);
        // The verdict rests on the study size: `replicates` study-sized runs at the answer.
        if (a.status == CalibrationStatus::Converged) {
            int atAnswer = 0;
            for (const Measurement& m : a.verification)
                atAnswer += m.request.fidelity == Fidelity::Study ? 1 : 0;
            EXPECT_GE(atAnswer, c.request.budget.replicates);
            EXPECT_EQ(atAnswer, static_cast<int>(a.verification.size()));
        }

        c.request.budget.lowFidelity = false;
        TwoFidelityLab studyOnly(c.model);
        const CalibrationResult b = calibrate(c.request, studyOnly);
        without.add(c, b);
        EXPECT_EQ(studyOnly.smallRuns, 0);
        EXPECT_EQ(b.studyRunEquivalents, b.runsUsed);
    }
    with.print("small sample allowed");
    without.print("study size only     ");
    EXPECT_GE(with.coverage(), 0.85);
    EXPECT_GE(with.truthRate(), 0.90);
    EXPECT_GE(with.converged, kCases / 3);
    EXPECT_EQ(with.infeasible, 0);
    // The small sample is used, and it pays.
    EXPECT_GT(median(with.smallRuns), 0.0);
    EXPECT_LT(median(with.cost), median(without.cost));
}

TEST(CalibrationFidelity, TheModelLearnsTheLinkAndPredictsTheStudySizeFromSmallRuns) {
    // Many small runs over the space and study-sized runs at a few points: the model's link
    // reads the small sample as a biased view, and its prediction of the study size where only
    // small runs were made is within its own interval of the study size's law.
    const TwoFidelityModel model{0.5, 77};
    TwoFidelityLab lab(model);
    std::vector<MeasurementRequest> small;
    for (int i = 0; i < 24; ++i) {
        const ParticleParameters p{5.0 + 60.0 * ((i * 7) % 24) / 23.0,
                                   std::pow(10.0, 8.5 + 2.0 * ((i * 5) % 24) / 23.0), 0.25, 0.0};
        small.push_back({p, kReferencePa, static_cast<std::uint64_t>(1 + i % 4), Fidelity::Small});
    }
    std::vector<MeasurementRequest> study;
    for (const double friction : {15.0, 35.0, 55.0}) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed)
            study.push_back({{friction, 2e9, 0.25, 0.0}, kReferencePa, seed, Fidelity::Study});
    }
    const std::vector<Measurement> smallData = lab.measure(small);
    const std::vector<Measurement> studyData = lab.measure(study);

    detail::TargetSpec friction;
    friction.kind = detail::TargetKind::PeakFriction;
    friction.name = "friction_deg";
    friction.value = 33.0;
    friction.tolerance = 1.0;
    const detail::TargetSurrogate both(friction, studyData, kReferencePa, nullptr, smallData);
    const detail::TargetSurrogate alone(friction, studyData, kReferencePa);
    EXPECT_EQ(both.smallPointCount(), 24u);
    EXPECT_EQ(both.pointCount(), 9u);
    int inside = 0;
    int narrower = 0;
    constexpr int kProbes = 10;
    for (int i = 0; i < kProbes; ++i) {
        const ParticleParameters p{8.0 + 5.5 * i, 5e9, 0.25, 0.0};
        const detail::KrigingPrediction b = both.posterior(p, kReferencePa);
        const detail::KrigingPrediction a = alone.posterior(p, kReferencePa);
        const double law = model.peakFriction(p);
        inside += std::abs(b.mean - law) <= 1.645 * std::sqrt(b.variance) ? 1 : 0;
        narrower += b.variance < a.variance ? 1 : 0;
        std::printf(
            "[ link     ] φ_μ %.1f°: law %.2f°, with small runs %.2f ± %.2f°, study "
            "runs alone %.2f ± %.2f°\n",
            p.frictionDeg, law, b.mean, std::sqrt(b.variance), a.mean, std::sqrt(a.variance));
    }
    std::printf("[ link     ] λ %.2f, σ_d %.2f°, ℓ_d %.2f\n", both.link().scale,
                std::sqrt(both.link().biasVariance), both.link().biasLength);
    // The law inside the 90 % band at most probes, and the small runs narrow it at most.
    EXPECT_GE(inside, 8);
    EXPECT_GE(narrower, 7);
}

}  // namespace
}  // namespace graincal::calibration
