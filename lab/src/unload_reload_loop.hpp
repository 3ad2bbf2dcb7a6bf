#pragma once
// The unload–reload loop of a shear stage (shear_test.hpp, stage 3), run on its own copy of the
// isotropic state so that the monotonic curve stays what it is without a loop.

#include "graincal/lab/sample.hpp"
#include "graincal/lab/shear_test.hpp"

#include <cstdint>

namespace graincal::lab {

struct UnloadReloadPlan {
    double peakFraction = 0.5;
    double peakDeviatorPa = 0.0;  ///< of the monotonic curve
    /// The shear's ceiling, 1/s: the loop runs to its top at it (not at the monotonic shear's
    /// slow part to the peak: the loop's top is below the peak, and it would double the loop's
    /// steps), then unloads and reloads at a tenth of it.
    double strainRate = 0.0;
    double axialStrainMax = 0.25;
    bool gravity = true;
    double meanDiameter = 0.0;
    double density = 0.0;
};

/// The steps a change of the axial rate is eased over on a sample `height` tall: many periods
/// of its own axial vibration, which grows with the grains along the height.
std::int64_t reversalEaseSteps(double height, double meanDiameter);

/// `isotropic`: the sample as the isotropic stage left it (before gravity and the shear).
template <int D>
UnloadReloadLoop runUnloadReloadLoop(Sample<D> isotropic, const UnloadReloadPlan& plan,
                                     const RunControl& control);

}  // namespace graincal::lab
