#pragma once
// The columns of the curves a lab run writes as CSV (lab/src/outputs.cpp), in order, with their
// units: declared once here, written from here, and published in the OpenAPI document as
// components.schemas.CurveColumns["x-columns"] = {"shear": [...], "oedometer": [...]}, which
// the page reads for its own CSV.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace graincal::contract::detail {

struct CurveColumn {
    std::string name;  ///< the key in the result (a shear stage's "curve", an oedometer stage)
    std::string unit;  ///< "" for a ratio or a count
    std::string doc;
    bool count = false;  ///< a whole number (the result writes it as an integer)
};

/// One column per entry of a shear stage's "curve", one row per record.
const std::vector<CurveColumn>& shearCurveColumns();

/// One column per field of an oedometer stage, one row per stage.
const std::vector<CurveColumn>& oedometerCurveColumns();

/// The CurveColumns component: {"description", "x-columns": {"shear": [names in order],
/// "oedometer": [names in order]}, "x-units": {"shear": {name: unit}, "oedometer": {...}}}.
nlohmann::json curveColumnsComponent();

}  // namespace graincal::contract::detail
