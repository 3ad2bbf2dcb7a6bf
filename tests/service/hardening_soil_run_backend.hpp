#pragma once
// A laboratory for the tests of soil reports: its specs are the real lab's
// (lab::canonicalLabSpec, so requests are read and cached exactly as in production) and its
// every test follows Hardening Soil exactly (c = 0), in the result format the soil report reads:
//     shear at sigma3: E50 = f E50^ref (sigma3 / 100 kPa)^m, E_ur = 3 E50, nu_ur 0.2, psi 8 deg,
//                      q on the Duncan-Chang hyperbola with R_f, q_f = 2 sin phi / (1 - sin phi)
//                      sigma3, phi' 35 deg;
//     oedometer:       E_oed = E_oed^ref (sigma1 / 100 kPa)^0.6, K0 0.45,
// where f, the packing's stiffness factor, is 0.9, 1.0, 1.1 for seeds 1, 2, 3 (and so on,
// cyclically): E50^ref over three packings is then 27, 30, 33 MPa — mean 30, SD 3, SE sqrt 3.
// Runs count and may be made to last through SyntheticLabControl, as the model laboratory's.

#include <memory>

#include "graincal/jobs/run_backend.hpp"
#include "model_run_backend.hpp"

namespace graincal::service::testing {

struct HardeningSoilTruth {
    double phiDeg = 35;
    double e50RefMPa = 30;
    double m = 0.5;
    double failureRatio = 0.85;
    double eOedRefMPa = 25;
    double oedometerExponent = 0.6;
    double k0 = 0.45;
    double nuUr = 0.2;
    double psiDeg = 8;
};

/// The packing's stiffness factor f of `seed`.
double stiffnessFactorOfSeed(std::uint64_t seed);

RunBackend hardeningSoilRunBackend(std::shared_ptr<SyntheticLabControl> control,
                                   HardeningSoilTruth truth = {});

}  // namespace graincal::service::testing
