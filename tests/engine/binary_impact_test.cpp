// Binary impacts against closed-form contact mechanics: the Hertz solution (Johnson, Contact
// Mechanics, §11.4)
//   δ_max = (15 m* v² / (16 E* √R*))^{2/5},   t_c = 2.87 (m*² / (R* E*² v))^{1/5},
// the restitution of the viscous damping of SPEC §1, and the damped linear oscillator for the
// linear spring–dashpot: t_c = π / √(k/m* − (γ/2m*)²), e exact.
#include "graincal/engine/contact_laws/profiles.hpp"
#include "graincal/engine/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace graincal {
namespace {

struct ImpactRecord {
    double contactDuration = 0.0;
    double maxOverlap = 0.0;
    double speedBefore = 0.0;  ///< relative normal speed
    double speedAfter = 0.0;
    double kineticBefore = 0.0;
    double kineticAfter = 0.0;
};

Material glassLike(double restitution) {
    Material m;
    m.density = 2600;
    m.youngModulus = 800e6;
    m.poissonRatio = 0.25;
    m.frictionAngle = radians(30);
    m.restitutionNormal = restitution;
    m.restitutionTangential = restitution;
    return m;
}

/// Two equal spheres approach head-on at relative speed v; the signed overlap is sampled every
/// step and the contact start and end are interpolated between steps.
template <int D>
ImpactRecord headOnImpact(double restitution, double speed, double radius, ContactLaw law,
                          const LawOptions& options, double* smallestForce = nullptr) {
    using Vec = typename Space<D>::Vec;
    SimulationSettings<D> settings;
    settings.contactLaw = law;
    settings.lawOptions = options;
    settings.timeStepSafety = 0.05;
    settings.timeStepInterval = 1;
    Simulation<D> sim(settings);
    const int mat = sim.addMaterial(glassLike(restitution));
    const double gap = 0.01 * radius;
    Vec a = Vec::Zero(), b = Vec::Zero();
    a[0] = -radius - gap;
    b[0] = radius + gap;
    Vec va = Vec::Zero(), vb = Vec::Zero();
    va[0] = 0.5 * speed;
    vb[0] = -0.5 * speed;
    sim.addParticle(a, radius, mat, va);
    sim.addParticle(b, radius, mat, vb);

    ImpactRecord record;
    record.speedBefore = speed;
    record.kineticBefore = sim.kineticEnergy();
    auto overlap = [&] {
        const auto& p = sim.particles();
        return 2 * radius - (p.position[1] - p.position[0]).norm();
    };
    double previous = overlap(), previousTime = sim.time();
    double start = -1, end = -1;
    for (int s = 0; s < 2'000'000 && end < 0; ++s) {
        sim.step();
        const double now = overlap();
        if (smallestForce && now > 0)
            *smallestForce = std::min(*smallestForce, sim.particles().force[1][0]);
        if (previous <= 0 && now > 0)
            start = previousTime + (sim.time() - previousTime) * (-previous) / (now - previous);
        if (start >= 0 && previous > 0 && now <= 0)
            end = previousTime + (sim.time() - previousTime) * previous / (previous - now);
        record.maxOverlap = std::max(record.maxOverlap, now);
        previous = now;
        previousTime = sim.time();
    }
    EXPECT_GT(end, 0) << "the spheres never separated";
    const auto& p = sim.particles();
    record.contactDuration = end - start;
    record.speedAfter = (p.velocity[1] - p.velocity[0])[0];
    record.kineticAfter = sim.kineticEnergy();
    return record;
}

template <int D>
ImpactRecord headOnImpact(double restitution, double speed, double radius = 1e-3,
                          ContactLaw law = HertzMindlin{}, bool clip = false) {
    LawOptions options;
    options.clipAttractiveNormalForce = clip;
    return headOnImpact<D>(restitution, speed, radius, law, options);
}

double effectiveYoung(const Material& m) {
    return 1.0 / (2 * (1 - m.poissonRatio * m.poissonRatio) / m.youngModulus);
}

template <int D>
void checkElasticImpact() {
    const Material m = glassLike(1.0);
    const double radius = 1e-3;
    const double mass = 4.0 / 3.0 * M_PI * std::pow(radius, 3) * m.density;
    const double mStar = mass / 2, rStar = radius / 2, eStar = effectiveYoung(m);
    for (const double v : {0.01, 0.03, 0.1, 0.3, 1.0}) {
        const auto r = headOnImpact<D>(1.0, v, radius);
        const double duration = 2.87 * std::pow(mStar * mStar / (rStar * eStar * eStar * v), 0.2);
        const double overlap =
            std::pow(15.0 * mStar * v * v / (16.0 * eStar * std::sqrt(rStar)), 0.4);
        EXPECT_NEAR(r.contactDuration / duration, 1.0, 0.02) << "v = " << v;
        EXPECT_NEAR(r.maxOverlap / overlap, 1.0, 0.02) << "v = " << v;
        EXPECT_NEAR(r.kineticAfter / r.kineticBefore, 1.0, 0.005) << "v = " << v;
    }
}

TEST(HertzImpact, ContactDurationOverlapAndEnergyMatchTheoryInPlaneStrain) {
    checkElasticImpact<2>();
}

TEST(HertzImpact, ContactDurationOverlapAndEnergyMatchTheoryIn3D) {
    checkElasticImpact<3>();
}

TEST(HertzImpact, RestitutionMatchesTargetAtEveryVelocity) {
    for (const double e : {0.2, 0.5, 0.9}) {
        double lo = 1e9, hi = -1e9;
        for (const double v : {0.01, 0.03, 0.1, 0.3, 1.0}) {
            const auto r = headOnImpact<3>(e, v);
            const double measured = r.speedAfter / r.speedBefore;
            EXPECT_NEAR(measured, e, 0.005) << "e = " << e << ", v = " << v;
            lo = std::min(lo, measured);
            hi = std::max(hi, measured);
        }
        EXPECT_LT(hi - lo, 0.01) << "restitution depends on the impact velocity, e = " << e;
    }
}

/// A sphere thrown (or dropped, with gravity) on a wall: restitution from the speeds just before
/// the first touch and just after the last.
template <int D>
double wallImpactRestitution(double restitution, double speed, bool gravity, double radius) {
    using Vec = typename Space<D>::Vec;
    SimulationSettings<D> settings;
    settings.timeStepSafety = 0.05;
    settings.gravity = Vec::Zero();
    if (gravity) settings.gravity[1] = -9.81;
    Simulation<D> sim(settings);
    const Material m = glassLike(restitution);
    const int mat = sim.addMaterial(m);
    sim.addWall(1, WallSide::Lower, 0.0, sim.addMaterial(wallMaterialFor(m)));
    Vec x = Vec::Zero(), v = Vec::Zero();
    x[1] = 1.02 * radius;  // far enough for the time step to settle before the touch
    v[1] = -speed;
    sim.addParticle(x, radius, mat, v);
    double before = speed, after = 0.0;
    bool touched = false;
    for (int s = 0; s < 1'000'000; ++s) {
        const double vy = sim.particles().velocity[0][1];
        sim.step();
        const bool touching = sim.particles().position[0][1] < radius;
        if (!touched && touching) before = -vy;
        if (touched && !touching) {
            after = sim.particles().velocity[0][1];
            break;
        }
        touched = touched || touching;
    }
    return after / before;
}

template <int D>
void checkWallRestitution(bool gravity, double radius, std::initializer_list<double> speeds) {
    for (const double e : {0.2, 0.5, 0.9}) {
        double lo = 1e9, hi = -1e9;
        for (const double v : speeds) {
            const double measured = wallImpactRestitution<D>(e, v, gravity, radius);
            EXPECT_NEAR(measured, e, 0.005) << "e = " << e << ", v = " << v;
            lo = std::min(lo, measured);
            hi = std::max(hi, measured);
        }
        EXPECT_LT(hi - lo, 0.01) << "restitution depends on the impact velocity, e = " << e;
    }
}

TEST(WallImpact, RestitutionMatchesTargetAtEveryVelocity) {
    checkWallRestitution<2>(false, 1e-3, {0.01, 0.03, 0.1, 0.3, 1.0});
    checkWallRestitution<3>(false, 1e-3, {0.01, 0.03, 0.1, 0.3, 1.0});
}

TEST(WallDrop, RestitutionMatchesTargetWhenDroppedUnderGravity) {
    // A 0.6 mm grain (the study's smallest) dropped from 0.05 mm to 5 cm. Gravity's impulse over
    // the contact, g t_c with t_c ∝ R, is part of a slow rebound: for a 2 mm sphere at 0.01 m/s
    // and e = 0.2 it is 40 % of it, which is mechanics, not the contact law; for this grain from
    // 0.03 m/s up it stays below the tolerance.
    checkWallRestitution<2>(true, 0.3e-3, {0.03, 0.1, 0.3, 1.0});
    checkWallRestitution<3>(true, 0.3e-3, {0.03, 0.1, 0.3, 1.0});
}

TEST(HertzImpact, ClippingTheAttractiveTailRaisesTheRestitution) {
    // SPEC §1: with F_n ≥ 0 enforced, e_n = 0.2 rebounds at ≈ 0.32 and 0.5 at ≈ 0.55.
    EXPECT_NEAR(headOnImpact<3>(0.2, 0.1, 1e-3, HertzMindlin{}, true).speedAfter / 0.1, 0.32, 0.03);
    EXPECT_NEAR(headOnImpact<3>(0.5, 0.1, 1e-3, HertzMindlin{}, true).speedAfter / 0.1, 0.55, 0.03);
}

TEST(HertzImpact, YadesProfileClipsTheForceAndStillReboundsAtTheRestitution) {
    // Yade's en: in Yade 2023.02 two grains given en 0.2 and 0.5 rebound at 0.2002 and 0.49998,
    // their force never pulling; the yade profile's damping does the same at every velocity.
    const LawOptions yade = contactProfileNamed("yade").options;
    ASSERT_TRUE(yade.clipAttractiveNormalForce);
    for (const double e : {0.2, 0.5, 0.9}) {
        for (const double v : {0.01, 0.1, 1.0}) {
            double smallestForce = 0.0;
            const auto r = headOnImpact<3>(e, v, 1e-3, HertzMindlin{}, yade, &smallestForce);
            EXPECT_NEAR(r.speedAfter / r.speedBefore, e, 0.005) << "e = " << e << ", v = " << v;
            EXPECT_GE(smallestForce, 0.0) << "the contact pulled, e = " << e << ", v = " << v;
        }
    }
    // The damping ratio itself, beside the plain one (0.197): without the attractive end the same
    // e needs more damping.
    EXPECT_NEAR(clippedHertzDampingRatio(0.5), 0.233, 0.002);
    EXPECT_GT(clippedHertzDampingRatio(0.5),
              -std::sqrt(5.0 / 6.0) * dampingRatioFromRestitution(0.5));
    EXPECT_EQ(clippedHertzDampingRatio(1.0), 0.0);
}

TEST(LinearSpringDashpot, ContactDurationAndRestitutionMatchTheDampedOscillator) {
    const Material m = glassLike(1.0);
    const double radius = 1e-3;
    const double mass = 4.0 / 3.0 * M_PI * std::pow(radius, 3) * m.density;
    const double mStar = mass / 2;
    const double k = radius * m.youngModulus;  // two springs 2rE in series
    for (const double e : {1.0, 0.5, 0.2}) {
        const double l = std::log(e), beta = l / std::sqrt(l * l + M_PI * M_PI);
        const double gamma = -2 * beta * std::sqrt(k * mStar);
        const double duration = M_PI / std::sqrt(k / mStar - std::pow(gamma / (2 * mStar), 2));
        for (const double v : {0.01, 1.0}) {
            const auto r = headOnImpact<2>(e, v, radius, LinearSpringDashpot{});
            EXPECT_NEAR(r.contactDuration / duration, 1.0, 0.02) << "e = " << e << ", v = " << v;
            EXPECT_NEAR(r.speedAfter / r.speedBefore, e, 0.01) << "e = " << e << ", v = " << v;
        }
    }
}

}  // namespace
}  // namespace graincal
