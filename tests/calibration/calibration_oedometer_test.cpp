// Calibrations by Hardening Soil's E_oed^ref (issue 23) against HardeningSoilModel: every run at
// p_ref has an oedometer twin on the same packing, whose E_oed^ref is a ratio of E50 outside the
// model's trend family (tanh in φ_μ, its own powers of E_p and σ1), scattering 5 % between
// study-sized packings with half its variance the packing's E50 effect. The calibration recovers
// truths it was not told, meeting φ', E50^ref and E_oed^ref on the noise-free laws; an E_oed/E50
// ratio the laws cannot give is given up or out of reach, never `converged`, with the other
// targets still met; an E_oed^ref beyond the bounds says the range and the E_p that reaches it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "result_lookups.hpp"
#include "synthetic_measurements.hpp"

namespace graincal::calibration {
namespace {

using testing::HardeningSoilMeasurements;
using testing::HardeningSoilModel;
using testing::outcome;

constexpr double kReferencePa = 100e3;

/// φ', E50^ref and E_oed^ref at p_ref as the noise-free laws give them at `truth`.
CalibrationRequest requestAt(const HardeningSoilModel& model, const ParticleParameters& truth) {
    CalibrationRequest r;
    r.targets.peakFrictionDeg = model.peakFriction(truth);
    r.targets.youngModulusPa = model.secantModulus(truth, kReferencePa);
    r.targets.oedometerModulusPa = model.oedometerModulus(truth, kReferencePa);
    r.targets.referenceConfiningPa = kReferencePa;
    r.tolerances.frictionDeg = 1.0;
    r.tolerances.modulusRelative = 0.10;
    r.tolerances.oedometerModulusRelative = 0.10;
    testing::searchTheStudyBounds(r);
    r.budget.maxRuns = 60;
    r.budget.replicates = 3;
    return r;
}

bool relativelyWithin(double value, double target, double tolerance) {
    return std::abs(value / target - 1.0) <= tolerance;
}

bool trulyWithin(const HardeningSoilModel& model, const CalibrationRequest& r,
                 const ParticleParameters& p) {
    return std::abs(model.peakFriction(p) - *r.targets.peakFrictionDeg) <=
               r.tolerances.frictionDeg &&
           relativelyWithin(model.secantModulus(p, kReferencePa), *r.targets.youngModulusPa,
                            r.tolerances.modulusRelative) &&
           relativelyWithin(model.oedometerModulus(p, kReferencePa), *r.targets.oedometerModulusPa,
                            r.tolerances.oedometerModulusRelative);
}

/// Every shear run the laboratory made at p_ref has its oedometer twin (same parameters, seed
/// and sample, read at p_ref), and every oedometer run is one's twin; returns the oedometer runs.
int expectEveryReferenceRunHasItsOedometer(const HardeningSoilMeasurements& lab) {
    const std::vector<Measurement> runs = lab.everything();
    const auto twins = [](const Measurement& a, const Measurement& b) {
        return a.request.seed == b.request.seed && a.request.fidelity == b.request.fidelity &&
               a.request.parameters.frictionDeg == b.request.parameters.frictionDeg &&
               a.request.parameters.youngModulusPa == b.request.parameters.youngModulusPa &&
               a.request.parameters.poissonRatio == b.request.parameters.poissonRatio &&
               a.request.confiningPa == b.request.confiningPa;
    };
    int shear = 0;
    int oedometer = 0;
    for (const Measurement& m : runs) {
        const bool isOedometer = m.request.test == MeasurementTest::Oedometer;
        (isOedometer ? oedometer : shear) += 1;
        EXPECT_EQ(m.request.confiningPa, kReferencePa);
        const bool paired = std::any_of(runs.begin(), runs.end(), [&](const Measurement& t) {
            return t.request.test != m.request.test && twins(t, m);
        });
        EXPECT_TRUE(paired) << (isOedometer ? "an oedometer run without its shear run"
                                            : "a run at p_ref without its oedometer twin");
    }
    EXPECT_EQ(shear, oedometer);
    EXPECT_GT(shear, 0);
    return oedometer;
}

TEST(CalibrationOedometer, RecoversATruthByFrictionE50refAndEoedref) {
    const ParticleParameters truths[] = {
        {30.0, 800e6, 0.25, 0.0}, {45.0, 3e9, 0.25, 0.0}, {20.0, 20e9, 0.25, 0.0}};
    std::uint64_t stream = 0;
    for (const ParticleParameters& truth : truths) {
        HardeningSoilModel model;
        model.noiseStream = 50 + ++stream;
        const CalibrationRequest request = requestAt(model, truth);
        HardeningSoilMeasurements lab(model);
        const CalibrationResult result = calibrate(request, lab);
        const TargetOutcome& e = outcome(result, "E_oed_MPa");
        std::printf(
            "truth phi_mu %.0f E_p %.3g GPa (E_oed %.2f MPa, E50 %.2f MPa): %s, phi_mu %.1f E_p "
            "%.3g GPa (true E_oed %.2f MPa), E_oed verified %.2f +- %.2f MPa (SE %.1f %%, %d "
            "runs), %d runs (%d oedometer)\n",
            truth.frictionDeg, truth.youngModulusPa / 1e9,
            model.oedometerModulus(truth, kReferencePa) / 1e6,
            model.secantModulus(truth, kReferencePa) / 1e6,
            std::string(toString(result.status)).c_str(), result.parameters.frictionDeg,
            result.parameters.youngModulusPa / 1e9,
            model.oedometerModulus(result.parameters, kReferencePa) / 1e6, e.verified / 1e6,
            e.scatter / 1e6, 100.0 * e.verdict.standardError, e.verifiedRuns, result.runsUsed,
            result.oedometerRuns);
        EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
        EXPECT_TRUE(trulyWithin(model, request, result.parameters)) << result.explanation;
        EXPECT_EQ(e.verdict.settled, Settlement::Within);
        EXPECT_GE(e.verifiedRuns, request.budget.replicates);
        EXPECT_TRUE(e.reachable);
        EXPECT_LE(result.runsUsed, request.budget.maxRuns);
        // The verification's runs carry their packing's E_oed^ref.
        for (const Measurement& m : result.verification)
            EXPECT_TRUE(std::isfinite(m.response.oedometerModulusPa));
        // The intervals and sensitivities cover E_oed^ref like the other targets.
        EXPECT_NE(std::find(result.uncertainty.targets.begin(), result.uncertainty.targets.end(),
                            "E_oed_MPa"),
                  result.uncertainty.targets.end());
        EXPECT_TRUE(std::any_of(result.uncertainty.sensitivities.begin(),
                                result.uncertainty.sensitivities.end(),
                                [](const Sensitivity& s) { return s.target == "E_oed_MPa"; }));
        // The run budget counts the oedometer twins: half the runs.
        const int oedometers = expectEveryReferenceRunHasItsOedometer(lab);
        EXPECT_EQ(result.oedometerRuns, oedometers);
        EXPECT_EQ(result.runsUsed, lab.newRuns());
        EXPECT_EQ(2 * oedometers, lab.newRuns());
    }
}

// Over drawn truths and noise streams, each target moved anywhere inside its tolerance: a
// `converged` answer truly meets φ', E50^ref and E_oed^ref on the noise-free laws in ≥ 90 % of
// cases, most cases converge, and a reachable E_oed^ref is never called infeasible.
TEST(CalibrationOedometer, ConvergedAnswersTrulyMeetEveryTargetOverDrawnTruths) {
    constexpr int kCases = 40;
    std::mt19937_64 random(2424);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int converged = 0;
    int trulyMet = 0;
    int infeasible = 0;
    std::vector<double> runs;
    for (int k = 0; k < kCases; ++k) {
        HardeningSoilModel model;
        model.noiseStream = 3000 + static_cast<std::uint64_t>(k);
        ParticleParameters truth;
        truth.frictionDeg = 15.0 + 40.0 * unit(random);
        truth.youngModulusPa = std::pow(10.0, 8.7 + 1.6 * unit(random));
        CalibrationRequest request = requestAt(model, truth);
        const auto offset = [&] { return unit(random) - 0.5; };
        *request.targets.peakFrictionDeg += offset() * request.tolerances.frictionDeg;
        *request.targets.youngModulusPa *= 1.0 + offset() * request.tolerances.modulusRelative;
        *request.targets.oedometerModulusPa *=
            1.0 + offset() * request.tolerances.oedometerModulusRelative;
        HardeningSoilMeasurements lab(model);
        const CalibrationResult result = calibrate(request, lab);
        runs.push_back(result.runsUsed);
        if (result.status == CalibrationStatus::Converged) {
            ++converged;
            trulyMet += trulyWithin(model, request, result.parameters) ? 1 : 0;
        }
        infeasible += result.status == CalibrationStatus::Infeasible ? 1 : 0;
    }
    std::sort(runs.begin(), runs.end());
    std::printf("%d cases: %d converged, %d of them truly within; %d infeasible; median %g runs\n",
                kCases, converged, trulyMet, infeasible, runs[runs.size() / 2]);
    EXPECT_GE(converged, kCases * 3 / 4);
    EXPECT_GE(trulyMet, 0.9 * converged);
    EXPECT_EQ(infeasible, 0);
}

// E_oed^ref 1.8 × E50^ref where the laws give 0.86–1.35: E_p moves both alike, so with φ' and
// E50^ref held no parameter reaches it. Never converged; E_oed^ref is given up (or out of reach)
// with φ' and E50^ref still met on the noise-free laws; infeasible only with DEM evidence.
TEST(CalibrationOedometer, AnEoedToE50RatioTheContactsCannotGiveIsNotConverged) {
    HardeningSoilModel model;
    model.noiseStream = 88;
    const ParticleParameters truth{30.0, 3e9, 0.25, 0.0};
    CalibrationRequest request = requestAt(model, truth);
    request.targets.oedometerModulusPa = 1.8 * *request.targets.youngModulusPa;
    HardeningSoilMeasurements lab(model);
    const CalibrationResult result = calibrate(request, lab);
    const TargetOutcome& e = outcome(result, "E_oed_MPa");
    std::printf(
        "E_oed 1.8 x E50: %s, reachable %.3g-%.3g MPa, verified %.3g MPa (%d runs), "
        "relaxed %d, %d runs (%d oedometer)\n%s\n",
        std::string(toString(result.status)).c_str(), e.reachableMin / 1e6, e.reachableMax / 1e6,
        e.verified / 1e6, e.verifiedRuns, e.relaxed ? 1 : 0, result.runsUsed, result.oedometerRuns,
        result.explanation.c_str());
    EXPECT_NE(result.status, CalibrationStatus::Converged);
    EXPECT_FALSE(e.withinTolerance);
    EXPECT_NE(e.verdict.settled, Settlement::Within);
    EXPECT_TRUE(e.relaxed || !e.reachable);
    if (result.status == CalibrationStatus::Infeasible) {
        EXPECT_FALSE(result.evidence.empty());
    }
    // The explanation states the ratio the model gives against the targets'.
    EXPECT_NE(result.explanation.find("E_oed^ref/E50"), std::string::npos) << result.explanation;
    // The targets that can be met still are, on the noise-free laws.
    EXPECT_LE(std::abs(model.peakFriction(result.parameters) - *request.targets.peakFrictionDeg),
              request.tolerances.frictionDeg);
    EXPECT_TRUE(relativelyWithin(model.secantModulus(result.parameters, kReferencePa),
                                 *request.targets.youngModulusPa,
                                 request.tolerances.modulusRelative));
    EXPECT_EQ(result.oedometerRuns, expectEveryReferenceRunHasItsOedometer(lab));
}

// E_oed^ref alone, above what the bounds' stiffest grains give: out of reach with the range the
// model spans (the laws' own extreme inside it), never converged, and the E_p that would reach
// it by the model's E ∝ E_p^(1−m) (about the true one).
TEST(CalibrationOedometer, AnEoedAboveTheBoundsIsOutOfReachWithTheRangeAndTheRemedy) {
    HardeningSoilModel model;
    model.noiseStream = 99;
    CalibrationRequest request;
    request.targets.oedometerModulusPa = 60e6;
    request.targets.referenceConfiningPa = kReferencePa;
    request.bounds.frictionDeg[0] = 30.0;
    request.bounds.frictionDeg[1] = 30.0;
    request.bounds.youngModulusPa[0] = 300e6;
    request.bounds.youngModulusPa[1] = 1e9;
    request.budget.maxRuns = 30;
    HardeningSoilMeasurements lab(model);
    const CalibrationResult result = calibrate(request, lab);
    const TargetOutcome& e = outcome(result, "E_oed_MPa");
    const ParticleParameters stiffest{30.0, 1e9, 0.25, 0.0};
    const double ceiling = model.oedometerModulus(stiffest, kReferencePa);
    std::printf(
        "E_oed 60 MPa (the laws' ceiling %.3g MPa): %s, reachable %.3g-%.3g MPa, remedy "
        "%s %.3g MPa, %d runs (%d oedometer)\n%s\n",
        ceiling / 1e6, std::string(toString(result.status)).c_str(), e.reachableMin / 1e6,
        e.reachableMax / 1e6, e.remedy ? e.remedy->field.c_str() : "none",
        e.remedy ? e.remedy->value / 1e6 : NAN, result.runsUsed, result.oedometerRuns,
        result.explanation.c_str());
    EXPECT_NE(result.status, CalibrationStatus::Converged);
    EXPECT_FALSE(e.reachable);
    EXPECT_LT(e.reachableMax, 60e6 * (1.0 - request.tolerances.oedometerModulusRelative));
    EXPECT_NEAR(e.reachableMax / ceiling, 1.0, 0.15);
    if (result.status == CalibrationStatus::Infeasible) {
        EXPECT_FALSE(result.evidence.empty());
    }
    ASSERT_TRUE(e.remedy.has_value());
    EXPECT_EQ(e.remedy->field, "bounds.E_MPa");
    EXPECT_EQ(e.remedy->end, BoundsRemedy::End::Upper);
    // The E_p at which the laws give 60 MPa at φ_μ 30°, by bisection in ln E_p.
    double low = 1e9;
    double high = 1e12;
    for (int i = 0; i < 60; ++i) {
        const double mid = std::sqrt(low * high);
        (model.oedometerModulus({30.0, mid, 0.25, 0.0}, kReferencePa) < 60e6 ? low : high) = mid;
    }
    EXPECT_NEAR(std::log(e.remedy->value / low), 0.0, std::log(1.5));
    EXPECT_NE(result.explanation.find("E_oed^ref"), std::string::npos);
    EXPECT_EQ(result.oedometerRuns, expectEveryReferenceRunHasItsOedometer(lab));
}

// With m as well, every reference run has both twins: the shear run at σ2 and the oedometer.
TEST(CalibrationOedometer, WithMEveryReferenceRunHasBothTwins) {
    HardeningSoilModel model;
    model.noiseStream = 123;
    const ParticleParameters truth{30.0, 3e9, 0.25, 0.0};
    CalibrationRequest request = requestAt(model, truth);
    request.targets.stressExponent = model.stressExponent(truth);
    request.tolerances.stressExponent = 0.05;
    // Three runs per packing: four targets at 90 % jointly need more of them than three do.
    request.budget.maxRuns = 90;
    HardeningSoilMeasurements lab(model);
    const CalibrationResult result = calibrate(request, lab);
    std::printf("with m: %s, %d runs (%d oedometer)\n",
                std::string(toString(result.status)).c_str(), result.runsUsed,
                result.oedometerRuns);
    EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
    EXPECT_TRUE(trulyWithin(model, request, result.parameters));
    const std::vector<Measurement> runs = lab.everything();
    int reference = 0;
    for (const Measurement& m : runs) {
        if (m.request.test != MeasurementTest::Shear || m.request.confiningPa != kReferencePa)
            continue;
        ++reference;
        for (const auto& [test, stress] : {std::pair{MeasurementTest::Shear, 4.0 * kReferencePa},
                                           std::pair{MeasurementTest::Oedometer, kReferencePa}}) {
            EXPECT_TRUE(std::any_of(runs.begin(), runs.end(), [&](const Measurement& t) {
                return t.request.test == test && t.request.confiningPa == stress &&
                       t.request.seed == m.request.seed &&
                       t.request.parameters.frictionDeg == m.request.parameters.frictionDeg &&
                       t.request.parameters.youngModulusPa == m.request.parameters.youngModulusPa;
            }));
        }
    }
    EXPECT_EQ(3 * reference, lab.newRuns());
    EXPECT_EQ(result.oedometerRuns, reference);
}

// Without an E_oed^ref target nothing asks for an oedometer.
TEST(CalibrationOedometer, ARequestWithoutEoedAsksForNoOedometer) {
    HardeningSoilModel model;
    CalibrationRequest request = requestAt(model, {30.0, 3e9, 0.25, 0.0});
    request.targets.oedometerModulusPa.reset();
    request.budget.maxRuns = 20;
    HardeningSoilMeasurements lab(model);
    const CalibrationResult result = calibrate(request, lab);
    EXPECT_EQ(result.oedometerRuns, 0);
    for (const Measurement& m : lab.everything())
        EXPECT_EQ(m.request.test, MeasurementTest::Shear);
}

}  // namespace
}  // namespace graincal::calibration
