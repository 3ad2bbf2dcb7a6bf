#pragma once
// The fields of a lab result that code reads back — the calibration's measurements, the bench,
// the tests' synthetic laboratory — declared once: the lab report writes them with these names
// and the readers read them through readNumber, so a renamed field is either renamed on both
// sides or a ResultFieldError naming it, never a target that silently reads NaN.
//
// A null value (or a null object on the way, "peak": null) means "not measured": the curve did
// not give it. A missing key means the writer and the reader disagree, which is an error.

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace graincal::contract::result {

// The names, shared by the writer (lab_report.cpp) and the paths below.
inline constexpr const char* kStages = "stages";
inline constexpr const char* kStatus = "status";
inline constexpr const char* kReason = "reason";
inline constexpr const char* kSpec = "spec";
inline constexpr const char* kConfiningKPa = "confining_kPa";
inline constexpr const char* kIsotropic = "isotropic";
inline constexpr const char* kPorosity = "porosity";
inline constexpr const char* kPeak = "peak";
inline constexpr const char* kMeasuredPeak = "measured_peak";
inline constexpr const char* kResidual = "residual";
inline constexpr const char* kFrictionAngleDeg = "friction_angle_deg";
inline constexpr const char* kElasticity = "elasticity";
inline constexpr const char* kYoungModulusMPa = "young_modulus_MPa";
inline constexpr const char* kYoungModulus50MPa = "young_modulus_50_MPa";
inline constexpr const char* kPoissonRatio = "poisson_ratio";
inline constexpr const char* kInitialModulusMPa = "E_initial_MPa";
inline constexpr const char* kSecantModulus50MPa = "E50_MPa";
inline constexpr const char* kDilatancyAngleDeg = "dilatancy_angle_deg";
inline constexpr const char* kKappa = "kappa";
inline constexpr const char* kLambda = "lambda";
inline constexpr const char* kPreconsolidationKPa = "preconsolidation_kPa";
inline constexpr const char* kPreconsolidationFromStrainKPa = "preconsolidation_from_strain_kPa";
inline constexpr const char* kVoidRatio = "void_ratio";
// Each quantity under each definition a calibration target can name (lab_report.cpp).
inline constexpr const char* kDefinitions = "definitions";
inline constexpr const char* kFrictionDeg = "friction_deg";
inline constexpr const char* kPoisson = "poisson";
inline constexpr const char* kModulusMPa = "E_MPa";
inline constexpr const char* kSecant50 = "secant50";
inline constexpr const char* kUnloadReload = "unload_reload";
inline constexpr const char* kE50 = "E50";
inline constexpr const char* kEur = "E_ur";

/// A field as the keys from the object that holds it, {"peak", "friction_angle_deg"}.
struct Field {
    std::vector<std::string_view> keys;
    Field(std::initializer_list<std::string_view> path) : keys(path) {}
    std::string pointer() const;  ///< "/peak/friction_angle_deg"
};

/// What a shear stage (result["stages"][k]) says, and what a whole result says.
namespace stage {
inline const Field status{kStatus};
inline const Field reason{kReason};
inline const Field isotropicPorosity{kIsotropic, kPorosity};
inline const Field peakFrictionDeg{kPeak, kFrictionAngleDeg};
inline const Field measuredPeakFrictionDeg{kMeasuredPeak, kFrictionAngleDeg};
inline const Field residualFrictionDeg{kResidual, kFrictionAngleDeg};
inline const Field youngModulusMPa{kElasticity, kYoungModulusMPa};
inline const Field youngModulus50MPa{kElasticity, kYoungModulus50MPa};
inline const Field poissonRatio{kPoissonRatio};
inline const Field initialModulusMPa{kInitialModulusMPa};
inline const Field secantModulus50MPa{kSecantModulus50MPa};
/// Written where the stage was interpreted (not on a curve too short to fit): null when the
/// volumetric fit is not usable.
inline const Field dilatancyAngleDeg{kDilatancyAngleDeg};
namespace definition {
inline const Field measuredPeakFrictionDeg{kDefinitions, kFrictionDeg, kMeasuredPeak};
inline const Field secantModulus50MPa{kDefinitions, kModulusMPa, kE50};
inline const Field unloadReloadModulusMPa{kDefinitions, kModulusMPa, kEur};
inline const Field poissonSecant50{kDefinitions, kPoisson, kSecant50};
inline const Field poissonUnloadReload{kDefinitions, kPoisson, kUnloadReload};
}  // namespace definition
}  // namespace stage

/// The fields a shear stage must have, each a value or null: the writer's side of the contract.
const std::vector<const Field*>& shearStageFields();

/// What an oedometer result says.
namespace oedometer {
inline const Field kappa{kKappa};
inline const Field lambda{kLambda};
inline const Field preconsolidationKPa{kPreconsolidationKPa};
inline const Field preconsolidationFromStrainKPa{kPreconsolidationFromStrainKPa};
}  // namespace oedometer

/// A field the reader expects and the result does not have; `field()` is its JSON pointer from
/// the object read ("/stages/0/peak/friction_angle_deg" when `where` was "/stages/0").
class ResultFieldError : public std::runtime_error {
  public:
    ResultFieldError(std::string field, const std::string& message)
        : std::runtime_error(field + ": " + message), field_(std::move(field)) {}
    const std::string& field() const { return field_; }

  private:
    std::string field_;
};

/// The value at `field` of `object`: null when it, or an object on its way, is null. Throws
/// ResultFieldError when a key is missing; `where` (a JSON pointer) prefixes the message.
const nlohmann::json& read(const nlohmann::json& object, const Field& field,
                           std::string_view where = "");

/// A number, or nullopt when not measured (null). Throws ResultFieldError when the key is
/// missing or the value is neither a number nor null.
std::optional<double> readNumber(const nlohmann::json& object, const Field& field,
                                 std::string_view where = "");

/// A string; throws ResultFieldError when missing or not a string.
std::string readText(const nlohmann::json& object, const Field& field, std::string_view where = "");

}  // namespace graincal::contract::result
