#pragma once
// Who may change what. On loopback the machine's own users are trusted; anywhere else a bearer
// token is required, and with a token every request that changes something must carry it.
// Reads stay open so a monitor or the page can look without it.

#include <httplib.h>

#include <string>
#include <string_view>

namespace graincal::service {

/// "localhost", 127.0.0.0/8 and ::1.
bool isLoopbackHost(std::string_view host);

/// Whether a Host header names this machine by a loopback name ("localhost:8080",
/// "127.0.0.1", "[::1]:8080"). A server on loopback refuses other names: a web page whose domain
/// was re-pointed at 127.0.0.1 (DNS rebinding) sends its own name, and must not reach the API.
bool hostHeaderIsLoopback(std::string_view hostHeader);

/// Anything but GET, HEAD and OPTIONS.
bool changesState(std::string_view method);

/// Whether the request carries `Authorization: Bearer <token>`. The comparison takes the same
/// time wherever the first difference is, so timing does not reveal the token.
bool carriesBearerToken(const httplib::Request& request, const std::string& token);

}  // namespace graincal::service
