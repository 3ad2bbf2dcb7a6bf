#include "request_body.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "json_response.hpp"

namespace graincal::service {
namespace {

bool isJsonMediaType(std::string contentType) {
    std::ranges::transform(contentType, contentType.begin(),
                           [](unsigned char c) { return std::tolower(c); });
    constexpr std::string_view json = "application/json";
    if (!contentType.starts_with(json)) return false;
    const std::string_view rest = std::string_view(contentType).substr(json.size());
    return rest.empty() || rest.front() == ';' || rest.front() == ' ';
}

// nlohmann's messages start with "[json.exception.parse_error.101] "; the client needs the rest.
std::string withoutExceptionTag(const char* message) {
    const std::string text = message;
    const std::size_t end = text.find("] ");
    return text.starts_with("[json.exception.") && end != std::string::npos ? text.substr(end + 2)
                                                                            : text;
}

}  // namespace

nlohmann::json parseJsonObjectBody(const httplib::Request& request) {
    if (!isJsonMediaType(request.get_header_value("Content-Type"))) {
        throw ApiError(415, "the body must be JSON, sent with Content-Type: application/json");
    }
    if (request.body.empty()) throw ApiError(400, "the request needs a JSON object as its body");
    const auto limitDepth = [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
        if (depth > kMaxJsonDepth) {
            throw ApiError(400, "the body nests objects and arrays deeper than " +
                                    std::to_string(kMaxJsonDepth) + " levels");
        }
        return true;
    };
    nlohmann::json body;
    try {
        body = nlohmann::json::parse(request.body, limitDepth);
    } catch (const nlohmann::json::parse_error& error) {
        throw ApiError(400, "the body is not valid JSON (byte " + std::to_string(error.byte) +
                                "): " + withoutExceptionTag(error.what()));
    } catch (const nlohmann::json::exception& error) {
        throw ApiError(400, "the body is not valid JSON: " + withoutExceptionTag(error.what()));
    }
    if (!body.is_object()) {
        throw ApiError(400, std::string("the body must be a JSON object, not ") + body.type_name(),
                       "");
    }
    return body;
}

}  // namespace graincal::service
