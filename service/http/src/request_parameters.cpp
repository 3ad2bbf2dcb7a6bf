#include "request_parameters.hpp"

#include <algorithm>
#include <charconv>
#include <limits>

#include "json_response.hpp"

namespace graincal::service {
namespace {

std::optional<std::int64_t> parseDecimal(std::string_view text) {
    if (text.empty() || !std::ranges::all_of(text, [](char c) { return c >= '0' && c <= '9'; })) {
        return std::nullopt;
    }
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

std::int64_t integerParameter(const httplib::Request& request, const std::string& name,
                              std::int64_t fallback, std::int64_t maximum) {
    const std::optional<std::string> text = queryParameter(request, name);
    if (!text) return fallback;
    const std::optional<std::int64_t> value = parseDecimal(*text);
    if (!value || *value > maximum) {
        throw ApiError(400, name + " must be an integer from 0 to " + std::to_string(maximum) +
                                ", got '" + *text + "'");
    }
    return *value;
}

}  // namespace

std::int64_t parseId(const std::string& segment, std::string_view what) {
    const std::optional<std::int64_t> id = parseDecimal(segment);
    if (!id || *id <= 0) throw ApiError(404, "no " + std::string(what) + " " + segment);
    return *id;
}

void checkQueryParameters(const httplib::Request& request,
                          std::initializer_list<std::string_view> known) {
    for (const auto& [name, value] : request.params) {
        if (std::ranges::find(known, name) == known.end()) {
            std::string allowed;
            for (std::string_view each : known)
                allowed += (allowed.empty() ? "" : ", ") + std::string(each);
            throw ApiError(400, "unknown query parameter '" + name + "'; known: " + allowed);
        }
        if (request.get_param_value_count(name) > 1) {
            throw ApiError(400, "query parameter '" + name + "' is given more than once");
        }
    }
}

std::optional<std::string> queryParameter(const httplib::Request& request,
                                          const std::string& name) {
    if (!request.has_param(name)) return std::nullopt;
    return request.get_param_value(name);
}

std::optional<std::int64_t> idParameter(const httplib::Request& request, const std::string& name) {
    const std::optional<std::string> text = queryParameter(request, name);
    if (!text) return std::nullopt;
    const std::optional<std::int64_t> id = parseDecimal(*text);
    if (!id || *id <= 0) {
        throw ApiError(400, name + " must be a positive integer, got '" + *text + "'");
    }
    return id;
}

std::optional<db::JobStatus> statusParameter(const httplib::Request& request) {
    const std::optional<std::string> status = queryParameter(request, "status");
    if (!status) return std::nullopt;
    const std::optional<db::JobStatus> parsed = db::parseJobStatus(*status);
    if (!parsed) {
        throw ApiError(
            400, "status must be queued, running, ok, failed or cancelled, got '" + *status + "'");
    }
    return parsed;
}

db::Paging pagingParameters(const httplib::Request& request) {
    return {
        .limit = integerParameter(request, "limit", kDefaultPageSize, kMaxPageSize),
        .offset = integerParameter(request, "offset", 0, std::numeric_limits<std::int64_t>::max()),
    };
}

}  // namespace graincal::service
