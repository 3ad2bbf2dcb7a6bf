#pragma once
// Mobilised friction angle from a pair of principal stresses (compression positive, cohesion
// neglected): the angle of the line from the origin tangent to the Mohr circle,
//     sin φ_mob = (σ1 − σ3) / (σ1 + σ3) = q / (q + 2σ3).
// At the peak deviator it is the peak friction angle, at the end of the test the residual one;
// over several confining stresses mohr_coulomb.hpp separates friction from cohesion.

#include "graincal/interpretation/deviator_fit.hpp"

#include <cstddef>
#include <span>

namespace graincal::interpretation {

/// φ_mob in degrees. Throws std::invalid_argument unless σ3 > 0 and σ1 ≥ σ3.
double mobilisedFrictionAngleDeg(double sigma1Pa, double sigma3Pa);

/// φ_mob in degrees from q = σ1 − σ3 and σ3. Throws unless σ3 > 0 and q ≥ 0.
double mobilisedFrictionAngleFromDeviatorDeg(double deviatorPa, double sigma3Pa);

struct MobilisedFriction {
    /// From the fitted curve's peak deviator.
    double peakDeg = 0.0;
    /// From the fitted curve's deviator at the largest tested strain.
    double residualDeg = 0.0;
};

/// The measured peak: the largest σ1/σ3 of the recorded curve, σ1 and σ3 as measured on the walls,
/// lightly smoothed — each record's ratio replaced by the mean of the ratios of the records
/// within ±halfWindow of its axial strain (a centred running mean, so that one record caught in
/// a stick–slip jump does not make the peak).
struct MeasuredPeak {
    bool ok = false;           ///< some record had σ3 > 0 and σ1 ≥ σ3
    double frictionDeg = 0.0;  ///< asin((R − 1)/(R + 1)) of the smoothed ratio R
    double stressRatio = 0.0;  ///< R, smoothed
    double axialStrain = 0.0;
    std::size_t index = 0;  ///< of the record
};

/// Throws std::invalid_argument when the arrays differ in length or halfWindow < 0.
MeasuredPeak measuredPeakFriction(std::span<const double> axialStrain,
                                  std::span<const double> sigma1Pa,
                                  std::span<const double> sigma3Pa, double halfWindow);

/// Peak and residual mobilised friction of one test at confining stress σ3 = `confiningPa`.
MobilisedFriction mobilisedFriction(const DeviatorCurveFeatures& features, double confiningPa);

}  // namespace graincal::interpretation
