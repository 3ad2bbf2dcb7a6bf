#include "graincal/engine/lab/packing.hpp"

#include "graincal/engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

namespace graincal::lab {

namespace {

constexpr double placementScale = 0.6;
constexpr std::int64_t growthSteps = 20000;
constexpr int growthChunk = 100;

void require(bool ok, const std::string& field, const std::string& allowed, double value) {
    if (!ok || std::isnan(value)) throw InvalidParameter(field, allowed, value);
}

double solidMeasure(int dim, double r) {
    return dim == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

/// Random sequential addition of spheres of the given radii (largest first) in a box, with a
/// margin of one radius from every face; a uniform grid keeps each try local.
template <int D>
std::vector<typename Space<D>::Vec> placeAtRandom(const std::vector<double>& radii,
                                                  const std::array<double, D>& size,
                                                  std::uint64_t seed) {
    using Vec = typename Space<D>::Vec;
    std::mt19937_64 random(seed ^ 0x9e3779b97f4a7c15ull);
    auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53; };
    const double cell = 2.0 * radii.front();
    std::array<int, D> cells{};
    std::size_t total = 1;
    for (int a = 0; a < D; ++a) {
        cells[a] = std::max(1, int(size[a] / cell));
        total *= std::size_t(cells[a]);
    }
    std::vector<std::vector<std::uint32_t>> grid(total);
    auto cellOf = [&](const Vec& x, int a) {
        return std::clamp(int(x[a] / size[a] * cells[a]), 0, cells[a] - 1);
    };
    std::vector<Vec> placed;
    placed.reserve(radii.size());
    for (const double r : radii) {
        bool done = false;
        for (int attempt = 0; attempt < 200000 && !done; ++attempt) {
            Vec x;
            for (int a = 0; a < D; ++a)
                x[a] = r + uniform() * (size[a] - 2 * r);
            std::array<int, D> home{};
            for (int a = 0; a < D; ++a)
                home[a] = cellOf(x, a);
            bool free = true;
            const int shells = D == 2 ? 9 : 27;
            for (int s = 0; s < shells && free; ++s) {
                std::size_t index = 0;
                int code = s;
                bool inside = true;
                for (int a = D - 1; a >= 0; --a) {
                    const int c = home[a] + (code % 3) - 1;
                    code /= 3;
                    if (c < 0 || c >= cells[a]) inside = false;
                    index = index * std::size_t(cells[a]) + std::size_t(std::max(c, 0));
                }
                if (!inside) continue;
                for (const auto j : grid[index]) {
                    const double reach = r + radii[j];
                    if ((placed[j] - x).squaredNorm() < reach * reach) {
                        free = false;
                        break;
                    }
                }
            }
            if (!free) continue;
            std::size_t index = 0;
            for (int a = D - 1; a >= 0; --a)
                index = index * std::size_t(cells[a]) + home[a];
            grid[index].push_back(std::uint32_t(placed.size()));
            placed.push_back(x);
            done = true;
        }
        if (!done)
            throw LabError("could not place " + std::to_string(radii.size()) +
                           " grains without overlap in the box: it is too small for the grading");
    }
    return placed;
}

template <int D>
Packing generate(const PackingSpec& spec, const RunControl& control) {
    std::array<double, D> size{};
    size[0] = spec.width;
    if constexpr (D == 2) {
        size[1] = spec.height;
    } else {
        size[1] = spec.depth;
        size[2] = spec.height;
    }
    double boxMeasure = 1.0;
    for (const double s : size)
        boxMeasure *= s;

    // 1. The grains that fill the box at the target porosity.
    GradingSampler sampler(spec.grading, spec.seed);
    std::vector<double> radii;
    double solid = 0.0;
    const double wanted = (1.0 - spec.porosity) * boxMeasure;
    while (solid < wanted) {
        const double r = 0.5 * sampler.next();
        radii.push_back(r);
        solid += solidMeasure(D, r);
        if (radii.size() > 2'000'000)
            throw LabError("the sample would hold more than 2 000 000 grains: make it smaller");
    }
    if (radii.size() < 10)
        throw LabError("the sample holds only " + std::to_string(radii.size()) +
                       " grains: make it larger than a few grain diameters");
    std::sort(radii.begin(), radii.end(), std::greater<>());
    // The last grain overshoots the target: the box grows by that much in height (a fraction of a
    // grain), so the grains keep their sieve sizes and the porosity is the target exactly.
    size[D - 1] *= solid / wanted;

    // 2. Random placement at reduced size.
    std::vector<double> small(radii);
    for (auto& r : small)
        r *= placementScale;
    const auto positions = placeAtRandom<D>(small, size, spec.seed);

    // 3. Frictionless growth in the fixed box.
    SimulationSettings<D> settings;
    settings.cundallDamping = 0.3;
    settings.thickness = spec.thickness > 0 ? spec.thickness : 1.01 * 2.0 * radii.front();
    Simulation<D> sim(settings);
    Material grains = spec.material;
    grains.frictionAngle = 0.0;
    const int grainMaterial = sim.addMaterial(grains);
    Material wall = wallMaterialFor(grains, spec.wallStiffnessFactor);
    const int wallMaterial = sim.addMaterial(wall);
    for (std::size_t i = 0; i < radii.size(); ++i)
        sim.addParticle(positions[i], small[i], grainMaterial);
    std::array<int, 2 * D> walls{};
    for (int a = 0; a < D; ++a) {
        walls[2 * a] = sim.addWall(a, WallSide::Lower, 0.0, wallMaterial);
        walls[2 * a + 1] = sim.addWall(a, WallSide::Upper, size[a], wallMaterial);
    }
    const double perChunk = std::pow(1.0 / placementScale, double(growthChunk) / growthSteps);
    double scale = placementScale;
    while (scale < 1.0 && !sim.failed()) {
        const double factor = std::min(perChunk, 1.0 / scale);
        sim.scaleRadii(factor);
        scale *= factor;
        sim.run(growthChunk);
        control.report(
            {"packing: growing grains", 0.3 * (scale - placementScale) / (1.0 - placementScale)});
        if (control.stopRequested()) throw LabError("cancelled on request");
    }
    if (sim.failed()) throw LabError("packing failed while growing: " + sim.failure()->message);

    // 4. Relax under the generation stress with the generation friction.
    grains.frictionAngle = spec.generationFriction;
    sim.setMaterial(grainMaterial, grains);
    Material relaxedWall = wallMaterialFor(grains, spec.wallStiffnessFactor);
    relaxedWall.frictionAngle = 0.0;
    sim.setMaterial(wallMaterial, relaxedWall);
    for (int a = 0; a < D; ++a) {
        for (int side = 0; side < 2; ++side) {
            StressServo servo;
            servo.maxSpeed = 1.0 * size[a];  // a strain rate of 1/s
            sim.setWallStressGoal(walls[2 * a + side], spec.generationStress, servo);
        }
    }
    StateSummary state;
    std::int64_t relaxed = 0;
    // A packing needs less than a test (whose first stage brings it to equilibrium anyway): it is
    // done when the walls hold the stress and the porosity has stopped changing, which comes long
    // before the last of the unbalanced force has died out in a frictionless packing.
    double previousPorosity = sim.porosity();
    for (;;) {
        sim.run(2000);
        relaxed += 2000;
        state = sim.summary();
        double error = 0.0;
        for (const int w : walls)
            error = std::max(error, std::abs(sim.wallStress(w) / spec.generationStress - 1.0));
        const double porosity = sim.porosity();
        const bool settled = std::abs(porosity - previousPorosity) < 2e-5;
        previousPorosity = porosity;
        control.report({"packing: relaxing", 0.3 + 0.7 * std::min(1.0, double(relaxed) / 2e5)});
        if (sim.failed())
            throw LabError("packing failed while relaxing: " + sim.failure()->message);
        if (control.stopRequested()) throw LabError("cancelled on request");
        if ((error <= 0.02 && settled && state.unbalancedForce <= 0.05) ||
            relaxed >= spec.maxRelaxationSteps)
            break;
    }

    Packing packing;
    packing.mode = D == 2 ? Mode::PlaneStrain : Mode::ThreeD;
    packing.porosity = sim.porosity();
    packing.coordinationNumber = state.coordinationNumber;
    double stress = 0.0;
    for (const int w : walls)
        stress += sim.wallStress(w) / (2 * D);
    packing.stressPa = stress;
    for (int a = 0; a < D; ++a) {
        packing.box.lower[a] = sim.wall(walls[2 * a]).position;
        packing.box.upper[a] = sim.wall(walls[2 * a + 1]).position;
    }
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        std::array<double, 3> c{0, 0, 0};
        for (int a = 0; a < D; ++a)
            c[a] = p.position[i][a];
        packing.centres.push_back(c);
        packing.radii.push_back(p.radius[i]);
    }

    constexpr double porosityTolerance = 0.01;
    if (packing.porosity > spec.porosity + porosityTolerance) {
        std::ostringstream out;
        out << "the packing relaxed to porosity " << packing.porosity << ", above the target "
            << spec.porosity << ": the target is denser than this grading packs (its densest "
            << "random state is near " << packing.porosity << "); ask for a higher porosity";
        throw LabError(out.str());
    }
    if (packing.porosity < spec.porosity - porosityTolerance) {
        std::ostringstream out;
        out << "the packing collapsed to porosity " << packing.porosity << ", below the target "
            << spec.porosity << ": generation friction " << degrees(spec.generationFriction)
            << " deg cannot hold so loose a structure; raise generation_friction_deg";
        throw LabError(out.str());
    }
    return packing;
}

}  // namespace

double Packing::meanDiameter() const {
    double sum = 0;
    for (const double r : radii)
        sum += 2 * r;
    return radii.empty() ? 0.0 : sum / double(radii.size());
}

double Packing::maxDiameter() const {
    double largest = 0;
    for (const double r : radii)
        largest = std::max(largest, 2 * r);
    return largest;
}

void PackingSpec::validate() const {
    require(width > 0 && std::isfinite(width), "sample.width_mm", "(0, inf) mm", width * 1e3);
    require(height > 0 && std::isfinite(height), "sample.height_mm", "(0, inf) mm", height * 1e3);
    if (mode == Mode::ThreeD)
        require(depth > 0 && std::isfinite(depth), "sample.depth_mm", "(0, inf) mm", depth * 1e3);
    // Random packings of spheres: plane-strain disk areas jam near 0.16 (polydisperse) and hold
    // up to ~0.30 with friction; 3D sphere volumes near 0.36, up to ~0.46.
    if (mode == Mode::PlaneStrain)
        require(porosity >= 0.12 && porosity <= 0.30, "sample.porosity",
                "[0.12, 0.30] (random packings of disks in plane strain)", porosity);
    else
        require(porosity >= 0.33 && porosity <= 0.48, "sample.porosity",
                "[0.33, 0.48] (random packings of spheres)", porosity);
    grading.validate();
    material.validate("material");
    require(generationFriction >= 0 && generationFriction < std::numbers::pi / 2,
            "sample.generation_friction_deg", "[0, 90)", degrees(generationFriction));
    require(generationStress > 0 && std::isfinite(generationStress), "sample.generation_stress_kPa",
            "(0, inf) kPa", generationStress * 1e-3);
    require(wallStiffnessFactor > 0 && std::isfinite(wallStiffnessFactor), "walls.stiffness_factor",
            "(0, inf)", wallStiffnessFactor);
    require(thickness >= 0 && std::isfinite(thickness), "sample.thickness_mm",
            "0 (1.01 x largest diameter) or (0, inf) mm", thickness * 1e3);
    const double smallest = std::min({width, height, mode == Mode::ThreeD ? depth : width});
    require(smallest >= 4 * grading.maxDiameter(), "sample", "at least 4 largest grains wide",
            smallest / grading.maxDiameter());
}

Packing generatePacking(const PackingSpec& spec, const RunControl& control) {
    spec.validate();
    return spec.mode == Mode::PlaneStrain ? generate<2>(spec, control) : generate<3>(spec, control);
}

}  // namespace graincal::lab
