// A calibrated material as a LIGGGHTS block (LIGGGHTS-PUBLIC 3.x, `units si`): the material
// properties by atom type (1: grains, 2: walls) with `fix property/global`, and the pair style.
//
// LIGGGHTS' hertz model is graincal's Hertz-Mindlin: E* and G* from youngsModulus and
// poissonsRatio, damping −2√(5/6) β √(S m*) from coefficientRestitution (one e for both
// directions), `tangential history` a spring on the total tangential displacement capped at
// coefficientFriction·Fn with coefficientFriction = tan φ_μ. A pair takes the smaller friction
// angle (graincal's rule), written out in the peratomtypepair matrices. Rolling resistance is
// `rolling_friction epsd` (Ai et al. 2011, k_r = 2.25 k_n μ_r² R*², the viscous part with
// coefficientRollingViscousDamping), graincal's elastic-plastic spring-dashpot.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "material_text.hpp"

namespace graincal::service::detail {

namespace {

// graincal's rolling dashpot η_r (engine SimulationSettings::rollingViscousDamping): the lab
// spec does not change it.
constexpr double kRollingViscousDamping = 0.3;

std::string perType(double grains, double walls) {
    return "peratomtype " + number(grains) + " " + number(walls);
}

std::string perPair(double grains, double grainWall, double walls) {
    return "peratomtypepair 2 " + number(grains) + " " + number(grainWall) + " " +
           number(grainWall) + " " + number(walls);
}

double tangentOf(double degrees) {
    return std::tan(degrees * std::numbers::pi / 180.0);
}

}  // namespace

std::string liggghtsText(const CalibratedMaterial& m, const std::vector<std::string>& warnings) {
    std::ostringstream out;
    out << headerComment(m, warnings);
    out << "# LIGGGHTS (units si). Atom type 1: grains; type 2: walls (mesh or primitive "
           "wall/gran of type 2).\n";
    if (m.planeStrain)
        out << "# Plane strain, as graincal's biaxial test: sphere centres in one plane with the "
               "out-of-plane motion blocked.\n";
    const double grainFriction = tangentOf(m.frictionDeg);
    const double wallPairFriction = tangentOf(std::min(m.frictionDeg, m.wallFrictionDeg));
    const double rolling = m.rollingResistance;
    out << "fix m1 all property/global youngsModulus "
        << perType(m.youngModulusPa, m.youngModulusPa * m.wallStiffnessFactor) << "\n";
    out << "fix m2 all property/global poissonsRatio " << perType(m.poissonRatio, m.poissonRatio)
        << "\n";
    out << "fix m3 all property/global coefficientRestitution "
        << perPair(m.restitutionNormal, m.restitutionNormal, m.restitutionNormal) << "\n";
    out << "# coefficientFriction = tan(phi_mu), phi_mu = " << number(m.frictionDeg)
        << " deg; a pair takes the smaller angle.\n";
    out << "fix m4 all property/global coefficientFriction "
        << perPair(grainFriction, wallPairFriction, tangentOf(m.wallFrictionDeg)) << "\n";
    out << "fix m5 all property/global coefficientRollingFriction "
        << perPair(rolling, rolling, rolling) << "\n";
    std::string pairStyle = "pair_style gran model hertz tangential history";
    if (rolling > 0) {
        out << "fix m6 all property/global coefficientRollingViscousDamping "
            << perPair(kRollingViscousDamping, kRollingViscousDamping, kRollingViscousDamping)
            << "\n";
        pairStyle += " rolling_friction epsd";
    }
    if (m.clipAttractiveNormalForce) pairStyle += " limitForce on";
    out << pairStyle << "\n";
    out << "pair_coeff * *\n";
    out << "# Grains: density " << number(m.densityKgM3)
        << " kg/m3 (e.g. fix particletemplate/sphere ... atom_type 1 density constant "
        << number(m.densityKgM3) << ").\n";
    out << "# Gravity " << (m.gravity ? "on" : "off")
        << " during shearing, as in graincal's test.\n";
    return out.str();
}

}  // namespace graincal::service::detail
