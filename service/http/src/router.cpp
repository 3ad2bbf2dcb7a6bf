#include "router.hpp"

#include <algorithm>

#include "json_response.hpp"

namespace graincal::service {
namespace {

std::vector<std::string> splitPath(std::string_view path) {
    std::vector<std::string> segments;
    if (path.starts_with('/')) path.remove_prefix(1);
    while (true) {
        const std::size_t slash = path.find('/');
        segments.emplace_back(path.substr(0, slash));
        if (slash == std::string_view::npos) break;
        path.remove_prefix(slash + 1);
    }
    return segments;
}

bool isParameter(const std::string& segment) {
    return segment.size() > 2 && segment.front() == '{' && segment.back() == '}';
}

bool matches(const std::vector<std::string>& pattern, const std::vector<std::string>& path,
             PathParameters& parameters) {
    if (pattern.size() != path.size()) return false;
    parameters.clear();
    for (std::size_t index = 0; index < pattern.size(); ++index) {
        if (isParameter(pattern[index])) {
            if (path[index].empty()) return false;
            parameters.push_back(path[index]);
        } else if (pattern[index] != path[index]) {
            return false;
        }
    }
    return true;
}

}  // namespace

void Router::add(std::string method, std::string_view pattern, RouteHandler handler) {
    entries_.push_back({std::move(method), splitPath(pattern), std::move(handler)});
}

void Router::setFallback(FallbackHandler handler) {
    fallback_ = std::move(handler);
}

void Router::dispatch(const httplib::Request& request, httplib::Response& response) const {
    const bool underApi = request.path.starts_with(kApiPrefix) || request.path == "/api";
    if (!underApi && fallback_) {
        fallback_(request, response);
        return;
    }
    const std::string method = request.method == "HEAD" ? "GET" : request.method;
    const std::vector<std::string> path = splitPath(request.path);
    std::vector<std::string> allowed;
    PathParameters parameters;
    for (const Entry& entry : entries_) {
        if (!matches(entry.segments, path, parameters)) continue;
        if (entry.method == method) {
            entry.handler(request, response, parameters);
            return;
        }
        allowed.push_back(entry.method);
    }
    if (allowed.empty()) throw ApiError(404, "no such route: " + request.path);
    if (std::ranges::find(allowed, "GET") != allowed.end()) allowed.push_back("HEAD");
    std::string allow;
    for (const std::string& name : allowed)
        allow += (allow.empty() ? "" : ", ") + name;
    response.set_header("Allow", allow);
    throw ApiError(405, request.method + " is not allowed on " + request.path + "; use " + allow);
}

}  // namespace graincal::service
