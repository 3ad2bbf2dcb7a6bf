#pragma once
// The parts of a request other than its body: ids in the path and the query string. Query
// strings are checked strictly (an unknown or repeated parameter is refused) so that a typo in a
// filter is an error instead of a silently unfiltered answer.

#include <httplib.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "graincal/store/store.hpp"

namespace graincal::service {

inline constexpr std::int64_t kDefaultPageSize = 50;
inline constexpr std::int64_t kMaxPageSize = 500;

/// A positive decimal id from a path segment; anything else names no resource: 404 naming what.
std::int64_t parseId(const std::string& segment, std::string_view what);

/// Throws ApiError 400 for a parameter outside `known` or given more than once.
void checkQueryParameters(const httplib::Request& request,
                          std::initializer_list<std::string_view> known);

std::optional<std::string> queryParameter(const httplib::Request& request, const std::string& name);

/// An id given as a filter (?sweep_id=3): absent, or a positive decimal (400 otherwise).
std::optional<std::int64_t> idParameter(const httplib::Request& request, const std::string& name);

/// ?status=: absent, or one of the five job statuses (400 otherwise).
std::optional<db::JobStatus> statusParameter(const httplib::Request& request);

/// limit (0 to kMaxPageSize, default kDefaultPageSize) and offset (0 or more, default 0).
db::Paging pagingParameters(const httplib::Request& request);

}  // namespace graincal::service
