#pragma once
// Strain-controlled compression at constant lateral stress: the biaxial plane-strain test (a
// plane-strain packing) and the 3D triaxial test with σ2 = σ3 (a 3D packing). SPEC §2, the
// study's annex C.
//  1. Isotropic stage: every wall stress-controlled to σ_c, gravity off, until the unbalanced
//     force and every wall are within their limits.
//  2. Shear: the axial walls close at a constant axial strain rate, the lateral walls hold σ_c,
//     gravity on (as in the study), to the axial strain asked for.
// The rate comes from a ceiling on the inertial number I = ε̇ d √(ρ/σ_c) (d the mean grain
// diameter) unless it is given; each record reports I at the current mean stress, so the test
// can be judged quasi-static. The shear starts at a tenth of the rate and reaches it at 1 %
// axial strain: the initial modulus is read in the first strains, where at the full rate the
// first stress wave would not yet have crossed the sample. Each confining stress starts from the
// same packing.
// Strains are compression positive: axial ε1 = 1 − H/H0, lateral ε3 = 1 − W/W0 (3D: mean of
// both lateral axes), volumetric εv = 1 − V/V0 (areas in plane strain).

#include "graincal/engine/lab/conditions.hpp"
#include "graincal/engine/lab/packing.hpp"
#include "graincal/engine/lab/run_control.hpp"
#include "graincal/engine/lab/snapshot.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace graincal::lab {

struct ShearTestSpec {
    TestConditions conditions;
    std::vector<double> confiningPa{100e3};
    double axialStrainMax = 0.25;
    std::optional<double> strainRate;  ///< 1/s; chosen from inertialNumberMax when unset
    double inertialNumberMax = 1e-3;
    bool gravity = true;
    double recordEvery = 0.0025;          ///< axial strain between two records
    std::vector<double> snapshotStrains;  ///< axial strains at which to take snapshots

    void validate() const;
};

struct ShearRecord {
    double axialStrain = 0.0;
    double lateralStrain = 0.0;
    double volumetricStrain = 0.0;
    double sigma1Pa = 0.0;
    double sigma3Pa = 0.0;
    double deviatorPa = 0.0;
    double porosity = 0.0;
    double coordinationNumber = 0.0;
    double unbalancedForce = 0.0;
    double inertialNumber = 0.0;
    double kineticElasticRatio = 0.0;
};

struct ShearStage {
    double confiningPa = 0.0;
    bool ok = true;
    std::string reason;
    double strainRate = 0.0;  ///< 1/s
    double maxInertialNumber = 0.0;
    double maxKineticElasticRatio = 0.0;
    double isotropicPorosity = 0.0;
    double isotropicCoordinationNumber = 0.0;
    std::int64_t isotropicSteps = 0;
    std::int64_t shearSteps = 0;
    double timeStep = 0.0;  ///< at the end of the shear
    std::vector<ShearRecord> curve;
};

struct ShearTestResult {
    bool ok = true;
    std::string reason;
    std::vector<ShearStage> stages;
};

ShearTestResult runShearTest(const Packing& packing, const ShearTestSpec& spec,
                             const RunControl& control = {}, const SnapshotSink& snapshots = {});

}  // namespace graincal::lab
