#pragma once
// What every contact law sees of one contact, and what it answers. A law is a small value type
// (parameters in, force out) with static functions; the loop over contacts is written once, as a
// template over the law (HOOMD-blue's evaluator pattern), so there is no virtual call per contact
// and a new law is one new file plus one line in registry.hpp.
//
// A law provides:
//   struct Parameters { double friction; ... };          // per material pair, μ = tan φ
//   static Parameters combine(const Material&, const Material&, const LawOptions&);
//   static ContactResponse evaluate(const Parameters&, const ContactGeometry&);
//   static double elasticEnergy(const Parameters&, const ContactGeometry&);
// The tangential Coulomb slider with its history, and rolling resistance, are shared by all laws
// (tangential_slider.hpp, rolling_resistance.hpp): a law only says how stiff and how damped.

#include "graincal/engine/contact_laws/tangential_slider.hpp"

#include <cstdint>

namespace graincal {

struct ContactGeometry {
    double overlap;          ///< δ > 0 [m]
    double approachRate;     ///< dδ/dt [m/s], positive while the bodies close in
    double radius1;          ///< [m]
    double radius2;          ///< [m]; for a wall, the sphere's radius again (Yade's convention)
    double effectiveRadius;  ///< R* = R1R2/(R1+R2); for a wall, LawOptions::wallEffectiveRadius [m]
    double effectiveMass;    ///< m* = m1m2/(m1+m2), m1 for a wall [kg]
};

struct ContactResponse {
    double normalForce;          ///< elastic + viscous, repulsive positive [N]
    double elasticNormalForce;   ///< the spring alone: what the Coulomb slider and rolling cap see
    double normalStiffness;      ///< tangent dF/dδ of the elastic part [N/m]
    double tangentialStiffness;  ///< k_t [N/m]
    double tangentialDamping;    ///< γ_t [N s/m]
};

/// Which restitution and which stiffness make the tangential dashpot γ_t.
enum class TangentialDamping : std::uint8_t {
    /// β(e_t) with k_t: γ_t = 2√(5/6)|β_t|√(S_t m*) (graincal; Yade's Mindlin given betas).
    TangentialRestitution,
    /// β(e_n) with k_t (LIGGGHTS' hertz model: one coefficient of restitution).
    NormalRestitution,
    /// γ_t = γ_n, the normal dashpot's coefficient (Yade's Mindlin given only en before 2021).
    NormalDashpot,
};

/// What the other body of a grain–wall contact is to the law.
enum class WallContact : std::uint8_t {
    /// A plane of infinite radius: R* = r (graincal, LIGGGHTS' fix wall/gran, LAMMPS).
    Plane,
    /// A second sphere of the grain's radius: R* = r/2 (Yade's Ig2_Box_Sphere_ScGeom and
    /// Ig2_Wall_Sphere_ScGeom set radius1 = radius2 = r): Hertz stiffness √2 lower.
    Sphere,
};

struct LawOptions {
    /// Keep F_n ≥ 0 (off by default: the slightly attractive tail of a damped impact is what makes
    /// the rebound restitution equal e_n at every velocity, as in LIGGGHTS).
    bool clipAttractiveNormalForce = false;
    /// With the normal force clipped, damp it so that an impact still rebounds at e_n (Yade's
    /// `en`: two grains given en 0.5 rebound at 0.49998 in Yade 2023.02, their force never
    /// pulling). Off, a clipped impact rebounds above e_n (SPEC §1: 0.5 → ≈ 0.55).
    bool restitutionAfterClipping = false;
    TangentialDamping tangentialDamping = TangentialDamping::TangentialRestitution;
    CoulombSlider slider = CoulombSlider::DampedOnElasticNormal;
    WallContact wallContact = WallContact::Plane;

    /// R* of a grain of radius r against a wall.
    double wallEffectiveRadius(double r) const {
        return wallContact == WallContact::Plane ? r : 0.5 * r;
    }
};

/// β = ln e / √(ln² e + π²), the damping ratio (negative) that gives restitution e to a linear
/// spring–dashpot. Returns 0 for e = 1.
double dampingRatioFromRestitution(double restitution);

/// The fraction of critical damping β' (Yade's betan: c = 2 β' √(m* k_n), k_n the Hertzian
/// tangent stiffness) at which a Hertzian impact whose force is clipped at zero rebounds at e.
/// Velocity-independent, as for Hertz it must be; 0 for e = 1.
double clippedHertzDampingRatio(double restitution);

}  // namespace graincal
