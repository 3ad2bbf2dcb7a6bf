#pragma once
// The oedometric test (SPEC §2; the study's annex B): bottom and side walls fixed, the top wall
// stress-controlled through stages (1, 2, 4, … 32768 kPa by default, each double the last, or any
// sequence — unloading and reloading included). A stage ends when the unbalanced force and the top
// wall's stress are within their limits. Each stage records the vertical stress and strain (from
// the first stage's height), the lateral stress (K0), porosity and nominal void ratio from grain
// areas (2D) or volumes (3D), the void ratio from strain e = e0 − (1 + e0) ε, coordination and the
// mean overlap. Soft grains let that void ratio go negative at a few MPa; it is recorded as it is.

#include "graincal/lab/conditions.hpp"
#include "graincal/lab/packing.hpp"
#include "graincal/lab/run_control.hpp"
#include "graincal/lab/snapshot.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace graincal::lab {

struct OedometerSpec {
    TestConditions conditions;
    std::vector<double> stagesPa = studyStages();

    /// 1 kPa to 32768 kPa, doubling (16 stages).
    static std::vector<double> studyStages();
    /// Inserts an unload–reload loop: after the stage at `fromPa`, halve down to `toPa` and
    /// double back up to `fromPa` before going on.
    void addUnloadReload(double fromPa, double toPa);
    void validate() const;
};

struct OedometerStage {
    double goalStressPa = 0.0;
    double verticalStressPa = 0.0;  ///< measured on the top wall
    double bottomStressPa = 0.0;
    double lateralStressPa = 0.0;  ///< mean of the side walls
    double strain = 0.0;           ///< vertical, compression positive, from the first stage
    double porosity = 0.0;
    double voidRatio = 0.0;            ///< nominal, n / (1 − n) from grain areas or volumes
    double voidRatioFromStrain = 0.0;  ///< e0 − (1 + e0) ε
    double coordinationNumber = 0.0;
    double mechanicalCoordinationNumber = 0.0;
    double meanOverlapRatio = 0.0;  ///< mean particle–particle overlap / mean radius
    double unbalancedForce = 0.0;
    bool unloading = false;
    std::int64_t steps = 0;
};

struct OedometerResult {
    bool ok = true;
    std::string reason;
    std::vector<OedometerStage> stages;  ///< the ones that reached equilibrium
    std::int64_t steps = 0;
    double timeStep = 0.0;  ///< at the end
};

OedometerResult runOedometer(const Packing& packing, const OedometerSpec& spec,
                             const RunControl& control = {}, const SnapshotSink& snapshots = {});

}  // namespace graincal::lab
