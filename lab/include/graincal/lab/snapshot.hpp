#pragma once
// A picture of the grains at one instant, for files a viewer opens (VTK for ParaView): positions,
// radii, velocities and the contact forces, in 3D coordinates (z = 0 in plane strain).

#include "graincal/lab/packing.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace graincal::lab {

struct Snapshot {
    std::string label;  ///< e.g. "shear_100kPa_strain_0.050"
    double time = 0.0;
    std::vector<std::array<double, 3>> positions;
    std::vector<std::array<double, 3>> velocities;
    std::vector<double> radii;
    struct ContactForce {
        std::uint32_t first;
        std::uint32_t second;  ///< a grain, or a wall when `wall` is set
        bool wall;
        std::array<double, 3> point;  ///< contact point
        std::array<double, 3> force;  ///< on `second`
    };
    std::vector<ContactForce> contacts;
    Box box;
};

using SnapshotSink = std::function<void(const Snapshot&)>;

}  // namespace graincal::lab
