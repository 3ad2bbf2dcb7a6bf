#pragma once
// The two building blocks shared by the deviator (eq. 4.10) and volumetric (eq. 4.11) models,
// with the derivatives the fits need:
//     hyperbola   H(ε; s, r) = ε / (1/s + ε/r)        initial slope s, asymptote r
//     pulse       P(ε; g, f) = ε · exp(−(|ε|/g)^f)    initial slope 1, maximum at g · f^(−1/f)

#include <cmath>

namespace graincal::interpretation::detail {

inline double hyperbola(double strain, double slope, double asymptote) {
    return strain / (1.0 / slope + strain / asymptote);
}

inline double hyperbolaSlope(double strain, double slope, double asymptote) {
    const double d = 1.0 / slope + strain / asymptote;
    return 1.0 / (slope * d * d);
}

/// ∂H/∂s and ∂H/∂r.
inline void hyperbolaGradient(double strain, double slope, double asymptote, double& dSlope,
                              double& dAsymptote) {
    const double d = 1.0 / slope + strain / asymptote;
    const double common = strain / (d * d);
    dSlope = common / (slope * slope);
    dAsymptote = common * strain / (asymptote * asymptote);
}

struct PulseTerms {
    double value;         // P
    double dStrainScale;  // ∂P/∂g
    double dExponent;     // ∂P/∂f
};

/// Beyond this power the exponential underflows: the pulse and its derivatives are zero.
constexpr double kPulseCutoff = 700.0;

inline PulseTerms pulse(double strain, double strainScale, double exponent) {
    const double magnitude = std::abs(strain);
    if (magnitude == 0.0) return {0.0, 0.0, 0.0};
    const double ratio = magnitude / strainScale;
    const double power = std::pow(ratio, exponent);
    if (!(power < kPulseCutoff)) return {0.0, 0.0, 0.0};
    const double value = strain * std::exp(-power);
    return {value, value * exponent * power / strainScale, -value * power * std::log(ratio)};
}

inline double pulseValue(double strain, double strainScale, double exponent) {
    return pulse(strain, strainScale, exponent).value;
}

/// dP/dε = exp(−t) (1 − f t), t = (|ε|/g)^f.
inline double pulseSlope(double strain, double strainScale, double exponent) {
    const double power = std::pow(std::abs(strain) / strainScale, exponent);
    if (!(power < kPulseCutoff)) return 0.0;
    return std::exp(-power) * (1.0 - exponent * power);
}

}  // namespace graincal::interpretation::detail
