#pragma once
// A particle or wall material, in SI units. The contact properties of a pair are derived from
// its two materials by each contact law (see contact_laws/), never stored per particle.

#include <stdexcept>
#include <string>

namespace graincal {

/// A parameter outside its allowed range. The message names the field and the range, so it can
/// be shown to a user as it is.
class InvalidParameter : public std::invalid_argument {
  public:
    InvalidParameter(const std::string& field, const std::string& allowed, double value);
    const std::string& field() const { return field_; }

  private:
    std::string field_;
};

struct Material {
    double density = 2600.0;                    ///< kg/m³
    double youngModulus = 800e6;                ///< Pa
    double poissonRatio = 0.25;                 ///< −
    double frictionAngle = 0.5235987755982988;  ///< rad (30°)
    double restitutionNormal = 0.5;             ///< e_n ∈ (0, 1]
    double restitutionTangential = 0.5;         ///< e_t ∈ (0, 1]
    double rollingResistance = 0.0;             ///< μ_r ≥ 0 (dimensionless lever arm / radius)

    /// Throws InvalidParameter naming the first field outside its range. `context` prefixes the
    /// field name ("material", "wall_material") so a message points at the right input.
    void validate(const std::string& context = "material") const;
};

/// The study's walls: the particles' material with E ten times larger.
Material wallMaterialFor(const Material& particles, double stiffnessFactor = 10.0);

double degrees(double radians);
double radians(double degrees);

}  // namespace graincal
