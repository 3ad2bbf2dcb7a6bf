// The engine re-orders its grains along the cells at every Verlet rebuild (particle_order.hpp);
// what it shows stays in the order of the ids the grains were added with:
// - the same grains added in another order give, per grain, the same positions, velocities,
//   forces and contacts (to round-off: the forces on a grain are summed in another order);
// - a contact's tangential history survives rebuilds that move its grains to other slots: a
//   sheared pair passed by a fast grain (a rebuild every few dozen steps) ends with the spring
//   of the same pair left alone, bit for bit.
#include "graincal/engine/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace graincal {
namespace {

constexpr double pitch = 1.2e-3;
constexpr int row = 15, depth = 5;

template <int D>
struct Grain {
    typename Space<D>::Vec position;
    typename Space<D>::Vec velocity;
    double radius;
};

/// 300 grains on a lattice, some overlapping their neighbours, thrown about at random.
template <int D>
std::vector<Grain<D>> grainsOfABed() {
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> size(0.5e-3, 0.65e-3), speed(-0.05, 0.05);
    std::vector<Grain<D>> grains;
    for (int k = 0; k < 300; ++k) {
        Grain<D> g;
        g.position[0] = pitch * (0.5 + k % row);
        if constexpr (D == 3) g.position[1] = pitch * (0.5 + k / row % depth);
        g.position[D - 1] = pitch * (0.5 + (D == 2 ? k / row : k / (depth * row)));
        for (int a = 0; a < D; ++a)
            g.velocity[a] = speed(random);
        g.radius = size(random);
        grains.push_back(g);
    }
    return grains;
}

/// A frictional, rolling bed in a box under gravity, the grains added in `order`.
template <int D>
Simulation<D> bed(const std::vector<Grain<D>>& grains, const std::vector<int>& order) {
    SimulationSettings<D> settings;
    settings.gravity[D - 1] = -9.81;
    Simulation<D> sim(settings);
    Material m;
    m.rollingResistance = 0.1;
    const int mat = sim.addMaterial(m);
    const int wallMat = sim.addMaterial(m);
    for (const int g : order)
        sim.addParticle(grains[g].position, grains[g].radius, mat, grains[g].velocity);
    for (int a = 0; a < D - 1; ++a) {
        sim.addWall(a, WallSide::Lower, 0.0, wallMat);
        sim.addWall(a, WallSide::Upper, pitch * (a == 0 ? row : depth), wallMat);
    }
    sim.addWall(D - 1, WallSide::Lower, 0.0, wallMat);
    return sim;
}

template <class Vector>
double difference(const Vector& a, const Vector& b) {
    if constexpr (std::is_same_v<Vector, double>) {
        return std::abs(a - b);
    } else {
        return (a - b).template lpNorm<Eigen::Infinity>();
    }
}

template <int D>
void expectTheSameGrainsWhateverTheOrderTheyWereAddedIn() {
    const auto grains = grainsOfABed<D>();
    std::vector<int> inOrder(grains.size()), shuffled(grains.size());
    std::iota(inOrder.begin(), inOrder.end(), 0);
    shuffled = inOrder;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(7));
    Simulation<D> a = bed<D>(grains, inOrder), b = bed<D>(grains, shuffled);
    // Long enough for dozens of rebuilds, short enough that the round-off of the sums (each
    // grain's forces added in another order) has not yet grown by the bed's chaos into
    // differences that hide a grain taken for another (mm, tenths of a newton).
    a.run(1000);
    b.run(1000);
    ASSERT_FALSE(a.failed() || b.failed());
    ASSERT_GE(a.verletRebuilds(), 30) << "the bed should have been re-ordered many times";
    // b's id of each grain.
    std::vector<std::uint32_t> idInB(grains.size());
    for (std::size_t k = 0; k < shuffled.size(); ++k)
        idInB[shuffled[k]] = std::uint32_t(k);

    const double length = 1e-12, speed = 1e-9, force = 1e-9;
    const auto& pa = a.particles();
    const auto& pb = b.particles();
    for (std::size_t g = 0; g < grains.size(); ++g) {
        const auto k = idInB[g];
        EXPECT_EQ(pa.radius[g], pb.radius[k]);
        EXPECT_LT(difference(pa.position[g], pb.position[k]), length) << "grain " << g;
        EXPECT_LT(difference(pa.velocity[g], pb.velocity[k]), speed) << "grain " << g;
        EXPECT_LT(difference(pa.angularVelocity[g], pb.angularVelocity[k]), speed / 1e-3);
        EXPECT_LT(difference(pa.force[g], pb.force[k]), force) << "grain " << g;
    }

    // The same contacts, with their histories, each listed once and in id order.
    auto sorted = [](const std::vector<ContactState<D>>& list) {
        return std::is_sorted(list.begin(), list.end(), [](const auto& x, const auto& y) {
            return std::pair(x.first, x.second) < std::pair(y.first, y.second);
        });
    };
    EXPECT_TRUE(sorted(a.pairContacts()));
    EXPECT_TRUE(sorted(b.pairContacts()));
    std::map<std::pair<std::uint32_t, std::uint32_t>, ContactState<D>> inB;
    for (const auto& c : b.pairContacts()) {
        EXPECT_LT(c.first, c.second);
        inB[{c.first, c.second}] = c;
    }
    std::size_t touching = 0;
    for (const auto& c : a.pairContacts()) {
        if (!c.touching()) continue;
        ++touching;
        auto key = std::pair(idInB[c.first], idInB[c.second]);
        const double sign = key.first < key.second ? 1.0 : -1.0;  // force on `second`
        if (sign < 0) std::swap(key.first, key.second);
        ASSERT_TRUE(inB.count(key)) << "contact " << c.first << "-" << c.second;
        const auto& other = inB[key];
        EXPECT_LT(difference(c.force, typename Space<D>::Vec(sign * other.force)), force);
        EXPECT_LT(std::abs(c.overlap - other.overlap), length);
    }
    EXPECT_GT(touching, 20u);
    for (const auto* sim : {&a, &b}) {
        const auto& walls = sim->wallContacts();
        EXPECT_TRUE(std::is_sorted(walls.begin(), walls.end(), [](const auto& x, const auto& y) {
            return std::pair(x.second, x.first) < std::pair(y.second, y.first);
        }));
    }
    EXPECT_EQ(a.wallContacts().size(), b.wallContacts().size());
    const auto sa = a.summary(), sb = b.summary();
    EXPECT_EQ(sa.particleContacts, sb.particleContacts);
    EXPECT_EQ(sa.wallContacts, sb.wallContacts);
    EXPECT_NEAR(sa.kineticEnergy, sb.kineticEnergy, 1e-9 * sa.kineticEnergy);
    EXPECT_LT(difference(a.averageStress(), b.averageStress()), 1e-9 * a.averageStress().norm());
}

/// The cell grid is numbered along the grains' longest extent last (verlet_list.cpp), whichever
/// axis that is: on a jittered lattice `cells` grains across each axis, the first list holds
/// exactly the pairs closer than r1 + r2 + skin, each once, found by comparing every pair.
template <int D>
void expectEveryPairWithinReachListed(const std::array<int, D>& cells) {
    Simulation<D> sim{SimulationSettings<D>{}};
    const int mat = sim.addMaterial(Material{});
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> size(0.5e-3, 0.6e-3), jitter(-0.1e-3, 0.1e-3);
    const double spacing = 1.1e-3;
    int count = 1;
    for (const int c : cells)
        count *= c;
    std::vector<typename Space<D>::Vec> x;
    std::vector<double> r;
    for (int k = 0; k < count; ++k) {
        typename Space<D>::Vec p;
        for (int a = 0, rest = k; a < D; rest /= cells[a], ++a)
            p[a] = spacing * (rest % cells[a]) + jitter(random);
        x.push_back(p);
        r.push_back(size(random));
        sim.addParticle(p, r.back(), mat);
    }
    sim.run(1);
    ASSERT_FALSE(sim.failed());
    const double skin = sim.verletSkin();
    ASSERT_GT(skin, 0.0);
    std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
    for (const auto& c : sim.pairContacts())
        EXPECT_TRUE(listed.insert({c.first, c.second}).second) << c.first << "-" << c.second;
    std::size_t within = 0;
    for (int i = 0; i < count; ++i)
        for (int j = i + 1; j < count; ++j) {
            const double reach = r[i] + r[j] + skin;
            // Pairs at the edge of the reach either way are the round-off's: not asked about.
            const double d2 = (x[i] - x[j]).squaredNorm();
            if (std::abs(d2 - reach * reach) < 1e-12 * reach * reach) continue;
            const bool close = d2 < reach * reach;
            within += close;
            EXPECT_EQ(listed.count({std::uint32_t(i), std::uint32_t(j)}), std::size_t(close))
                << "pair " << i << "-" << j;
        }
    EXPECT_EQ(listed.size(), within);
    EXPECT_GT(within, std::size_t(count));
}

TEST(ParticleOrder, TheListFindsEveryPairWithinReachWhicheverAxisIsLongestInPlaneStrain) {
    for (const auto& cells : {std::array{40, 8}, std::array{8, 40}, std::array{20, 20}})
        expectEveryPairWithinReachListed<2>(cells);
}

TEST(ParticleOrder, TheListFindsEveryPairWithinReachWhicheverAxisIsLongestIn3D) {
    for (const auto& cells : {std::array{14, 14, 3}, std::array{24, 5, 5}, std::array{5, 24, 5},
                              std::array{5, 5, 24}, std::array{9, 9, 9}})
        expectEveryPairWithinReachListed<3>(cells);
}

TEST(ParticleOrder, OutputsFollowTheIdsInPlaneStrain) {
    expectTheSameGrainsWhateverTheOrderTheyWereAddedIn<2>();
}

TEST(ParticleOrder, OutputsFollowTheIdsIn3D) {
    expectTheSameGrainsWhateverTheOrderTheyWereAddedIn<3>();
}

/// Two grains pressed together and sheared (both kinematic), with or without a third that runs
/// past them, never touching, fast enough to force a rebuild every ~40 steps and to move from
/// before the pair to after it in the cells' order.
template <int D>
ContactState<D> shearedPair(bool passedBy, std::int64_t* rebuilds) {
    using Vec = typename Space<D>::Vec;
    constexpr double r = 1e-3;
    SimulationSettings<D> settings;
    settings.fixedTimeStep = 1e-7;
    Simulation<D> sim(settings);
    Material m;
    m.frictionAngle = radians(60);
    const int mat = sim.addMaterial(m);
    auto kinematic = [&](Vec x, Vec v) {
        const int id = sim.addParticle(x, r, mat, v);
        sim.blockDofs(id, dof::all);
    };
    if (passedBy) {
        Vec x = Vec::Zero(), v = Vec::Zero();
        x[0] = -3.5 * r;
        x[1] = -6 * r;
        v[1] = 20.0;
        kinematic(x, v);
    }
    Vec second = Vec::Zero(), shear = Vec::Zero();
    second[0] = 1.99 * r;
    shear[D - 1] = 0.01;
    kinematic(Vec::Zero(), shear);
    kinematic(second, Vec::Zero());
    sim.run(6000);
    *rebuilds = sim.verletRebuilds();
    const auto& pairs = sim.pairContacts();
    const auto pair = std::find_if(pairs.begin(), pairs.end(), [&](const auto& c) {
        return c.first == (passedBy ? 1u : 0u) && c.second == (passedBy ? 2u : 1u);
    });
    EXPECT_NE(pair, pairs.end());
    return *pair;
}

template <int D>
void expectTheHistoryToSurviveRebuilds() {
    std::int64_t alone = 0, passed = 0;
    const auto reference = shearedPair<D>(false, &alone);
    const auto c = shearedPair<D>(true, &passed);
    EXPECT_LE(alone, 2);
    EXPECT_GE(passed, 100);
    ASSERT_TRUE(reference.touching());
    EXPECT_GT(Space<D>::norm(reference.shear), 1e-6);  // a spring loaded over the whole run
    EXPECT_EQ(c.shear, reference.shear);
    EXPECT_EQ(c.force, reference.force);
    EXPECT_EQ(c.overlap, reference.overlap);
}

TEST(ParticleOrder, ContactHistorySurvivesRebuildsInPlaneStrain) {
    expectTheHistoryToSurviveRebuilds<2>();
}

TEST(ParticleOrder, ContactHistorySurvivesRebuildsIn3D) {
    expectTheHistoryToSurviveRebuilds<3>();
}

}  // namespace
}  // namespace graincal
