#pragma once
// Synthetic laboratory curves with known parameters, written out independently of the library's
// models so that a test compares the fit with numbers it did not compute itself.

#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace graincal::interpretation::testing {

/// The strains a DEM biaxial record has: every 0.25 % from 0 to 25 %.
inline std::vector<double> biaxialStrains() {
    std::vector<double> strain;
    for (int i = 0; i <= 100; ++i)
        strain.push_back(0.0025 * i);
    return strain;
}

inline std::vector<double> sample(const std::function<double(double)>& f,
                                  const std::vector<double>& x) {
    std::vector<double> y;
    for (double xi : x)
        y.push_back(f(xi));
    return y;
}

/// Adds Gaussian noise of standard deviation `sigma` (fixed seed: the test is reproducible).
inline std::vector<double> withNoise(std::vector<double> y, double sigma, unsigned seed) {
    std::mt19937 generator(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    for (double& v : y)
        v += noise(generator);
    return y;
}

/// Brute-force maximum of f over [lower, upper] on a 10⁵-point grid: location and value.
inline std::pair<double, double> bruteForceMaximum(const std::function<double(double)>& f,
                                                   double lower, double upper) {
    constexpr int samples = 100000;
    double bestX = lower;
    double bestY = f(lower);
    for (int i = 1; i <= samples; ++i) {
        const double x = lower + (upper - lower) * i / samples;
        const double y = f(x);
        if (y > bestY) {
            bestY = y;
            bestX = x;
        }
    }
    return {bestX, bestY};
}

/// The study's eq. 4.10 and 4.11 written out: ε/(1/s + ε/r) + c ε exp(−(ε/b)^a).
inline std::function<double(double)> hyperbolaPulseCurve(double slope, double asymptote,
                                                         double amplitude, double strainScale,
                                                         double exponent) {
    return [=](double e) {
        return e / (1.0 / slope + e / asymptote) +
               amplitude * e * std::exp(-std::pow(e / strainScale, exponent));
    };
}

/// Eq. 4.10 with its parameters in the study's order: E, σ_res, c, a, b.
inline std::function<double(double)> deviatorCurve(double modulus, double residual,
                                                   double softening, double exponent,
                                                   double strainScale) {
    return hyperbolaPulseCurve(modulus, residual, softening, strainScale, exponent);
}

/// Eq. 4.11 with its parameters in the study's order: s, ε_res, h, g, f.
inline std::function<double(double)> volumetricCurve(double slope, double residual,
                                                     double transient, double strainScale,
                                                     double exponent) {
    return hyperbolaPulseCurve(slope, residual, transient, strainScale, exponent);
}

/// The stages of the study's oedometer: 1, 2, 4, …, 32768 kPa.
inline std::vector<double> oedometerStresses() {
    std::vector<double> stress;
    for (int k = 0; k < 16; ++k)
        stress.push_back(1e3 * std::pow(2.0, k));
    return stress;
}

/// Compression (strain, or e0 − e) against log10 σ: slope κ per decade from the first stage σ0,
/// slope λ past σ_p, the two lines joined by a softplus bend `width` decades wide (the lines
/// are its asymptotes, meeting exactly at σ_p; width → 0 is the sharp bilinear curve).
inline double bentCompression(double stressPa, double kappa, double lambda, double sigmaP,
                              double width, double sigma0 = 1e3) {
    const double x = std::log10(stressPa);
    const double z = (x - std::log10(sigmaP)) / width;
    const double softplus = z > 30.0 ? z : std::log1p(std::exp(z));
    return kappa * (x - std::log10(sigma0)) + (lambda - kappa) * width * softplus;
}

}  // namespace graincal::interpretation::testing
