#pragma once
// Packings: generated to a target porosity with a grading, or read from plain text rows
// "x y z r" with '#' comments (the format of Yade's export.text / ymport.text), so that a study
// can be repeated on the very same grains in another program.
//
// Generation (random placement + radius growth, then relaxation under a small stress):
//  1. the number of grains is what fills the box at the target porosity, drawn from the grading;
//  2. they are placed at random, without overlap, at 0.6 of their size (random sequential
//     addition, largest first);
//  3. they grow back to their size inside the fixed box, frictionless and with non-viscous
//     damping, ending at exactly the target porosity;
//  4. the walls then hold a small isotropic stress (1 kPa by default) with the generation
//     friction (0 by default: the densest state of the grading) until equilibrium, and the
//     packing is reported as it stands: porosity, count, coordination number.
// A target denser than the grading packs, or looser than the generation friction can hold,
// fails with a reason that says which and what to change.
// Axes: plane strain x (width), y (height); 3D x (width), y (depth), z (height).

#include "graincal/engine/lab/grading.hpp"
#include "graincal/engine/lab/run_control.hpp"
#include "graincal/engine/material.hpp"

#include <array>
#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace graincal::lab {

enum class Mode { PlaneStrain, ThreeD };

/// A run that could not go on; the message says why and what to change.
class LabError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct Box {
    std::array<double, 3> lower{0, 0, 0};
    std::array<double, 3> upper{0, 0, 0};
    double extent(int axis) const { return upper[axis] - lower[axis]; }
};

struct Packing {
    Mode mode = Mode::PlaneStrain;
    std::vector<std::array<double, 3>> centres;  ///< m; z = 0 in plane strain
    std::vector<double> radii;                   ///< m
    Box box;                                     ///< where the walls stand
    double porosity = 0.0;
    double coordinationNumber = 0.0;
    double stressPa = 0.0;  ///< mean wall stress it was left under
    std::size_t size() const { return radii.size(); }
    double meanDiameter() const;
    double maxDiameter() const;
};

struct PackingSpec {
    Mode mode = Mode::PlaneStrain;
    double width = 0.05;   ///< m, x
    double height = 0.10;  ///< m, the axial direction (y in plane strain, z in 3D)
    double depth = 0.0;    ///< m, y in 3D
    double porosity = 0.16;
    Grading grading = Grading::study();
    std::uint64_t seed = 1;
    Material material;              ///< density, stiffness, restitution of the grains
    double generationFriction = 0;  ///< rad, while relaxing
    double generationStress = 1e3;  ///< Pa
    double wallStiffnessFactor = 10;
    double thickness = 0.0;  ///< plane strain; 0 → 1.01 × the largest diameter
    std::int64_t maxRelaxationSteps = 3'000'000;

    void validate() const;  ///< InvalidParameter naming the field
};

Packing generatePacking(const PackingSpec& spec, const RunControl& control = {});

/// Reads "x y z r" rows; in plane strain the coordinate that is constant (to 1e-9 of the spread)
/// is the out-of-plane axis and the other two become (x, y) in order. The walls go at the
/// bounding box of the grains. Throws LabError with the line number on bad input.
Packing readPackingText(std::istream& in, Mode mode);
void writePackingText(std::ostream& out, const Packing& packing);

}  // namespace graincal::lab
