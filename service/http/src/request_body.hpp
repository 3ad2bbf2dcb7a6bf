#pragma once
// A request body is checked before any of it reaches the laboratory: its media type (which also
// makes a cross-site page's form post fail the browser's preflight), its nesting depth, its JSON
// syntax (naming where it breaks) and that it is an object. The size limit is enforced while
// reading, before this is called.

#include <httplib.h>

#include <nlohmann/json.hpp>

namespace graincal::service {

/// Objects and arrays nested deeper than this are refused: nothing the API takes needs more,
/// and unbounded depth would let a small body exhaust the stack of code that recurses.
inline constexpr int kMaxJsonDepth = 32;

/// Throws ApiError: 415 for another media type, 400 for an empty body, bad JSON, too deep
/// nesting or a value that is not an object.
nlohmann::json parseJsonObjectBody(const httplib::Request& request);

}  // namespace graincal::service
