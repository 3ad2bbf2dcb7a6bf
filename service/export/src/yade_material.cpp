// A calibrated material as Yade script lines (Yade 2023.02, Debian's `yade`): FrictMat for the
// grains and the walls, and the Hertz-Mindlin engines (Ip2_FrictMat_FrictMat_MindlinPhys,
// Law2_ScGeom_MindlinPhys_Mindlin, pkg/dem/HertzMindlin.cpp).
//
// Damping. With betan/betas, Yade's Mindlin law damps each direction with c = 2 β' √(m* k), k the
// Hertzian tangent stiffness (kn = 2E*√(R*δ), ks = 8G*√(R*δ)); graincal's dashpots are
// 2√(5/6)(−β)√(S m*), β = ln e/√(ln² e + π²). The tangential one carries over as
// β'_t = −√(5/6) β_t. The normal one does not quite: a Yade contact stops pulling when its force
// turns attractive (two grains rebound at 0.55 with β' from e = 0.5, measured), where graincal
// keeps the attractive end and rebounds at e_n. So betan is the damping ratio at which a Hertzian
// impact that ends when its force reaches zero rebounds at graincal's restitution: in
// dimensionless form x'' = −x^{3/2} − 2 β' √(3/2) x^{1/4} x', x(0) = 0, x'(0) = 1, rebound
// e = −x' where the force first vanishes (velocity-independent, as for Hertz it must be),
// solved for β' by bisection (engine: clippedHertzDampingRatio; Yade's own `en` does the same:
// en 0.5 rebounds at 0.49998 in Yade 2023.02, the force never pulling). The `yade` profile damps
// its clipped contacts that way too. When graincal clipped the normal force with the plain β_n
// (clip_attractive_normal_force under another profile), β' = −√(5/6) β_n is its law as it was.
//
// Rolling resistance. Yade's moment law (includeMoment) is a spring of fixed stiffness krot
// capped at eta·R̄·|Fn| (R̄ the mean radius); graincal's k_r = 2.25 k_n (μ_r R*)² capped at
// μ_r R* Fn. For two equal spheres R* = R̄/2, so eta = μ_r/2; krot is graincal's k_r for two
// median grains (d50) pressed by a force σ_c·d50² (the confining stress on one grain's section,
// an order of magnitude of the contact force), k_n = (6 E*² R* F)^(1/3) by Hertz.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "graincal/engine/contact_laws/contact.hpp"
#include "material_text.hpp"

namespace graincal::service::detail {

namespace {

// Yade's betan for graincal's normal restitution (see the header).
double normalDampingRatio(const CalibratedMaterial& m) {
    if (m.clipAttractiveNormalForce && !m.restitutionAfterClipping)
        return hertzDampingRatio(m.restitutionNormal);
    return clippedHertzDampingRatio(m.restitutionNormal);
}

// graincal's k_r for two median grains at the reference stress (see the header).
double rollingStiffness(const CalibratedMaterial& m) {
    const double effectiveYoung =
        m.youngModulusPa / (2.0 * (1.0 - m.poissonRatio * m.poissonRatio));
    const double effectiveRadius = m.medianDiameterM / 4.0;
    const double force = m.referenceConfiningPa * m.medianDiameterM * m.medianDiameterM;
    const double normalStiffness =
        std::cbrt(6.0 * effectiveYoung * effectiveYoung * effectiveRadius * force);
    const double lever = m.rollingResistance * effectiveRadius;
    return 2.25 * normalStiffness * lever * lever;
}

std::string frictMat(const std::string& label, double young, double poisson, double frictionDeg,
                     double density) {
    return "O.materials.append(FrictMat(young=" + number(young) + ", poisson=" + number(poisson) +
           ", frictionAngle=radians(" + number(frictionDeg) + "), density=" + number(density) +
           ", label='" + label + "'))";
}

}  // namespace

std::string yadeText(const CalibratedMaterial& m, const std::vector<std::string>& warnings) {
    std::ostringstream out;
    out << headerComment(m, warnings);
    if (m.profile == "yade")
        out << "# Yade script lines (Yade 2023.02), SI units. Calibrated under graincal's "
               "\"yade\"\n"
               "# profile: Yade's incremental tangential force, its Coulomb limit and its wall\n"
               "# contacts (a sphere-box contact as two spheres of the grain's radius, R* = "
               "r/2).\n";
    else
        out << "# Yade script lines (Yade 2023.02), SI units. graincal's walls are planes of "
               "infinite\n"
               "# radius (R* = r); Yade takes a sphere-box or sphere-facet contact as two spheres "
               "of\n"
               "# the grain's radius (R* = r/2), so its wall contacts are softer whatever the "
               "walls' E.\n";
    if (m.planeStrain)
        out << "# Plane strain, as graincal's biaxial test: sphere centres in the x-y plane; give\n"
               "# each sphere blockedDOFs='zXY' (no z motion, rotation about z only).\n";
    out << "from math import radians\n";
    out << "graincal_grains = "
        << frictMat("graincal_grains", m.youngModulusPa, m.poissonRatio, m.frictionDeg,
                    m.densityKgM3)
        << "\n";
    out << "# Walls (boxes or facets): the grains' material, E x" << number(m.wallStiffnessFactor)
        << ".\n";
    out << "graincal_walls = "
        << frictMat("graincal_walls", m.youngModulusPa * m.wallStiffnessFactor, m.poissonRatio,
                    m.wallFrictionDeg, m.densityKgM3)
        << "\n";
    out << "# betan: the fraction of critical damping at which two grains rebound at graincal's\n"
           "# restitution "
        << number(m.restitutionNormal)
        << " in Yade (whose contacts stop pulling when their force turns attractive);\n"
           "# betas: graincal's tangential dashpot, -sqrt(5/6) ln e_t / sqrt(ln(e_t)^2 + pi^2), "
           "e_t = "
        << number(m.restitutionTangential) << ".\n";
    std::string physics =
        "Ip2_FrictMat_FrictMat_MindlinPhys(betan=" + number(normalDampingRatio(m)) +
        ", betas=" + number(hertzDampingRatio(m.restitutionTangential));
    std::string law = "Law2_ScGeom_MindlinPhys_Mindlin(";
    if (m.rollingResistance > 0) {
        out << "# Rolling resistance " << number(m.rollingResistance)
            << ": eta = mu_r/2, krot for two d50 = " << number(m.medianDiameterM * 1e3)
            << " mm grains at " << number(m.referenceConfiningPa / 1e3) << " kPa.\n";
        physics +=
            ", krot=" + number(rollingStiffness(m)) + ", eta=" + number(m.rollingResistance / 2.0);
        law += "includeMoment=True";
    }
    physics += ")";
    law += ")";
    const std::string gravity = !m.gravity      ? "(0, 0, 0)"
                                : m.planeStrain ? "(0, -9.81, 0)"
                                                : "(0, 0, -9.81)";
    out << "O.engines = [\n"
           "    ForceResetter(),\n"
           "    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb(), Bo1_Facet_Aabb()]),\n"
           "    InteractionLoop(\n"
           "        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom(), "
           "Ig2_Facet_Sphere_ScGeom()],\n"
        << "        [" << physics << "],\n"
        << "        [" << law << "],\n"
        << "    ),\n"
        << "    # damping: graincal's non-viscous (Cundall) damping, the same as Yade's local "
           "one.\n"
        << "    NewtonIntegrator(damping=" << number(m.cundallDamping) << ", gravity=" << gravity
        << "),\n"
        << "]\n"
        << "# Time step: graincal takes " << number(m.timeStepSafety)
        << " of the critical step; once the spheres exist,\n# O.dt = " << number(m.timeStepSafety)
        << " * PWaveTimeStep().\n";
    return out.str();
}

}  // namespace graincal::service::detail
