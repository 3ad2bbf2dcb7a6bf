// A run split over threads (SimulationSettings::threads) gives the run on one thread bit for bit:
// every pass is cut into chunks that compute the same whichever thread takes them, and each
// grain's sums are made in one fixed order (engine/src/gather.hpp), so 1, 2 and 3 threads must
// agree to the last bit on every position, velocity, force, torque, wall and contact history,
// here after a few thousand steps of a sample that is compressed (contacts form and break, the
// Verlet list is rebuilt, the time step is re-estimated), in plane strain with rolling resistance
// and in 3D without, and with more threads than cores. One thread takes the plain scatter loop
// and several the shares and the gather: the comparison holds the two paths to the same
// additions in the same order.
#include "graincal/engine/simulation.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace graincal {
namespace {

std::uint64_t bits(double x) {
    return std::bit_cast<std::uint64_t>(x);
}

/// Appends the bit patterns of a vector or a scalar.
template <class T>
void append(std::vector<std::uint64_t>& out, const T& value) {
    if constexpr (std::is_arithmetic_v<T>) {
        out.push_back(bits(double(value)));
    } else {
        for (Eigen::Index k = 0; k < value.size(); ++k)
            out.push_back(bits(value[k]));
    }
}

/// The whole state as bit patterns, grouped by what it is so that a failure names the group.
template <int D>
std::map<std::string, std::vector<std::uint64_t>> state(Simulation<D>& sim) {
    std::map<std::string, std::vector<std::uint64_t>> s;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        append(s["position"], p.position[i]);
        append(s["velocity"], p.velocity[i]);
        append(s["angular velocity"], p.angularVelocity[i]);
        append(s["force"], p.force[i]);
        append(s["torque"], p.torque[i]);
    }
    for (const auto& w : sim.walls()) {
        append(s["walls"], w.position);
        append(s["walls"], w.velocity);
        append(s["walls"], w.normalForce);
        append(s["walls"], w.contactStiffness);
        append(s["walls"], w.servoIntegral);
        append(s["walls"], w.force);
    }
    for (const auto* list : {&sim.pairContacts(), &sim.wallContacts()}) {
        for (const auto& c : *list) {
            append(s["contact pairs"], c.first);
            append(s["contact pairs"], c.second);
            append(s["contact history"], c.force);
            append(s["contact history"], c.shear);
            append(s["contact history"], c.rollingTorque);
            append(s["contact history"], c.normalForce);
            append(s["contact history"], c.overlap);
        }
    }
    append(s["clock"], sim.time());
    append(s["clock"], sim.timeStep());
    append(s["clock"], double(sim.steps()));
    append(s["clock"], double(sim.verletRebuilds()));
    return s;
}

template <int D>
std::size_t touching(const Simulation<D>& sim) {
    std::size_t n = 0;
    for (const auto& c : sim.pairContacts())
        n += c.touching();
    return n;
}

/// Grains of the study's size range on a jittered lattice in a box of servo walls at 100 kPa,
/// so that the first thousands of steps compress it: taller than wide, or (`flat`) wider than
/// tall, so that the cell grid runs along another axis first and the threads' parts are cut
/// across a horizontal axis, not the height.
template <int D>
Simulation<D> sample(int threads, bool rolling, bool flat = false) {
    SimulationSettings<D> settings;
    settings.threads = threads;
    settings.cundallDamping = rolling ? 0.2 : 0.0;
    settings.gravity = SimulationSettings<D>::Vec::Zero();
    settings.gravity[D - 1] = -9.81;
    Simulation<D> sim(settings);
    Material grains;
    grains.frictionAngle = radians(30);
    if (rolling) grains.rollingResistance = 0.1;
    const int grainMaterial = sim.addMaterial(grains);
    const int wallMaterial = sim.addMaterial(wallMaterialFor(grains));
    const int across = flat ? (D == 2 ? 30 : 11) : (D == 2 ? 12 : 6);
    const int up = flat ? (D == 2 ? 8 : 3) : (D == 2 ? 20 : 8);
    // Neighbours overlap from the start and every grain moves at ~0.5 m/s: contacts form and
    // break at once, and the grains soon move far enough to rebuild the list.
    const double pitch = 1.7e-3;
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> radius(0.75e-3, 0.9e-3), jitter(-0.07e-3, 0.07e-3),
        speed(-0.5, 0.5);
    const int count = D == 2 ? across * up : across * across * up;
    for (int k = 0; k < count; ++k) {
        typename Space<D>::Vec x;
        x[0] = pitch * (0.5 + k % across) + jitter(random);
        if constexpr (D == 3) x[1] = pitch * (0.5 + (k / across) % across) + jitter(random);
        x[D - 1] = pitch * (0.5 + k / (D == 2 ? across : across * across)) + jitter(random);
        typename Space<D>::Vec v;
        for (int a = 0; a < D; ++a)
            v[a] = speed(random);
        sim.addParticle(x, radius(random), grainMaterial, v);
    }
    for (int a = 0; a < D; ++a) {
        const double extent = pitch * (a == D - 1 ? up : across);
        const int lower = sim.addWall(a, WallSide::Lower, 0.0, wallMaterial);
        const int upper = sim.addWall(a, WallSide::Upper, extent, wallMaterial);
        StressServo servo;
        servo.maxSpeed = 0.05;
        sim.setWallStressGoal(upper, 100e3, servo);
        if (a < D - 1) sim.setWallStressGoal(lower, 100e3, servo);
    }
    return sim;
}

template <int D>
void expectSameForAnyThreadCount(bool rolling, bool flat = false) {
    // Not trivially equal: as long as it takes the run to have contacts and rebuilt its list.
    Simulation<D> one = sample<D>(1, rolling, flat);
    std::int64_t steps = 0;
    while (steps < 20000 && (touching(one) < one.particleCount() / 2 || one.verletRebuilds() < 4)) {
        one.run(1000);
        steps += 1000;
    }
    ASSERT_FALSE(one.failed()) << one.failure()->message;
    ASSERT_GE(touching(one), one.particleCount() / 2);
    ASSERT_GE(one.verletRebuilds(), 4);
    const auto expected = state(one);
    for (const int threads : {2, 3}) {
        Simulation<D> split = sample<D>(threads, rolling, flat);
        split.run(steps);
        const auto got = state(split);
        for (const auto& [what, values] : expected)
            EXPECT_TRUE(got.at(what) == values)
                << what << " differs on " << threads << " threads from one thread";
    }
}

TEST(Threads, PlaneStrainWithRollingResistanceIsBitIdenticalOnOneTwoAndThreeThreads) {
    expectSameForAnyThreadCount<2>(true);
}

TEST(Threads, ThreeDIsBitIdenticalOnOneTwoAndThreeThreads) {
    expectSameForAnyThreadCount<3>(false);
}

TEST(Threads, AFlatThreeDBedIsBitIdenticalOnOneTwoAndThreeThreads) {
    expectSameForAnyThreadCount<3>(true, true);
}

TEST(Threads, AWidePlaneStrainSampleIsBitIdenticalOnOneTwoAndThreeThreads) {
    expectSameForAnyThreadCount<2>(false, true);
}

TEST(Threads, ACopyRunsOnThreadsOfItsOwnAndStaysBitIdentical) {
    Simulation<2> original = sample<2>(2, true);
    original.run(1000);
    Simulation<2> copy(original);
    original.run(1000);
    copy.run(1000);
    EXPECT_TRUE(state(copy) == state(original));
}

TEST(Threads, RunsThatOutnumberTheCoresFinishBitIdentical) {
    // Four runs of three threads each at once, on a machine of a few cores: most passes find a
    // worker not yet scheduled, and its caller takes the chunks the worker has not. Every run
    // still ends on the one-thread state.
    Simulation<2> one = sample<2>(1, true);
    one.run(2000);
    const auto expected = state(one);
    std::vector<Simulation<2>> runs;
    for (int k = 0; k < 4; ++k)
        runs.push_back(sample<2>(3, true));
    std::vector<std::thread> callers;
    for (auto& run : runs)
        callers.emplace_back([&run] { run.run(2000); });
    for (auto& caller : callers)
        caller.join();
    for (auto& run : runs)
        EXPECT_TRUE(state(run) == expected);
}

TEST(Threads, AThreadCountOutsideItsRangeIsRefused) {
    SimulationSettings<2> settings;
    settings.threads = 0;
    EXPECT_THROW(Simulation<2>{settings}, InvalidParameter);
    settings.threads = SimulationSettings<2>::maxThreads + 1;
    EXPECT_THROW(Simulation<2>{settings}, InvalidParameter);
}

}  // namespace
}  // namespace graincal
