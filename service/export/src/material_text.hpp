#pragma once
// What the writers of each DEM code need from a calibration: the calibrated lab spec and the
// values read from it, in SI. material_export.cpp makes it; yade_material.cpp and
// liggghts_material.cpp write it.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace graincal::service::detail {

struct CalibratedMaterial {
    std::int64_t calibrationId = 0;
    std::string outcome;  ///< the answer's status: converged, infeasible, ...
    std::string profile;
    nlohmann::json labSpec;  ///< canonical, at the answer's parameters and the reference stress
    double frictionDeg = 0.0;
    double youngModulusPa = 0.0;
    double poissonRatio = 0.0;
    double rollingResistance = 0.0;
    double densityKgM3 = 0.0;
    double restitutionNormal = 0.0;
    double restitutionTangential = 0.0;
    double wallStiffnessFactor = 0.0;
    double wallFrictionDeg = 0.0;  ///< the grains' when the spec leaves it null
    bool planeStrain = true;
    bool gravity = true;
    bool clipAttractiveNormalForce = false;
    /// The profile damps a clipped impact so that it still rebounds at e_n (LawOptions).
    bool restitutionAfterClipping = false;
    double cundallDamping = 0.0;
    double timeStepSafety = 0.5;  ///< of the critical step
    double referenceConfiningPa = 0.0;
    double medianDiameterM = 0.0;  ///< d50 of the grading, by mass
    std::string targets;           ///< in words, for the header comment
};

/// −√(5/6)·ln e / √(ln² e + π²): the fraction of critical damping, with the Hertzian tangent
/// stiffness, that gives the restitution e (Tsuji et al. 1992); graincal's normal and
/// tangential dashpots are 2·this·√(S m*).
double hertzDampingRatio(double restitution);

/// The comment every text starts with (both codes comment with #): what the material is, then
/// each warning as "# WARNING: ...", one line each.
std::string headerComment(const CalibratedMaterial& material,
                          const std::vector<std::string>& warnings);

std::string yadeText(const CalibratedMaterial& material, const std::vector<std::string>& warnings);
std::string liggghtsText(const CalibratedMaterial& material,
                         const std::vector<std::string>& warnings);

/// A number as the codes read it: up to 10 significant digits, no trailing noise.
std::string number(double value);

}  // namespace graincal::service::detail
