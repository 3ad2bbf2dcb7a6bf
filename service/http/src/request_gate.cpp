#include "request_gate.hpp"

#include "access_control.hpp"
#include "graincal/jobs/log.hpp"
#include "graincal/store/store.hpp"
#include "json_response.hpp"

namespace graincal::server {

RequestGate::RequestGate(const Router& router, bool onLoopback, std::optional<std::string> token)
    : router_(router), onLoopback_(onLoopback), token_(std::move(token)) {}

void RequestGate::admit(const httplib::Request& request, httplib::Response& response) const {
    if (onLoopback_ && request.has_header("Host") &&
        !hostHeaderIsLoopback(request.get_header_value("Host"))) {
        throw ApiError(403,
                       "this server answers only requests addressed to a loopback name "
                       "such as localhost or 127.0.0.1");
    }
    if (token_ && changesState(request.method) && !carriesBearerToken(request, *token_)) {
        response.set_header("WWW-Authenticate", "Bearer realm=\"graincal\"");
        throw ApiError(401, "this server needs Authorization: Bearer <token> to change anything");
    }
    router_.dispatch(request, response);
}

void RequestGate::handle(const httplib::Request& request,
                         httplib::Response& response) const noexcept {
    try {
        try {
            admit(request, response);
        } catch (const ApiError& error) {
            sendError(response, error.status(), error.what(), error.field());
        } catch (const db::StoreError& error) {
            logLine(request.method + " " + request.path + ": " + error.what());
            sendError(response, 500, std::string("the database failed: ") + error.what());
        } catch (const std::exception& error) {
            logLine(request.method + " " + request.path + ": " + error.what());
            sendError(response, 500, std::string("internal error: ") + error.what());
        } catch (...) {
            logLine(request.method + " " + request.path + ": unknown exception");
            sendError(response, 500, "internal error");
        }
    } catch (...) {
        // Answering failed too (out of memory): an empty 500 is all that is left.
        response.status = 500;
    }
}

bool refuseUnboundedBody(const httplib::Request& request, httplib::Response& response) {
    if (!request.has_header("Transfer-Encoding")) return false;
    sendError(response, 411, "send the body with a Content-Length; chunked bodies are not taken");
    return true;
}

std::string transportErrorMessage(int status, std::size_t maxBodyBytes) {
    switch (status) {
        case 400:
            return "the request is not well-formed HTTP";
        case 413:
            return "the body is larger than the limit of " + std::to_string(maxBodyBytes) +
                   " bytes";
        case 414:
            return "the request line is too long";
        case 416:
            return "the requested range is not satisfiable";
        default:
            return "the request could not be served (HTTP " + std::to_string(status) + ")";
    }
}

}  // namespace graincal::server
