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
// 3. Unload–reload loop (when unloadReloadAtPeakFraction is set; PLAXIS's Hardening Soil E_ur and
//    ν_ur): from a copy of the isotropic state, sheared again at the same rate until q reaches
//    that fraction of the monotonic curve's largest q (A), unloaded at a tenth of the rate to half
//    that q (B) and reloaded to it (C). A branch, so the monotonic curve is the same with or
//    without it; its strains are from the same isotropic state.
//
// Slower about the peak: rough grains' peak falls with the rate (φ_μ 89° on a study packing:
// 33.1° at I = 1e-3, 38.4° four times slower) - near the peak their force chains buckle in bursts
// and each burst's stir sets off the next, where before it the sample is nearly elastic and after
// it softening. So, with peakInertialNumber set, the shear runs at the ceiling while q climbs
// steeply, is eased down to the peak's rate once the tangent of q falls below half its secant,
// and back up to the ceiling once the peak has passed (q 3 % below its highest, 1 % axial strain
// on) or the slow part has lasted 30 % of axial_strain_max (a loose sample that only hardens).
// The stage reports where the slow part began and ended and why. A given strain rate is fixed.
//
// The rate is a ceiling, not a constant: a fixed I that is quasi-static for smooth grains is not
// for rough ones, whose force chains buckle in bursts (SPEC §2). While the grains are out of
// equilibrium - the kinetic energy of their motion apart from the homogeneous deformation above
// a fraction of the elastic energy in the contacts, or q falling by more than a fraction of σ_c
// between two checks (a slip) - the rate halves, down to a floor; once they have been calm for a
// while it climbs back by steps of √2 to the ceiling. Each record says the rate it ran at.
// Strains are compression positive: axial ε1 = 1 − H/H0, lateral ε3 = 1 − W/W0 (3D: mean of
// both lateral axes), volumetric εv = 1 − V/V0 (areas in plane strain).

#include "graincal/lab/conditions.hpp"
#include "graincal/lab/packing.hpp"
#include "graincal/lab/run_control.hpp"
#include "graincal/lab/snapshot.hpp"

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
    /// The inertial number about the peak (at most inertialNumberMax; nullopt: the ceiling
    /// throughout). See the header.
    std::optional<double> peakInertialNumber = 2.5e-4;
    /// The rate halves while the non-affine kinetic / elastic energy ratio is above this
    /// (nullopt: not watched; with stressDropMax also nullopt the rate stays fixed).
    std::optional<double> kineticElasticMax;
    /// ... or while q falls by more than this fraction of σ_c between two checks (nullopt: not
    /// watched).
    std::optional<double> stressDropMax;
    double slowestRateFraction = 1.0 / 16;  ///< the floor, as a fraction of the ceiling
    bool gravity = true;
    double recordEvery = 0.0025;          ///< axial strain between two records
    std::vector<double> snapshotStrains;  ///< axial strains at which to take snapshots
    /// The loop's top as a fraction of the peak q, in (0, 1); unset: no loop.
    std::optional<double> unloadReloadAtPeakFraction;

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
    /// Kinetic energy of the grains' motion apart from the best-fitting homogeneous (affine)
    /// velocity field, over the elastic energy: what the rate control watches.
    double nonAffineKineticElasticRatio = 0.0;
    double strainRate = 0.0;  ///< 1/s, the axial rate the strain since the last record ran at
};

/// The unload–reload loop of a shear stage: curve.front() is its top A (unloading starts),
/// curve[bottom] its bottom B (reloading starts), curve.back() the reload's return to q_A (C).
struct UnloadReloadLoop {
    bool done = false;
    std::string reason;  ///< why not done
    double peakFraction = 0.0;
    double peakDeviatorPa = 0.0;  ///< the monotonic curve's largest recorded q
    std::vector<ShearRecord> curve;
    std::size_t bottom = 0;
    std::int64_t steps = 0;  ///< all of the branch's, its reloading to A included
};

/// Where a stage ran at the peak's rate (ShearTestSpec::peakInertialNumber).
struct PeakRatePart {
    double strainRate = 0.0;         ///< 1/s
    double fromStrain = 0.0;         ///< where the rate began to ease down
    std::optional<double> toStrain;  ///< where it began to ease back up; nullopt: to the end
    /// Why it ended: "peak_passed" or "slow_strain_limit"; empty while it had not.
    std::string endedBecause;
};

struct ShearStage {
    double confiningPa = 0.0;
    bool ok = true;
    std::string reason;
    double strainRate = 0.0;     ///< 1/s, the ceiling
    double minStrainRate = 0.0;  ///< 1/s, the lowest ceiling the rate control set
    int slowdowns = 0;           ///< how many times the rate control halved the rate
    /// The slow part about the peak: nullopt when it is off or q never neared a peak.
    std::optional<PeakRatePart> peakRate;
    double maxInertialNumber = 0.0;
    double maxKineticElasticRatio = 0.0;
    double isotropicPorosity = 0.0;
    double isotropicCoordinationNumber = 0.0;
    std::int64_t isotropicSteps = 0;
    std::int64_t shearSteps = 0;
    double timeStep = 0.0;  ///< at the end of the shear
    std::vector<ShearRecord> curve;
    std::optional<UnloadReloadLoop> unloadReload;
};

struct ShearTestResult {
    bool ok = true;
    std::string reason;
    std::vector<ShearStage> stages;
};

ShearTestResult runShearTest(const Packing& packing, const ShearTestSpec& spec,
                             const RunControl& control = {}, const SnapshotSink& snapshots = {});

}  // namespace graincal::lab
