#include "graincal/engine/material.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace graincal {

namespace {
std::string describe(const std::string& field, const std::string& allowed, double value) {
    std::ostringstream out;
    out << field << " = " << value << " is outside the allowed range " << allowed;
    return out.str();
}

void require(bool ok, const std::string& field, const std::string& allowed, double value) {
    if (!ok || std::isnan(value)) throw InvalidParameter(field, allowed, value);
}
}  // namespace

InvalidParameter::InvalidParameter(const std::string& field, const std::string& allowed,
                                   double value)
    : std::invalid_argument(describe(field, allowed, value)), field_(field) {}

void Material::validate(const std::string& context) const {
    const std::string p = context + ".";
    require(density > 0 && std::isfinite(density), p + "density", "(0, inf) kg/m3", density);
    require(youngModulus > 0 && std::isfinite(youngModulus), p + "young_modulus", "(0, inf) Pa",
            youngModulus);
    require(poissonRatio > -1.0 && poissonRatio < 0.5, p + "poisson_ratio", "(-1, 0.5)",
            poissonRatio);
    require(frictionAngle >= 0 && frictionAngle < std::numbers::pi / 2, p + "friction_angle_deg",
            "[0, 90) degrees", degrees(frictionAngle));
    require(restitutionNormal > 0 && restitutionNormal <= 1, p + "restitution_normal", "(0, 1]",
            restitutionNormal);
    require(restitutionTangential > 0 && restitutionTangential <= 1, p + "restitution_tangential",
            "(0, 1]", restitutionTangential);
    require(rollingResistance >= 0 && std::isfinite(rollingResistance), p + "rolling_resistance",
            "[0, inf)", rollingResistance);
}

Material wallMaterialFor(const Material& particles, double stiffnessFactor) {
    Material wall = particles;
    wall.youngModulus *= stiffnessFactor;
    return wall;
}

double degrees(double radians) {
    return radians * 180.0 / std::numbers::pi;
}
double radians(double degrees) {
    return degrees * std::numbers::pi / 180.0;
}

}  // namespace graincal
