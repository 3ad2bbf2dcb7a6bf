#pragma once
// A loose plane-strain bed for servo tests: grains of the study's grading (SPEC §2, by number)
// at the nodes of a square lattice wider than the largest grain, so that walls have to close in.

#include <random>
#include <vector>

namespace graincal::testing {

struct LatticeGrain {
    double x, y, radius;  ///< m
};

inline std::vector<LatticeGrain> looseLattice(int columns, int rows, double pitch, unsigned seed) {
    const double diameters[] = {0.6e-3, 0.9e-3, 1.2e-3, 1.5e-3, 1.8e-3, 2.1e-3, 2.4e-3};
    const double byNumber[] = {0.011, 0.224, 0.447, 0.239, 0.065, 0.012, 0.002};
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> uniform(0, 1);
    std::vector<LatticeGrain> grains;
    for (int k = 0; k < columns * rows; ++k) {
        double u = uniform(random), cumulative = byNumber[0];
        int size = 0;
        while (u > cumulative && size < 6)
            cumulative += byNumber[++size];
        grains.push_back(
            {pitch * (0.5 + k % columns), pitch * (0.5 + k / columns), 0.5 * diameters[size]});
    }
    return grains;
}

}  // namespace graincal::testing
