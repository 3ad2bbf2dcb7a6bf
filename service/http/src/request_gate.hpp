#pragma once
// Every request passes here on its way to the router: on a loopback server the Host check
// against DNS rebinding, the bearer-token check for requests that change something, and the
// boundary that turns whatever a handler throws into a JSON answer
// (ApiError with its own status, anything else 500 with a message), so no input can take the
// server down.

#include <httplib.h>

#include <cstddef>
#include <optional>
#include <string>

#include "router.hpp"

namespace graincal::service {

class RequestGate {
  public:
    RequestGate(const Router& router, bool onLoopback, std::optional<std::string> token);

    void handle(const httplib::Request& request, httplib::Response& response) const noexcept;

  private:
    void admit(const httplib::Request& request, httplib::Response& response) const;

    const Router& router_;
    bool onLoopback_;
    std::optional<std::string> token_;
};

/// Refuses, before any of the body is read, a chunked body: the HTTP layer applies the size
/// limit only to bodies sent with a Content-Length and would read a chunked one without bound.
/// Returns whether it answered.
bool refuseUnboundedBody(const httplib::Request& request, httplib::Response& response);

/// The message for an answer the HTTP layer gives by itself, before any handler: 413 for a body
/// over the limit, 400 for a broken request line, and so on.
std::string transportErrorMessage(int status, std::size_t maxBodyBytes);

}  // namespace graincal::service
