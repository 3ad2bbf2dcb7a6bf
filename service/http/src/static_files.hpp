#pragma once
// The web page's files, served from one root directory. A request names a file only if every
// step stays inside the root: ".." segments are refused outright, hidden names (".env", ".git")
// are not served, and the path is resolved through symlinks and must still lie under the
// resolved root and be a regular file, so a link pointing outside cannot leak what it points
// to. Percent-encodings (%2e%2e) are decoded by the HTTP layer before these checks.

#include <httplib.h>

#include <filesystem>
#include <optional>

namespace graincal::service {

class StaticFiles {
  public:
    /// Throws ServerError when root is given but is not a directory. Without a root every file
    /// request gets 404 saying how to serve the page.
    explicit StaticFiles(const std::optional<std::filesystem::path>& root);

    void serve(const httplib::Request& request, httplib::Response& response) const;

  private:
    std::optional<std::filesystem::path> root_;  // canonical
};

}  // namespace graincal::service
