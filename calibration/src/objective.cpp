#include "objective.hpp"

#include <cmath>
#include <cstdio>

namespace graincal::calibration {

double modulusOf(const MacroResponse& response, ModulusDefinition definition) {
    switch (definition) {
        case ModulusDefinition::Initial:
            return response.initialModulusPa;
        case ModulusDefinition::Secant50:
            return response.secantModulus50Pa;
        case ModulusDefinition::UnloadReload:
            return response.unloadReloadModulusPa;
    }
    return kNotMeasured;
}

double frictionOf(const MacroResponse& response, FrictionDefinition definition) {
    switch (definition) {
        case FrictionDefinition::MeasuredPeak:
            return response.measuredPeakFrictionDeg;
        case FrictionDefinition::FittedPeak:
            return response.peakFrictionDeg;
        case FrictionDefinition::Residual:
            return response.residualFrictionDeg;
    }
    return kNotMeasured;
}

double poissonOf(const MacroResponse& response, PoissonDefinition definition) {
    switch (definition) {
        case PoissonDefinition::Initial:
            return response.poissonRatio;
        case PoissonDefinition::Secant50:
            return response.poissonSecant50;
        case PoissonDefinition::UnloadReload:
            return response.poissonUnloadReload;
    }
    return kNotMeasured;
}

}  // namespace graincal::calibration

namespace graincal::calibration::detail {

std::vector<TargetSpec> targetSpecs(const CalibrationRequest& request) {
    const CalibrationTargets& t = request.targets;
    const CalibrationTolerances& tol = request.tolerances;
    std::vector<TargetSpec> specs;
    auto add = [&](TargetKind kind, const char* name, double value, double tolerance,
                   double weight) {
        specs.push_back({kind, name, value, tolerance, weight, t.modulusDefinition,
                         t.frictionDefinition, t.poissonDefinition});
    };
    // friction_deg under the residual definition is the residual friction, under its own name.
    if (t.peakFrictionDeg) {
        add(t.frictionDefinition == FrictionDefinition::Residual ? TargetKind::ResidualFriction
                                                                 : TargetKind::PeakFriction,
            "friction_deg", *t.peakFrictionDeg, tol.frictionDeg, tol.frictionWeight);
    }
    if (t.residualFrictionDeg) {
        add(TargetKind::ResidualFriction, "residual_friction_deg", *t.residualFrictionDeg,
            tol.frictionDeg, tol.frictionWeight);
    }
    if (t.youngModulusPa) {
        add(TargetKind::Modulus, "E_MPa", *t.youngModulusPa, tol.modulusRelative,
            tol.modulusWeight);
    }
    if (t.stressExponent) {
        add(TargetKind::StressExponent, "m", *t.stressExponent, tol.stressExponent,
            tol.stressExponentWeight);
    }
    if (t.oedometerModulusPa) {
        add(TargetKind::OedometerModulus, "E_oed_MPa", *t.oedometerModulusPa,
            tol.oedometerModulusRelative, tol.oedometerModulusWeight);
    }
    if (t.poissonRatio) {
        add(TargetKind::Poisson, "poisson", *t.poissonRatio, tol.poisson, tol.poissonWeight);
    }
    if (t.dilatancyDeg) {
        add(TargetKind::Dilatancy, "psi_deg", *t.dilatancyDeg, tol.dilatancyDeg,
            tol.dilatancyWeight);
    }
    return specs;
}

std::optional<double> observedValue(const TargetSpec& target, const MacroResponse& response) {
    if (!response.ok) return std::nullopt;
    double value = 0.0;
    switch (target.kind) {
        case TargetKind::PeakFriction:
            value = frictionOf(response, target.friction);
            break;
        case TargetKind::ResidualFriction:
            value = response.residualFrictionDeg;
            break;
        case TargetKind::Modulus:
            value = modulusOf(response, target.modulus);
            if (!(value > 0.0)) return std::nullopt;
            break;
        case TargetKind::Poisson:
            value = poissonOf(response, target.poisson);
            break;
        case TargetKind::Dilatancy:
            value = response.dilatancyAngleDeg;
            break;
        case TargetKind::StressExponent:
            value = response.stressExponent;
            break;
        case TargetKind::OedometerModulus:
            value = response.oedometerModulusPa;
            if (!(value > 0.0)) return std::nullopt;
            break;
    }
    if (!std::isfinite(value)) return std::nullopt;
    return value;
}

double pairedStressExponent(double modulus1Pa, double confining1Pa, double modulus2Pa,
                            double confining2Pa) {
    if (!(modulus1Pa > 0.0) || !(modulus2Pa > 0.0) || !std::isfinite(modulus1Pa) ||
        !std::isfinite(modulus2Pa))
        return kNotMeasured;
    return std::log(modulus2Pa / modulus1Pa) / std::log(confining2Pa / confining1Pa);
}

double modelVariable(const TargetSpec& target, double value, const ParticleParameters& p) {
    return isModulus(target.kind) ? std::log(value / p.youngModulusPa) : value;
}

double responseValue(const TargetSpec& target, double modelled, const ParticleParameters& p) {
    return isModulus(target.kind) ? p.youngModulusPa * std::exp(modelled) : modelled;
}

double normalisedError(const TargetSpec& target, double value) {
    if (isModulus(target.kind)) {
        return std::log(value / target.value) / std::log1p(target.tolerance);
    }
    return (value - target.value) / target.tolerance;
}

double reportedError(const TargetSpec& target, double value) {
    if (isModulus(target.kind)) return value / target.value - 1.0;
    return value - target.value;
}

bool withinTolerance(const TargetSpec& target, double value) {
    return std::isfinite(value) &&
           std::abs(reportedError(target, value)) <= target.tolerance * (1.0 + 1e-12);
}

double weightedError(std::span<const TargetSpec> targets, std::span<const double> values) {
    double sum = 0.0;
    double weights = 0.0;
    for (std::size_t i = 0; i < targets.size(); ++i) {
        if (!calibrated(targets[i])) continue;
        const double e = normalisedError(targets[i], values[i]);
        sum += targets[i].weight * e * e;
        weights += targets[i].weight;
    }
    return std::sqrt(sum / weights);
}

std::string describeValue(const TargetSpec& target, double value) {
    char buffer[48];
    switch (target.kind) {
        case TargetKind::PeakFriction:
        case TargetKind::ResidualFriction:
        case TargetKind::Dilatancy:
            std::snprintf(buffer, sizeof buffer, "%.1f°", value);
            break;
        case TargetKind::Modulus:
        case TargetKind::OedometerModulus:
            return describeModulus(value);
        case TargetKind::Poisson:
        case TargetKind::StressExponent:
            std::snprintf(buffer, sizeof buffer, "%.3f", value);
            break;
    }
    return buffer;
}

std::string describeModulus(double pa) {
    char buffer[48];
    if (pa >= 1e12) {
        std::snprintf(buffer, sizeof buffer, "%.0f GPa", pa / 1e9);
    } else if (pa >= 1e9) {
        std::snprintf(buffer, sizeof buffer, "%.3g GPa", pa / 1e9);
    } else if (pa >= 1e6) {
        std::snprintf(buffer, sizeof buffer, "%.3g MPa", pa / 1e6);
    } else {
        std::snprintf(buffer, sizeof buffer, "%.3g kPa", pa / 1e3);
    }
    return buffer;
}

std::string describeDifference(const TargetSpec& target, double difference) {
    // Round-off (the scatter of identical replicates) reads as zero.
    if (std::abs(difference) < 1e-9) difference = 0.0;
    char buffer[48];
    switch (target.kind) {
        case TargetKind::PeakFriction:
        case TargetKind::ResidualFriction:
        case TargetKind::Dilatancy:
            std::snprintf(buffer, sizeof buffer, "%.3g°", difference);
            break;
        case TargetKind::Modulus:
        case TargetKind::OedometerModulus:
            std::snprintf(buffer, sizeof buffer, "%.3g %%", 100.0 * difference);
            break;
        case TargetKind::Poisson:
        case TargetKind::StressExponent:
            std::snprintf(buffer, sizeof buffer, "%.3g", difference);
            break;
    }
    return buffer;
}

std::string describeTarget(const TargetSpec& target) {
    switch (target.kind) {
        case TargetKind::PeakFriction:
            return target.friction == FrictionDefinition::MeasuredPeak ? "measured peak friction"
                                                                       : "peak friction";
        case TargetKind::ResidualFriction:
            return "residual friction";
        case TargetKind::Modulus:
            switch (target.modulus) {
                case ModulusDefinition::Initial:
                    return "E_initial";
                case ModulusDefinition::Secant50:
                    return "E50";
                case ModulusDefinition::UnloadReload:
                    return "E_ur";
            }
            return "E";
        case TargetKind::Poisson:
            switch (target.poisson) {
                case PoissonDefinition::Initial:
                    return "Poisson's ratio";
                case PoissonDefinition::Secant50:
                    return "Poisson's ratio ν50";
                case PoissonDefinition::UnloadReload:
                    return "Poisson's ratio ν_ur";
            }
            return "Poisson's ratio";
        case TargetKind::Dilatancy:
            return "dilatancy angle ψ";
        case TargetKind::StressExponent:
            return "E50's stress exponent m";
        case TargetKind::OedometerModulus:
            return "E_oed^ref";
    }
    return "target";
}

}  // namespace graincal::calibration::detail
