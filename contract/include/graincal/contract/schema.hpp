#pragma once
// The contracts as a client reads them, made from the same tables the server validates with
// (contract/src/*_table.cpp): JSON Schemas for the OpenAPI document and GET /api/schema, and the
// README's field listing. A test checks that contract/openapi.json and README.md hold
// exactly what these functions make; `graincal schema` writes them.

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace graincal::contract {

/// The lab spec as OpenAPI 3.1 components (JSON Schema 2020-12, keeping to the keywords draft-07
/// shares): "LabSpec" is one of "LabSpec.<variant>", one object schema per test and mode with
/// every property, its default and its bounds; unknown properties are refused.
nlohmann::json labSpecComponents();

/// GET /api/schema: {"lab_spec": {"json_schema": a self-contained JSON Schema, "fields": the
/// table's rows (pointer, type, unit, defaults and ranges per test and mode, doc)}}.
nlohmann::json specSchemaDocument();

/// The README's listing of the lab spec's fields: a Markdown table, one row per field.
std::string labSpecMarkdown();

/// The whole OpenAPI document: the hand-kept parts (contract/openapi_source.json: paths,
/// responses, the result schemas) with every table's components added to components.schemas
/// (LabSpec, CalibrationRequest, SweepRequest with SweepRequest.design, CurveColumns).
/// contract/openapi.json is this, written by `graincal schema --openapi`; a test holds them equal.
nlohmann::ordered_json openApiFromTables();

/// The README's generated listings: the marker name ("lab-spec-fields", between
/// "<!-- NAME:begin -->" and "<!-- NAME:end -->") and the Markdown it holds.
std::vector<std::pair<std::string, std::string>> readmeListings();

}  // namespace graincal::contract
