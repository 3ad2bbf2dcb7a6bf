// Calibrations by the dilatancy angle ψ (issue 23) against HardeningSoilModel: ψ by a law outside
// the model's trend family (an exponential-power rise in φ_μ, slower than the peak's, times a
// tanh in E_p, never above 24°), scattering between study-sized packings by 0.9° (DEM's, from the
// soil report's 3 packings), 60 % correlated run by run with the packing's friction. The
// calibration recovers truths it was not told, meeting φ', E50^ref and ψ on the noise-free laws;
// a ψ above what the laws give is out of reach with the range the model spans, and never
// `converged`; bad ψ fields are refused before any run, naming them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "graincal/calibration/request_spec.hpp"
#include "graincal/contract/calibration_request_table.hpp"
#include "graincal/contract/spec_error.hpp"
#include "request_refusals.hpp"
#include "result_lookups.hpp"
#include "synthetic_measurements.hpp"

namespace graincal::calibration {
namespace {

using testing::HardeningSoilMeasurements;
using testing::HardeningSoilModel;
using testing::outcome;

constexpr double kReferencePa = 100e3;

/// φ', E50^ref and ψ as the noise-free laws give them at `truth` (E50 only with `modulus`).
CalibrationRequest requestAt(const HardeningSoilModel& model, const ParticleParameters& truth,
                             bool modulus = true) {
    CalibrationRequest r;
    r.targets.peakFrictionDeg = model.peakFriction(truth);
    if (modulus) r.targets.youngModulusPa = model.secantModulus(truth, kReferencePa);
    r.targets.dilatancyDeg = model.dilatancy(truth);
    r.targets.referenceConfiningPa = kReferencePa;
    r.tolerances.frictionDeg = 1.0;
    r.tolerances.modulusRelative = 0.10;
    r.tolerances.dilatancyDeg = 2.0;
    testing::searchTheStudyBounds(r);
    r.budget.maxRuns = 60;
    r.budget.replicates = 3;
    return r;
}

bool trulyWithin(const HardeningSoilModel& model, const CalibrationRequest& r,
                 const ParticleParameters& p) {
    bool ok =
        std::abs(model.peakFriction(p) - *r.targets.peakFrictionDeg) <= r.tolerances.frictionDeg &&
        std::abs(model.dilatancy(p) - *r.targets.dilatancyDeg) <= r.tolerances.dilatancyDeg;
    if (r.targets.youngModulusPa)
        ok = ok && std::abs(model.secantModulus(p, kReferencePa) / *r.targets.youngModulusPa -
                            1.0) <= r.tolerances.modulusRelative;
    return ok;
}

// The lab's ψ scatters as DEM's does at the study's size, and shares some of friction's.
TEST(CalibrationDilatancy, TheLabsScatterIsDemsAtTheStudysSize) {
    HardeningSoilModel model;
    const ParticleParameters truth{30.0, 800e6, 0.25, 0.0};
    std::vector<double> psi;
    std::vector<double> phi;
    for (std::uint64_t seed = 1; seed <= 400; ++seed) {
        MeasurementRequest r;
        r.parameters = truth;
        r.seed = seed;
        r.confiningPa = kReferencePa;
        const MacroResponse m = model.respond(r);
        psi.push_back(m.dilatancyAngleDeg - model.dilatancy(truth));
        phi.push_back(m.peakFrictionDeg - model.peakFriction(truth));
    }
    const auto sd = [](const std::vector<double>& x) {
        double s = 0.0;
        for (double v : x)
            s += v * v;
        return std::sqrt(s / static_cast<double>(x.size()));
    };
    double covariance = 0.0;
    for (std::size_t k = 0; k < psi.size(); ++k)
        covariance += psi[k] * phi[k];
    covariance /= static_cast<double>(psi.size());
    const double correlation = covariance / (sd(psi) * sd(phi));
    std::printf(
        "psi at phi_mu 30, E_p 800 MPa: law %.2f deg, SD %.2f deg, correlation with phi "
        "%.2f\n",
        model.dilatancy(truth), sd(psi), correlation);
    EXPECT_NEAR(sd(psi), 0.9, 0.1);
    EXPECT_NEAR(correlation, HardeningSoilModel::kDilatancyWithFriction, 0.1);
    // Outside the surrogate's family, and below what the request allows.
    EXPECT_LT(model.dilatancy({70.0, 100e9, 0.25, 0.0}), 24.0);
    EXPECT_NEAR(model.dilatancy({0.0, 1e9, 0.25, 0.0}), 0.0, 1e-12);
}

TEST(CalibrationDilatancy, RecoversATruthByFrictionE50refAndPsi) {
    struct Case {
        ParticleParameters truth;
        bool modulus;
    };
    const Case cases[] = {{{30.0, 800e6, 0.25, 0.0}, true},
                          {{45.0, 3e9, 0.25, 0.0}, true},
                          {{20.0, 20e9, 0.25, 0.0}, true},
                          {{35.0, 1.5e9, 0.25, 0.0}, false}};
    std::uint64_t stream = 0;
    for (const Case& c : cases) {
        HardeningSoilModel model;
        model.noiseStream = ++stream;
        const CalibrationRequest request = requestAt(model, c.truth, c.modulus);
        HardeningSoilMeasurements lab(model);
        const CalibrationResult result = calibrate(request, lab);
        const TargetOutcome& psi = outcome(result, "psi_deg");
        std::printf(
            "truth phi_mu %.0f E_p %.3g GPa (psi %.2f)%s: %s, phi_mu %.1f E_p %.3g GPa "
            "(true psi %.2f), psi verified %.2f +- %.2f (SE %.2f, %d runs), %d runs\n",
            c.truth.frictionDeg, c.truth.youngModulusPa / 1e9, model.dilatancy(c.truth),
            c.modulus ? "" : " without E50", std::string(toString(result.status)).c_str(),
            result.parameters.frictionDeg, result.parameters.youngModulusPa / 1e9,
            model.dilatancy(result.parameters), psi.verified, psi.scatter,
            psi.verdict.standardError, psi.verifiedRuns, result.runsUsed);
        EXPECT_EQ(result.status, CalibrationStatus::Converged) << result.explanation;
        EXPECT_TRUE(trulyWithin(model, request, result.parameters)) << result.explanation;
        EXPECT_EQ(psi.verdict.settled, Settlement::Within);
        EXPECT_GE(psi.verifiedRuns, request.budget.replicates);
        EXPECT_TRUE(psi.reachable);
        EXPECT_LE(result.runsUsed, request.budget.maxRuns);
        // The intervals and sensitivities cover ψ like the other targets.
        const auto& targets = result.uncertainty.targets;
        EXPECT_NE(std::find(targets.begin(), targets.end(), "psi_deg"), targets.end());
        EXPECT_TRUE(std::any_of(result.uncertainty.sensitivities.begin(),
                                result.uncertainty.sensitivities.end(),
                                [](const Sensitivity& s) { return s.target == "psi_deg"; }));
        // ψ is a target here: no interval asks for dilatancy as one that would pin it.
        for (const ParameterInterval& i : result.uncertainty.intervals)
            EXPECT_EQ(std::find(i.wouldPin.begin(), i.wouldPin.end(), "dilatancy"),
                      i.wouldPin.end());
        // ψ asks for no other runs: every run is at the reference stress.
        for (const Measurement& m : lab.everything())
            EXPECT_EQ(m.request.confiningPa, kReferencePa);
    }
}

// Over drawn truths and noise streams, each target moved anywhere inside its tolerance: a
// `converged` answer truly meets φ', E50^ref and ψ on the noise-free laws in ≥ 90 % of cases,
// most cases converge, and a reachable ψ is never called infeasible. E's tolerance is the drawn
// studies' 15 % (testing::drawnRequest): at 10 % this lab's E50 (9 % per packing, 85 % of it the
// packing's) is missed by 11-13 % in 3-4 of 40 cases with or without a ψ target, the same cases.
TEST(CalibrationDilatancy, ConvergedAnswersTrulyMeetEveryTargetOverDrawnTruths) {
    constexpr int kCases = 40;
    std::mt19937_64 random(2525);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int converged = 0;
    int trulyMet = 0;
    int dilatancyMet = 0;
    int infeasible = 0;
    std::vector<double> runs;
    for (int k = 0; k < kCases; ++k) {
        HardeningSoilModel model;
        model.noiseStream = 3000 + static_cast<std::uint64_t>(k);
        ParticleParameters truth;
        truth.frictionDeg = 15.0 + 40.0 * unit(random);
        truth.youngModulusPa = std::pow(10.0, 8.7 + 1.6 * unit(random));
        CalibrationRequest request = requestAt(model, truth);
        request.tolerances.modulusRelative = 0.15;
        const auto offset = [&] { return unit(random) - 0.5; };
        *request.targets.peakFrictionDeg += offset() * request.tolerances.frictionDeg;
        *request.targets.youngModulusPa *= 1.0 + offset() * request.tolerances.modulusRelative;
        *request.targets.dilatancyDeg += offset() * request.tolerances.dilatancyDeg;
        HardeningSoilMeasurements lab(model);
        const CalibrationResult result = calibrate(request, lab);
        runs.push_back(result.runsUsed);
        if (result.status == CalibrationStatus::Converged) {
            ++converged;
            const bool met = trulyWithin(model, request, result.parameters);
            trulyMet += met ? 1 : 0;
            dilatancyMet +=
                std::abs(model.dilatancy(result.parameters) - *request.targets.dilatancyDeg) <=
                        request.tolerances.dilatancyDeg
                    ? 1
                    : 0;
            if (!met) {
                const ParticleParameters& p = result.parameters;
                std::printf(
                    "case %d not truly within: phi' %+.2f, E50 %+.3f, psi %+.2f (in "
                    "tolerances: %.2f, %.3f, %.2f)\n",
                    k, model.peakFriction(p) - *request.targets.peakFrictionDeg,
                    model.secantModulus(p, kReferencePa) / *request.targets.youngModulusPa - 1.0,
                    model.dilatancy(p) - *request.targets.dilatancyDeg,
                    request.tolerances.frictionDeg, request.tolerances.modulusRelative,
                    request.tolerances.dilatancyDeg);
            }
        }
        infeasible += result.status == CalibrationStatus::Infeasible ? 1 : 0;
    }
    std::sort(runs.begin(), runs.end());
    std::printf(
        "%d cases: %d converged, %d of them truly within (%d on psi); %d infeasible; "
        "median %g runs\n",
        kCases, converged, trulyMet, dilatancyMet, infeasible, runs[runs.size() / 2]);
    EXPECT_GE(converged, kCases * 3 / 4);
    EXPECT_GE(trulyMet, 0.9 * converged);
    EXPECT_GE(dilatancyMet, 0.95 * converged);
    EXPECT_EQ(infeasible, 0);
}

TEST(CalibrationDilatancy, APsiAboveWhatTheLawsGiveIsOutOfReachNotConverged) {
    HardeningSoilModel model;
    model.noiseStream = 91;
    const ParticleParameters truth{30.0, 800e6, 0.25, 0.0};
    CalibrationRequest request = requestAt(model, truth);
    request.targets.dilatancyDeg = 30.0;  // the laws stay below 24°
    HardeningSoilMeasurements lab(model);
    const CalibrationResult result = calibrate(request, lab);
    const TargetOutcome& psi = outcome(result, "psi_deg");
    std::printf("psi 30: %s, reachable %.2f-%.2f, verified %.2f (%d runs), %d runs\n%s\n",
                std::string(toString(result.status)).c_str(), psi.reachableMin, psi.reachableMax,
                psi.verified, psi.verifiedRuns, result.runsUsed, result.explanation.c_str());
    EXPECT_NE(result.status, CalibrationStatus::Converged);
    EXPECT_FALSE(psi.reachable);
    // The range is the model's over the bounds: below 30° by more than the tolerance, near the
    // laws' own ceiling (about 23.8° at φ_μ 70°, E_p 100 GPa).
    EXPECT_LT(psi.reachableMax, 30.0 - request.tolerances.dilatancyDeg);
    EXPECT_GT(psi.reachableMax, 19.0);
    EXPECT_LT(psi.reachableMax, 27.0);
    EXPECT_NE(psi.verdict.settled, Settlement::Within);
    if (result.status == CalibrationStatus::Infeasible) {
        EXPECT_FALSE(result.evidence.empty());
    }
    // The explanation gives the range the model spans and what would reach it: no bound of the
    // particles' does by the model's trend (rolling resistance is shut, φ_μ reaches 70°), so it
    // names the sample's density.
    EXPECT_NE(result.explanation.find("is out of reach within the bounds: the model spans"),
              std::string::npos)
        << result.explanation;
    if (psi.remedy) {
        EXPECT_TRUE(psi.remedy->field == "bounds.friction_deg" ||
                    psi.remedy->field == "bounds.rolling_resistance");
        EXPECT_EQ(psi.remedy->end, BoundsRemedy::End::Upper);
    } else {
        EXPECT_NE(result.explanation.find("sample.relative_density"), std::string::npos)
            << result.explanation;
    }
    // The targets that can be met still are, on the noise-free laws.
    EXPECT_LE(std::abs(model.peakFriction(result.parameters) - *request.targets.peakFrictionDeg),
              request.tolerances.frictionDeg);
    EXPECT_LE(std::abs(model.secantModulus(result.parameters, kReferencePa) /
                           *request.targets.youngModulusPa -
                       1.0),
              request.tolerances.modulusRelative);
}

// A request without ψ runs exactly what it ran before: the same requests in the same order as
// the same request on a laboratory that measures no ψ at all.
TEST(CalibrationDilatancy, ARequestWithoutPsiMakesTheSameRuns) {
    struct NoDilatancy {
        HardeningSoilModel model;
        MacroResponse respond(const MeasurementRequest& r) const {
            MacroResponse out = model.respond(r);
            out.dilatancyAngleDeg = kNotMeasured;
            return out;
        }
    };
    HardeningSoilModel model;
    model.noiseStream = 5;
    CalibrationRequest request = requestAt(model, {30.0, 3e9, 0.25, 0.0});
    request.targets.dilatancyDeg.reset();
    HardeningSoilMeasurements with(model);
    testing::ModelMeasurements<NoDilatancy> without(NoDilatancy{model});
    const CalibrationResult a = calibrate(request, with);
    const CalibrationResult b = calibrate(request, without);
    const auto runsOf = [](const std::vector<Measurement>& runs) {
        std::vector<MeasurementRequest> out;
        for (const Measurement& m : runs)
            out.push_back(m.request);
        return out;
    };
    const auto ra = runsOf(with.everything());
    const auto rb = runsOf(without.everything());
    ASSERT_EQ(ra.size(), rb.size());
    for (std::size_t k = 0; k < ra.size(); ++k) {
        EXPECT_EQ(ra[k].seed, rb[k].seed) << k;
        EXPECT_EQ(ra[k].parameters.frictionDeg, rb[k].parameters.frictionDeg) << k;
        EXPECT_EQ(ra[k].parameters.youngModulusPa, rb[k].parameters.youngModulusPa) << k;
        EXPECT_EQ(ra[k].confiningPa, rb[k].confiningPa) << k;
    }
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.runsUsed, b.runsUsed);
    EXPECT_EQ(a.parameters.frictionDeg, b.parameters.frictionDeg);
    EXPECT_EQ(a.parameters.youngModulusPa, b.parameters.youngModulusPa);
    EXPECT_EQ(a.targets.size(), b.targets.size());
}

CalibrationRequest validRequest() {
    CalibrationRequest r;
    r.targets.peakFrictionDeg = 30.0;
    r.targets.dilatancyDeg = 12.0;
    return r;
}

std::string refusal(const std::function<void(CalibrationRequest&)>& change) {
    return testing::refusalOf(validRequest(), change);
}

TEST(CalibrationDilatancy, RefusesABadPsiTargetNamingTheField) {
    EXPECT_EQ(refusal([](CalibrationRequest&) {}), "(accepted)");
    // ψ alone is a target; 0 is critical state.
    EXPECT_EQ(refusal([](CalibrationRequest& r) {
                  r.targets.peakFrictionDeg.reset();
                  r.targets.dilatancyDeg = 0.0;
              }),
              "(accepted)");
    EXPECT_REFUSED_NAMING("targets.psi_deg",
                          [](CalibrationRequest& r) { r.targets.dilatancyDeg = -1.0; });
    EXPECT_REFUSED_NAMING("targets.psi_deg",
                          [](CalibrationRequest& r) { r.targets.dilatancyDeg = 45.0; });
    EXPECT_REFUSED_NAMING("targets.psi_deg",
                          [](CalibrationRequest& r) { r.targets.dilatancyDeg = NAN; });
    EXPECT_REFUSED_NAMING("tolerances.psi_deg",
                          [](CalibrationRequest& r) { r.tolerances.dilatancyDeg = 0.0; });
    EXPECT_REFUSED_NAMING("tolerances.psi_deg",
                          [](CalibrationRequest& r) { r.tolerances.dilatancyDeg = -2.0; });
    EXPECT_REFUSED_NAMING("weights.psi",
                          [](CalibrationRequest& r) { r.tolerances.dilatancyWeight = -1.0; });
    // ψ weighing 0 beside nothing else weighed: nothing to calibrate.
    EXPECT_REFUSED_NAMING("weights", [](CalibrationRequest& r) {
        r.targets.peakFrictionDeg.reset();
        r.tolerances.dilatancyWeight = 0.0;
    });
}

TEST(CalibrationDilatancy, CalibrateRefusesABadPsiBeforeRunningAnything) {
    HardeningSoilMeasurements lab;
    CalibrationRequest r = validRequest();
    r.targets.dilatancyDeg = 50.0;
    EXPECT_THROW(calibrate(r, lab), std::invalid_argument);
    EXPECT_EQ(lab.calls(), 0);
}

std::string refusedPointer(const nlohmann::json& spec) {
    try {
        calibration::readCalibrationSpec(spec);
    } catch (const contract::SpecError& e) {
        return e.field();
    }
    return "(accepted)";
}

TEST(CalibrationDilatancy, TheServiceRefusesABadPsiWithItsPointer) {
    EXPECT_EQ(refusedPointer({{"targets", {{"psi_deg", 12}}}}), "(accepted)");
    EXPECT_EQ(refusedPointer({{"targets", {{"psi_deg", 45}}}}), "/targets/psi_deg");
    EXPECT_EQ(refusedPointer({{"targets", {{"psi_deg", -0.5}}}}), "/targets/psi_deg");
    EXPECT_EQ(refusedPointer({{"targets", {{"psi_deg", "12"}}}}), "/targets/psi_deg");
    EXPECT_EQ(refusedPointer({{"targets", {{"psi_deg", 12}}}, {"tolerances", {{"psi_deg", 0}}}}),
              "/tolerances/psi_deg");
    EXPECT_EQ(refusedPointer({{"targets", {{"psi_deg", 12}}}, {"weights", {{"psi", -1}}}}),
              "/weights/psi");
    const auto read =
        calibration::readCalibrationSpec({{"targets", {{"friction_deg", 28}, {"psi_deg", 14.5}}},
                                          {"tolerances", {{"psi_deg", 1.5}}},
                                          {"weights", {{"psi", 2}}}})
            .request;
    EXPECT_EQ(read.targets.dilatancyDeg, 14.5);
    EXPECT_EQ(read.tolerances.dilatancyDeg, 1.5);
    EXPECT_EQ(read.tolerances.dilatancyWeight, 2.0);
}

TEST(CalibrationDilatancy, TheStructsDefaultsAreTheTables) {
    const auto& table = contract::detail::calibrationRequestTable();
    auto fallback = [&](const char* pointer) { return *table.row(pointer).fallback.at({}); };
    const CalibrationRequest structs;
    EXPECT_EQ(structs.tolerances.dilatancyDeg, fallback("/tolerances/psi_deg"));
    EXPECT_EQ(structs.tolerances.dilatancyWeight, fallback("/weights/psi"));
    EXPECT_TRUE(fallback("/targets/psi_deg").is_null());
    const auto served =
        calibration::readCalibrationSpec({{"targets", {{"friction_deg", 30}}}}).request;
    EXPECT_FALSE(served.targets.dilatancyDeg.has_value());
    EXPECT_EQ(served.tolerances.dilatancyDeg, structs.tolerances.dilatancyDeg);
}

}  // namespace
}  // namespace graincal::calibration
