// The tangential variants on a prescribed two-sphere path (both spheres kinematic, no damping,
// friction too high to slide), against their definitions integrated by hand along it:
//   A  load normally to δ1;   B  shear by s at δ1;   C  unload radially to δ2 = δ1/4;
//   D  shear back by s at δ2; E  reload radially to δ1.
// With k_t(δ) = 8G*√(R*δ), so k2 = k1/2 and the unloading ratio a2/a1 = √(δ2/δ1) = 1/2, the
// tangential force in units of k1·s after each phase is
//                         B      C       D       E
//   mindlin              −1   −k2ξ=−½    0       0        F = −k(δ) ξ, ξ = the slip
//   mindlin/force        −1     −1      −½      −½        dF = −k(δ) dξ
//   mindlin_rescale      −1     −¼      +¼      +½        ξ ← ξ a/a' while unloading
//   mindlin_rescale/force −1    −½       0       0        F ← F a/a' while unloading
// (C for mindlin_rescale: ξ = s/2, F = −k2 s/2; D: ξ = s/2 − s; E: F = −k1 (−s/2).)
// And the grain–wall convention against the closed-form sphere–plane Hertz contact
// F = 4/3 E* √R* δ^{3/2}, with R* = r for a plane and r/2 for Yade's sphere-like wall.
#include "graincal/engine/simulation.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace graincal {
namespace {

constexpr double radius = 1e-3;
constexpr double dt = 1e-7;
constexpr int stepsPerPhase = 400;

Material undamped(double frictionDeg) {
    Material m;
    m.frictionAngle = radians(frictionDeg);
    m.restitutionNormal = 1.0;
    m.restitutionTangential = 1.0;
    return m;
}

/// Shear modulus G* of two spheres of `m`: 1/G* = 2 · 2(2−ν)(1+ν)/E.
double pairShear(const Material& m) {
    return 1.0 / (4.0 * (2.0 - m.poissonRatio) * (1.0 + m.poissonRatio) / m.youngModulus);
}

template <int D>
class KinematicPair {
  public:
    using Vec = typename Space<D>::Vec;

    explicit KinematicPair(const TangentialModel& model, const LawOptions& options = {}) {
        SimulationSettings<D> settings;
        settings.tangentialModel = model;
        settings.lawOptions = options;
        settings.fixedTimeStep = dt;
        sim_ = Simulation<D>(settings);
        const int mat = sim_.addMaterial(undamped(60));
        Vec second = Vec::Zero();
        second[0] = 2.0 * radius;
        sim_.addParticle(Vec::Zero(), radius, mat);
        sim_.addParticle(second, radius, mat);
        sim_.blockDofs(0, dof::all);
        sim_.blockDofs(1, dof::all);
    }

    /// Moves the second sphere by `displacement` over one phase, then evaluates the contact at
    /// rest there (the force of a step is computed before that step's move).
    void move(const Vec& displacement) {
        sim_.setVelocity(1, Vec(displacement / (stepsPerPhase * dt)));
        sim_.run(stepsPerPhase);
        sim_.setVelocity(1, Vec::Zero());
        sim_.step();
    }
    /// Along the line of centres: positive approaches.
    void press(double deeper) { move(Vec(-deeper * normal())); }
    void shear(double along) { move(Vec(along * tangent())); }

    Vec normal() const {
        const auto& p = sim_.particles();
        return (p.position[1] - p.position[0]).normalized();
    }
    /// The in-plane tangent closest to +y.
    Vec tangent() const {
        const Vec n = normal();
        Vec t = Vec::Zero();
        t[1] = 1.0;
        t -= t.dot(n) * n;
        return t.normalized();
    }
    double overlap() const {
        const auto& p = sim_.particles();
        return 2.0 * radius - (p.position[1] - p.position[0]).norm();
    }
    /// Tangential force on the second sphere along tangent().
    double tangentialForce() const {
        const auto& contact = sim_.pairContacts().at(0);
        EXPECT_TRUE(contact.touching());
        return contact.force.dot(tangent());
    }

  private:
    Simulation<D> sim_;
};

template <int D>
std::array<double, 4> pathForces(const TangentialModel& model, double delta1, double slip) {
    KinematicPair<D> pair(model);
    pair.press(delta1);
    EXPECT_NEAR(pair.overlap() / delta1, 1.0, 1e-9);
    std::array<double, 4> forces{};
    pair.shear(slip);
    forces[0] = pair.tangentialForce();
    pair.press(-0.75 * delta1);
    EXPECT_NEAR(pair.overlap() / (0.25 * delta1), 1.0, 1e-4);
    forces[1] = pair.tangentialForce();
    pair.shear(-slip);
    forces[2] = pair.tangentialForce();
    pair.press(0.75 * delta1);
    forces[3] = pair.tangentialForce();
    return forces;
}

template <int D>
void checkVariantsAlongThePath() {
    const double delta1 = 2e-5, slip = 1e-6;
    const double rStar = radius / 2;
    const double k1 = 8.0 * pairShear(undamped(60)) * std::sqrt(rStar * delta1);
    const double unit = k1 * slip;
    struct Expected {
        TangentialModel model;
        std::array<double, 4> forces;
    };
    const Expected table[] = {
        {TotalDisplacement<false>{}, {-1.0, -0.5, 0.0, 0.0}},
        {IncrementalForce<false>{}, {-1.0, -1.0, -0.5, -0.5}},
        {TotalDisplacement<true>{}, {-1.0, -0.25, 0.25, 0.5}},
        {IncrementalForce<true>{}, {-1.0, -0.5, 0.0, 0.0}},
    };
    for (const Expected& e : table) {
        const auto forces = pathForces<D>(e.model, delta1, slip);
        for (std::size_t phase = 0; phase < 4; ++phase)
            EXPECT_NEAR(forces[phase] / unit, e.forces[phase], 2e-3)
                << tangentialModelName(e.model) << " after phase "
                << "BCDE"[phase];
    }
}

TEST(TangentialModels, EachVariantFollowsItsDefinitionOnALoadingUnloadingPathInPlaneStrain) {
    checkVariantsAlongThePath<2>();
}

TEST(TangentialModels, EachVariantFollowsItsDefinitionOnALoadingUnloadingPathIn3D) {
    checkVariantsAlongThePath<3>();
}

TEST(TangentialModels, NamesAreLammpsNames) {
    for (const auto& name : tangentialModelNames())
        EXPECT_EQ(tangentialModelName(tangentialModelNamed(name)), name);
    EXPECT_EQ(tangentialModelNames().size(), 4u);
    EXPECT_EQ(tangentialModelName(tangentialModelNamed("mindlin/force")), "mindlin/force");
    EXPECT_THROW(tangentialModelNamed("mindlin_force"), std::invalid_argument);
}

/// Slides the pair at a steady slip speed while it closes in at `approach` m/s, with damping:
/// the slider's limit is μ times the elastic normal force (graincal) or the total (Yade, with
/// the dashpot's push while closing in).
double slidingForce(CoulombSlider rule, double approach) {
    using Vec = Space<3>::Vec;
    SimulationSettings<3> settings;
    settings.fixedTimeStep = dt;
    settings.lawOptions.slider = rule;
    Simulation<3> sim(settings);
    Material m;
    m.frictionAngle = radians(10);
    m.restitutionNormal = m.restitutionTangential = 0.3;
    const int mat = sim.addMaterial(m);
    sim.addParticle(Vec::Zero(), radius, mat);
    sim.addParticle(Vec(2.0 * radius - 1e-5, 0, 0), radius, mat);
    sim.blockDofs(0, dof::all);
    sim.blockDofs(1, dof::all);
    sim.setVelocity(1, Vec(-approach, 0.1, 0));
    sim.run(200);
    const auto& c = sim.pairContacts().at(0);
    // The last force was computed where the sphere was before the last step's move.
    const auto& p = sim.particles();
    const Vec n = (p.position[1] - dt * p.velocity[1] - p.position[0]).normalized();
    const double normal = c.force.dot(n);
    const double tangential = (c.force - c.force.dot(n) * n).norm();
    return tangential / normal;
}

TEST(CoulombSliderConventions, LimitOnElasticOrTotalNormalForce) {
    const double mu = std::tan(radians(10));
    // Apart from the normal dashpot both conventions give |F_t| = μ F_n at a steady slide (the
    // sliding sphere rides up by 1e-3 rad, enough for a 1e-4 dashpot part in graincal's F_n).
    EXPECT_NEAR(slidingForce(CoulombSlider::DampedOnElasticNormal, 0.0) / mu, 1.0, 2e-4);
    EXPECT_NEAR(slidingForce(CoulombSlider::SpringOnTotalNormal, 0.0) / mu, 1.0, 1e-6);
    // Closing in, F_n includes the dashpot's push (~5 % here): graincal's limit stays on the
    // elastic part, Yade's follows the total.
    EXPECT_LT(slidingForce(CoulombSlider::DampedOnElasticNormal, 0.05) / mu, 0.97);
    EXPECT_NEAR(slidingForce(CoulombSlider::SpringOnTotalNormal, 0.05) / mu, 1.0, 1e-6);
}

/// The normal force of a kinematic sphere pressed onto a wall by `overlap`.
template <int D>
double wallForce(WallContact convention, double overlap) {
    using Vec = typename Space<D>::Vec;
    SimulationSettings<D> settings;
    settings.fixedTimeStep = dt;
    settings.lawOptions.wallContact = convention;
    Simulation<D> sim(settings);
    const Material m = undamped(30);
    const int mat = sim.addMaterial(m);
    sim.addWall(1, WallSide::Lower, 0.0, sim.addMaterial(wallMaterialFor(m)));
    Vec x = Vec::Zero();
    x[1] = radius;
    sim.addParticle(x, radius, mat);
    sim.blockDofs(0, dof::all);
    Vec v = Vec::Zero();
    v[1] = -overlap / (stepsPerPhase * dt);
    sim.setVelocity(0, v);
    sim.run(stepsPerPhase);
    sim.setVelocity(0, Vec::Zero());
    sim.step();
    EXPECT_NEAR((radius - sim.particles().position[0][1]) / overlap, 1.0, 1e-9);
    return sim.wall(0).normalForce;
}

template <int D>
void checkWallHertz() {
    const Material m = undamped(30);
    const Material wall = wallMaterialFor(m);
    const double effectiveYoung =
        1.0 / ((1 - m.poissonRatio * m.poissonRatio) / m.youngModulus +
               (1 - wall.poissonRatio * wall.poissonRatio) / wall.youngModulus);
    for (const double overlap : {1e-6, 1e-5}) {
        const auto hertz = [&](double rStar) {
            return 4.0 / 3.0 * effectiveYoung * std::sqrt(rStar) * std::pow(overlap, 1.5);
        };
        EXPECT_NEAR(wallForce<D>(WallContact::Plane, overlap) / hertz(radius), 1.0, 1e-9);
        EXPECT_NEAR(wallForce<D>(WallContact::Sphere, overlap) / hertz(radius / 2), 1.0, 1e-9);
    }
}

TEST(WallContactConventions, SpherePlaneHertzWithPlaneOrSphereRadiusInPlaneStrain) {
    checkWallHertz<2>();
}

TEST(WallContactConventions, SpherePlaneHertzWithPlaneOrSphereRadiusIn3D) {
    checkWallHertz<3>();
}

}  // namespace
}  // namespace graincal
