#pragma once
// The OpenAPI 3 description of the HTTP API (contract/openapi.json, generated from the tables by
// `graincal schema --openapi`), compiled in and served at GET /api/openapi.json.

#include <string_view>

namespace graincal::contract {

std::string_view openApiDocument();

/// The hand-kept parts of it (contract/openapi_source.json) that the tables' schemas are added
/// to (graincal::contract::openApiFromTables).
std::string_view openApiSource();

}  // namespace graincal::contract
