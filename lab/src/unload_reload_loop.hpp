#pragma once
// The unload–reload loop of a shear stage (shear_test.hpp, stage 3), run on its own copy of the
// isotropic state so that the monotonic curve stays what it is without a loop.

#include "graincal/lab/sample.hpp"
#include "graincal/lab/shear_test.hpp"

namespace graincal::lab {

struct UnloadReloadPlan {
    double peakFraction = 0.5;
    double peakDeviatorPa = 0.0;  ///< of the monotonic curve
    double strainRate = 0.0;      ///< the monotonic shear's (full) rate, 1/s
    double axialStrainMax = 0.25;
    bool gravity = true;
    double meanDiameter = 0.0;
    double density = 0.0;
};

/// `isotropic`: the sample as the isotropic stage left it (before gravity and the shear).
template <int D>
UnloadReloadLoop runUnloadReloadLoop(Sample<D> isotropic, const UnloadReloadPlan& plan,
                                     const RunControl& control);

}  // namespace graincal::lab
