#pragma once
// Routes a request by method and path to the handler of one resource. Each resource (runs,
// system; later sweeps, correlations, calibrations) registers its routes from its own file, and
// the answers shared by every route are given here once: 404 for a path no route knows, 405
// with an Allow header for a known path asked with another method. Paths outside /api/ go to
// the fallback, which serves the web page.

#include <httplib.h>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "request_parameters.hpp"

namespace graincal::service {

/// The values of a pattern's {name} segments, in order.
using PathParameters = std::vector<std::string>;
using RouteHandler =
    std::function<void(const httplib::Request& request, httplib::Response& response,
                       const PathParameters& parameters)>;
using FallbackHandler =
    std::function<void(const httplib::Request& request, httplib::Response& response)>;

class Router {
  public:
    /// pattern: "/api/runs/{id}"; a {name} segment matches any one non-empty segment. GET
    /// routes answer HEAD too.
    void add(std::string method, std::string_view pattern, RouteHandler handler);
    /// A route answered from the request alone (a collection's POST or listing).
    template <class Api>
    void add(std::string method, std::string_view pattern, Api* api,
             void (Api::*handler)(const httplib::Request&, httplib::Response&)) {
        add(std::move(method), pattern,
            [api, handler](const httplib::Request& request, httplib::Response& response,
                           const PathParameters&) { (api->*handler)(request, response); });
    }
    /// A route on one resource: the pattern's one {id} segment, read by parseId as the id of
    /// a `what` ("run", "sweep").
    template <class Api>
    void add(std::string method, std::string_view pattern, std::string what, Api* api,
             void (Api::*handler)(httplib::Response&, std::int64_t)) {
        add(std::move(method), pattern,
            [what = std::move(what), api, handler](const httplib::Request&,
                                                   httplib::Response& response,
                                                   const PathParameters& parameters) {
                (api->*handler)(response, parseId(parameters[0], what));
            });
    }
    void setFallback(FallbackHandler handler);

    void dispatch(const httplib::Request& request, httplib::Response& response) const;

  private:
    struct Entry {
        std::string method;
        std::vector<std::string> segments;
        RouteHandler handler;
    };
    std::vector<Entry> entries_;
    FallbackHandler fallback_;
};

/// The API's prefix: paths under it are routes, all others the web page's files.
inline constexpr std::string_view kApiPrefix = "/api/";

}  // namespace graincal::service
