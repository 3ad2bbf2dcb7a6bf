#pragma once
// The OpenAPI 3 description of the HTTP API (contract/openapi.json, generated from the tables by
// `graincal schema --openapi`), compiled in and served at GET /api/openapi.json.

#include <string_view>

namespace graincal::server {

std::string_view openApiDocument();

}  // namespace graincal::server
