#pragma once
// Results of the virtual tests as the public JSON contract: the curves, then what a soil
// laboratory reads from them (interpretation/'s fits), in the field's units (kPa, MPa, degrees).
// Every fitted quantity comes with its R²; a fit that did not work is null with its message.

#include "graincal/lab/oedometer.hpp"
#include "graincal/lab/packing.hpp"
#include "graincal/lab/shear_test.hpp"

#include <nlohmann/json.hpp>

namespace graincal::lab::detail {

nlohmann::json packingReport(const lab::Packing& packing, const std::string& source);
nlohmann::json oedometerReport(const lab::OedometerResult& result);
/// `planeStrain`: the biaxial test (E, ν converted from plane-strain slopes); else triaxial.
nlohmann::json shearReport(const lab::ShearTestResult& result, bool planeStrain);

}  // namespace graincal::lab::detail
