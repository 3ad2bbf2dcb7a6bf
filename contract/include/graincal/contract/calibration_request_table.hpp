#pragma once
// The calibration request's fields (calibration_request_table.cpp): its validation, canonical
// form, OpenAPI schema (CalibrationRequest) and README listing are made from them;
// calibration/src/request_spec.cpp binds the canonical request to calibration/'s structs.

#include "graincal/contract/field_table.hpp"

namespace graincal::contract::detail {

/// Variants: the calibration's test, "biaxial" (plane strain) or "triaxial" (3D).
const SpecTable& calibrationRequestTable();

}  // namespace graincal::contract::detail
