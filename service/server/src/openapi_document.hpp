#pragma once
// The OpenAPI 3 description of the HTTP API (service/server/openapi.json), compiled in and
// served at GET /api/openapi.json.

#include <string_view>

namespace graincal::server {

std::string_view openApiDocument();

}  // namespace graincal::server
