#pragma once
// Curves of the virtual tests in closed form, with a deterministic ripple: input for the tests
// of what is read from curves (the lab report, its fields), independent of the engine.

#include "graincal/lab/oedometer.hpp"
#include "graincal/lab/shear_test.hpp"

#include <cmath>

namespace graincal::lab::testing {

/// A dense sand's stage in closed form with a deterministic ripple, so the fits have scatter to
/// work through: q hardens to a peak and softens, εv contracts then dilates.
inline lab::ShearStage syntheticStage(double confiningPa) {
    lab::ShearStage stage;
    stage.confiningPa = confiningPa;
    stage.strainRate = 0.05;
    stage.maxInertialNumber = 4e-4;
    stage.isotropicPorosity = 0.17;
    stage.isotropicCoordinationNumber = 3.9;
    stage.isotropicSteps = 4000;
    stage.shearSteps = 20000;
    stage.timeStep = 1e-7;
    const double scale = confiningPa / 100e3;
    // Denser near the origin, where the initial tangents are read.
    for (int k = 0; k <= 60; ++k) {
        const double e = 0.15 * (k / 60.0) * (k / 60.0);
        const double ripple = 1 + 0.01 * std::sin(7.3 * k);
        const double q = scale * (e / (1 / 60e6 + e / 150e3) + 4e6 * e * std::exp(-e / 0.03)) *
                         ripple * std::pow(scale, -0.4);
        lab::ShearRecord r;
        r.axialStrain = e;
        r.lateralStrain = -0.3 * e + 4 * e * e;
        r.volumetricStrain = 0.35 * e - 9 * e * e + 2e-5 * std::sin(5.1 * k);
        r.sigma3Pa = confiningPa;
        r.deviatorPa = q;
        r.sigma1Pa = confiningPa + q;
        r.porosity = 0.17 + 0.2 * e;
        r.coordinationNumber = 3.9 - 4 * e;
        r.unbalancedForce = 0.01;
        r.inertialNumber = 4e-4;
        stage.curve.push_back(r);
    }
    return stage;
}

inline lab::OedometerResult syntheticOedometer() {
    lab::OedometerResult result;
    const double e0 = 0.62;
    auto stageAt = [&](double stressPa, bool unloading, double voidRatio) {
        lab::OedometerStage s;
        s.goalStressPa = stressPa;
        s.verticalStressPa = stressPa * (1 + 0.002 * std::sin(stressPa));
        s.bottomStressPa = s.verticalStressPa;
        s.lateralStressPa = 0.45 * stressPa;
        s.voidRatio = voidRatio;
        s.strain = (e0 - voidRatio) / (1 + e0);
        s.voidRatioFromStrain = e0 - (1 + e0) * s.strain;
        s.porosity = voidRatio / (1 + voidRatio);
        s.coordinationNumber = 4.2;
        s.mechanicalCoordinationNumber = 4.0;
        s.meanOverlapRatio = 1e-4 * std::cbrt(stressPa / 1e3);
        s.unbalancedForce = 0.005;
        s.unloading = unloading;
        s.steps = 3000;
        return s;
    };
    // Recompression (κ = 0.01) up to σp = 64 kPa, then the virgin line (λ = 0.09).
    auto virgin = [&](double stressPa) {
        const double l = std::log10(stressPa / 1e3);
        return l < std::log10(64.0) ? e0 - 0.01 * l
                                    : e0 - 0.01 * std::log10(64.0) - 0.09 * (l - std::log10(64.0));
    };
    for (double kPa = 1; kPa <= 1024; kPa *= 2)
        result.stages.push_back(stageAt(kPa * 1e3, false, virgin(kPa * 1e3)));
    const double top = virgin(1024e3);
    for (double kPa : {512.0, 256.0})
        result.stages.push_back(stageAt(kPa * 1e3, true, top + 0.012 * std::log10(1024.0 / kPa)));
    result.steps = 3000 * static_cast<std::int64_t>(result.stages.size());
    result.timeStep = 1e-7;
    return result;
}

/// A stage that stopped after a few records: too short for any fit.
inline lab::ShearStage shortStage(double confiningPa) {
    lab::ShearStage stage = syntheticStage(confiningPa);
    stage.curve.resize(3);
    return stage;
}

}  // namespace graincal::lab::testing
