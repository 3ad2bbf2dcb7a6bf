#include "graincal/interpretation/hyperbola_pulse.hpp"

#include <cmath>

#include "curve_terms.hpp"
#include "hyperbola_pulse_fit.hpp"

namespace graincal::interpretation {

double HyperbolaPulse::value(double strain) const {
    return detail::hyperbola(strain, hyperbolaSlope, hyperbolaAsymptote) +
           pulseAmplitude * detail::pulseValue(strain, pulseStrain, pulseExponent);
}

double HyperbolaPulse::slope(double strain) const {
    return detail::hyperbolaSlope(strain, hyperbolaSlope, hyperbolaAsymptote) +
           pulseAmplitude * detail::pulseSlope(strain, pulseStrain, pulseExponent);
}

namespace detail {

namespace {

/// LM's parameter vector: s and r (magnitudes on the branch), then c and the pulse's strain
/// scale and exponent in the curve's slots.
struct ParameterLayout {
    double sign;
    Eigen::Index strainSlot;
    Eigen::Index exponentSlot;

    ParameterLayout(double branchSign, PulseSlots slots)
        : sign(branchSign),
          strainSlot(slots == PulseSlots::StrainThenExponent ? 3 : 4),
          exponentSlot(slots == PulseSlots::StrainThenExponent ? 4 : 3) {}

    Eigen::VectorXd parameters(const HyperbolaPulse& start, bool withPulse) const {
        Eigen::VectorXd p(withPulse ? kHyperbolaPulseParameters : kHyperbolaParameters);
        p[0] = start.hyperbolaSlope;
        p[1] = start.hyperbolaAsymptote;
        if (withPulse) {
            p[2] = start.pulseAmplitude;
            p[strainSlot] = start.pulseStrain;
            p[exponentSlot] = start.pulseExponent;
        }
        return p;
    }

    HyperbolaPulse model(const Eigen::VectorXd& p) const {
        HyperbolaPulse model;
        model.hyperbolaSlope = sign * p[0];
        model.hyperbolaAsymptote = sign * p[1];
        if (p.size() == static_cast<Eigen::Index>(kHyperbolaPulseParameters)) {
            model.pulseAmplitude = p[2];
            model.pulseStrain = p[strainSlot];
            model.pulseExponent = p[exponentSlot];
        }
        return model;
    }

    std::vector<ParameterRange> ranges(const CurveSketch& sketch,
                                       const HyperbolaPulseProblem& problem, bool withPulse) const {
        std::vector<ParameterRange> ranges = {
            problem.slope,
            {1e-3 * sketch.valueScale, 1e3 * sketch.valueScale, ParameterScale::Logarithmic}};
        if (!withPulse) return ranges;
        const double strainMax = sketch.strainMax;
        // b from two strain spacings (narrower would fit one or two records' noise) to 10 ε_max;
        // a ≥ 1, since a < 1 puts a cusp at the origin and makes s + c an artefact of the first
        // record.
        ranges.resize(kHyperbolaPulseParameters);
        ranges[2] = problem.amplitude;
        ranges[static_cast<std::size_t>(strainSlot)] = {
            std::max(1e-3 * strainMax, sketch.resolvableStrain), 10.0 * strainMax,
            ParameterScale::Logarithmic};
        ranges[static_cast<std::size_t>(exponentSlot)] = {1.0, 30.0, ParameterScale::Logarithmic};
        return ranges;
    }

    CurveModelFunctions functions(bool withPulse) const {
        const double s = sign;
        if (!withPulse) {
            return {[s](double e, const Eigen::VectorXd& p) {
                        return hyperbola(e, s * p[0], s * p[1]);
                    },
                    [s](double e, const Eigen::VectorXd& p, Eigen::Ref<Eigen::VectorXd> g) {
                        hyperbolaGradient(e, s * p[0], s * p[1], g[0], g[1]);
                        g[0] *= s;
                        g[1] *= s;
                    }};
        }
        const Eigen::Index strain = strainSlot;
        const Eigen::Index exponent = exponentSlot;
        return {[s, strain, exponent](double e, const Eigen::VectorXd& p) {
                    return hyperbola(e, s * p[0], s * p[1]) +
                           p[2] * pulseValue(e, p[strain], p[exponent]);
                },
                [s, strain, exponent](double e, const Eigen::VectorXd& p,
                                      Eigen::Ref<Eigen::VectorXd> g) {
                    hyperbolaGradient(e, s * p[0], s * p[1], g[0], g[1]);
                    g[0] *= s;
                    g[1] *= s;
                    const PulseTerms terms = pulse(e, p[strain], p[exponent]);
                    g[2] = terms.value;
                    g[strain] = p[2] * terms.dStrainScale;
                    g[exponent] = p[2] * terms.dExponent;
                }};
    }
};

struct Candidate {
    HyperbolaPulse model;
    FitQuality quality;
};

Candidate assess(const CurveSketch& sketch, const LeastSquaresSolution& solution,
                 const ParameterLayout& layout, std::size_t parameterCount) {
    Candidate candidate;
    candidate.quality.pointCount = sketch.strain.size();
    candidate.quality.parameterCount = parameterCount;
    if (!solution.found) {
        candidate.quality.message = "no starting point gave a finite fit";
        return candidate;
    }
    candidate.model = layout.model(solution.parameters);
    std::vector<double> predicted(sketch.strain.size());
    for (std::size_t i = 0; i < predicted.size(); ++i) {
        predicted[i] = candidate.model.value(sketch.strain[i]);
    }
    FitQuality& quality = candidate.quality;
    quality = assessFit(sketch.value, predicted, parameterCount);
    if (quality.ok && !(quality.rSquared > 0.0)) {
        quality.ok = false;
        quality.message = std::isnan(quality.rSquared)
                              ? "the data have no spread: R² is undefined"
                              : "the model explains less than the mean of the data";
    } else if (quality.ok && !solution.converged) {
        quality.message = "Levenberg–Marquardt stopped on its evaluation budget";
    }
    return candidate;
}

Candidate fitBranch(const CurveSketch& sketch, const HyperbolaPulseProblem& problem, double sign,
                    bool withPulse) {
    const ParameterLayout layout(sign, problem.pulseSlots);
    std::vector<Eigen::VectorXd> starts;
    for (const HyperbolaPulse& start :
         withPulse ? problem.pulseStarts(sign) : problem.hyperbolaStarts(sign)) {
        starts.push_back(layout.parameters(start, withPulse));
    }
    const auto solution =
        fitBoundedLeastSquares(layout.functions(withPulse), sketch.strain, sketch.value,
                               layout.ranges(sketch, problem, withPulse), starts);
    return assess(sketch, solution, layout,
                  withPulse ? kHyperbolaPulseParameters : kHyperbolaParameters);
}

/// The branch that fits, the one with the smaller residual when several do.
Candidate fitBranches(const CurveSketch& sketch, const HyperbolaPulseProblem& problem,
                      bool withPulse) {
    Candidate best = fitBranch(sketch, problem, problem.branchSigns.front(), withPulse);
    for (std::size_t i = 1; i < problem.branchSigns.size(); ++i) {
        Candidate other = fitBranch(sketch, problem, problem.branchSigns[i], withPulse);
        if (!other.quality.ok) continue;
        if (!best.quality.ok ||
            other.quality.rootMeanSquareError < best.quality.rootMeanSquareError) {
            best = std::move(other);
        }
    }
    return best;
}

}  // namespace

HyperbolaPulseFit fitHyperbolaPulse(const CurveSketch& sketch,
                                    const HyperbolaPulseProblem& problem) {
    const Candidate hyperbola = fitBranches(sketch, problem, false);
    const Candidate withPulse = fitBranches(sketch, problem, true);
    HyperbolaPulseFit fit;
    fit.hyperbola = hyperbola.model;
    fit.hyperbolaQuality = hyperbola.quality;
    fit.withPulse = withPulse.model;
    fit.withPulseQuality = withPulse.quality;
    fit.pulseKept = richerModelIsJustified(hyperbola.quality, withPulse.quality,
                                           kHyperbolaPulseParameters - kHyperbolaParameters);
    const Candidate& kept = fit.pulseKept ? withPulse : hyperbola;
    fit.model = kept.model;
    fit.quality = kept.quality;
    return fit;
}

HyperbolaPulseFit nothingToFit(const CurveSketch& sketch, const std::string& why) {
    HyperbolaPulseFit fit;
    fit.quality.pointCount = sketch.strain.size();
    fit.quality.message = why;
    fit.hyperbolaQuality = fit.withPulseQuality = fit.quality;
    return fit;
}

double pulseAmplitudeOnRemainder(const CurveSketch& sketch, double slope, double asymptote,
                                 double pulseStrain, double pulseExponent) {
    double spp = 0.0;
    double spr = 0.0;
    for (std::size_t i = 0; i < sketch.strain.size(); ++i) {
        const double phi = pulseValue(sketch.strain[i], pulseStrain, pulseExponent);
        const double r = sketch.value[i] - hyperbola(sketch.strain[i], slope, asymptote);
        spp += phi * phi;
        spr += phi * r;
    }
    return spp > 0.0 ? spr / spp : 0.0;
}

void requireFittableCurve(std::span<const double> axialStrain, const char* valueName,
                          std::span<const double> values, const char* curve) {
    requireSameLength("axialStrain", axialStrain, valueName, values);
    requireAtLeast("axialStrain", axialStrain, kHyperbolaPulseParameters + 1,
                   std::string("to fit the five-parameter ") + curve + " model");
    requireFinite("axialStrain", axialStrain);
    requireFinite(valueName, values);
}

}  // namespace detail

}  // namespace graincal::interpretation
