#include "static_files.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string_view>
#include <utility>

#include "graincal/http/server.hpp"
#include "json_response.hpp"

namespace graincal::service {
namespace {

constexpr std::array<std::pair<std::string_view, std::string_view>, 16> kContentTypes{{
    {".html", "text/html; charset=utf-8"},
    {".js", "text/javascript; charset=utf-8"},
    {".mjs", "text/javascript; charset=utf-8"},
    {".css", "text/css; charset=utf-8"},
    {".json", "application/json"},
    {".map", "application/json"},
    {".svg", "image/svg+xml"},
    {".png", "image/png"},
    {".jpg", "image/jpeg"},
    {".jpeg", "image/jpeg"},
    {".gif", "image/gif"},
    {".ico", "image/x-icon"},
    {".woff", "font/woff"},
    {".woff2", "font/woff2"},
    {".wasm", "application/wasm"},
    {".txt", "text/plain; charset=utf-8"},
}};

std::string_view contentTypeOf(const std::filesystem::path& file) {
    const std::string extension = file.extension().string();
    for (const auto& [known, type] : kContentTypes) {
        if (extension == known) return type;
    }
    return "application/octet-stream";
}

bool liesUnder(const std::filesystem::path& root, const std::filesystem::path& candidate) {
    const auto [rootEnd, candidateEnd] = std::ranges::mismatch(root, candidate);
    return rootEnd == root.end();
}

// The file a request path names relative to the root, or 400 when it tries to leave it and
// nullopt when it names a hidden file.
std::optional<std::filesystem::path> relativeFile(std::string_view path) {
    if (path.find('\0') != std::string_view::npos || path.find('\\') != std::string_view::npos) {
        throw ApiError(400, "the path holds characters no file of the page has");
    }
    std::filesystem::path relative;
    while (!path.empty()) {
        const std::size_t slash = path.find('/');
        const std::string_view segment = path.substr(0, slash);
        path = slash == std::string_view::npos ? std::string_view() : path.substr(slash + 1);
        if (segment.empty() || segment == ".") continue;
        if (segment == "..") throw ApiError(400, "the path leaves the web root");
        if (segment.front() == '.') return std::nullopt;
        relative /= std::string(segment);
    }
    return relative;
}

}  // namespace

StaticFiles::StaticFiles(const std::optional<std::filesystem::path>& root) {
    if (!root) return;
    std::error_code error;
    const std::filesystem::path resolved = std::filesystem::canonical(*root, error);
    if (error || !std::filesystem::is_directory(resolved)) {
        throw ServerError("the web root " + root->string() + " is not a directory");
    }
    root_ = resolved;
}

void StaticFiles::serve(const httplib::Request& request, httplib::Response& response) const {
    if (request.method != "GET" && request.method != "HEAD") {
        response.set_header("Allow", "GET, HEAD");
        throw ApiError(405, request.method + " is not allowed on the page's files; use GET");
    }
    if (!root_) {
        throw ApiError(404, "no web page is served here: start graincal serve with --web DIR");
    }
    const std::optional<std::filesystem::path> relative = relativeFile(request.path);
    const auto notFound = [&] { return ApiError(404, "no file " + request.path); };
    if (!relative) throw notFound();

    std::error_code error;
    std::filesystem::path file = std::filesystem::canonical(*root_ / *relative, error);
    if (!error && std::filesystem::is_directory(file, error)) {
        file = std::filesystem::canonical(file / "index.html", error);
    }
    if (error || !liesUnder(*root_, file) || !std::filesystem::is_regular_file(file, error)) {
        throw notFound();
    }
    std::ifstream stream(file, std::ios::binary);
    std::ostringstream content;
    content << stream.rdbuf();
    if (!stream) throw notFound();
    response.set_content(content.str(), std::string(contentTypeOf(file)));
    response.set_header("X-Content-Type-Options", "nosniff");
}

}  // namespace graincal::service
