#include "access_control.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <array>
#include <cctype>

namespace graincal::service {
namespace {

// Walks the whole of what was given whatever it holds, so the time depends only on its length.
bool equalInConstantTime(std::string_view given, std::string_view expected) {
    unsigned char difference = given.size() == expected.size() ? 0 : 1;
    for (std::size_t index = 0; index < given.size(); ++index) {
        const char wanted = index < expected.size() ? expected[index] : '\0';
        difference |= static_cast<unsigned char>(given[index] ^ wanted);
    }
    return difference == 0;
}

}  // namespace

bool isLoopbackHost(std::string_view host) {
    if (host == "localhost" || host == "::1" || host == "[::1]") return true;
    std::array<unsigned char, 4> address{};
    const std::string text(host);
    return inet_pton(AF_INET, text.c_str(), address.data()) == 1 && address[0] == 127;
}

bool hostHeaderIsLoopback(std::string_view hostHeader) {
    std::string_view name = hostHeader;
    if (name.starts_with('[')) {
        name = name.substr(0, name.find(']') + 1);
    } else if (const std::size_t colon = name.rfind(':'); colon != std::string_view::npos) {
        name = name.substr(0, colon);
    }
    return isLoopbackHost(name);
}

bool changesState(std::string_view method) {
    return method != "GET" && method != "HEAD" && method != "OPTIONS";
}

bool carriesBearerToken(const httplib::Request& request, const std::string& token) {
    if (request.get_header_value_count("Authorization") != 1) return false;
    const std::string header = request.get_header_value("Authorization");
    const std::size_t space = header.find(' ');
    if (space == std::string::npos) return false;
    // The scheme's name is case-insensitive (RFC 7235); the token is compared exactly.
    std::string scheme = header.substr(0, space);
    std::ranges::transform(scheme, scheme.begin(), [](unsigned char c) { return std::tolower(c); });
    return scheme == "bearer" &&
           equalInConstantTime(std::string_view(header).substr(space + 1), token);
}

}  // namespace graincal::service
