#include "request_gate.hpp"

#include "access_control.hpp"
#include "graincal/jobs/log.hpp"
#include "graincal/store/store.hpp"
#include "json_response.hpp"

namespace graincal::service {
namespace {

// A write the database refused for a reason of its own (its disk, its lock) is neither the
// request's fault nor a bug: 507 when the disk is full, 503 with Retry-After while another
// connection holds the lock or the file refuses writes, each with a reason_code beside the
// sentence so a client can decide without reading it.
void answerStoreRefusal(const db::StoreError& error, httplib::Response& response) {
    const db::StoreCondition condition = db::conditionOf(error.sqliteCode());
    int status = 500;
    std::string what = "the database failed";
    std::optional<int> retryAfterSeconds;
    switch (condition) {
        case db::StoreCondition::full:
            status = 507;
            what =
                "the database's disk is full; finished runs are kept and recorded once there "
                "is room, new work is refused until then";
            break;
        case db::StoreCondition::busy:
            status = 503;
            what = "another connection holds the database's write lock; submit again shortly";
            retryAfterSeconds = 5;
            break;
        case db::StoreCondition::readOnly:
            status = 503;
            what = "the database refuses writes (a read-only file or folder)";
            retryAfterSeconds = 60;
            break;
        case db::StoreCondition::ioError:
            status = 503;
            what = "the database's disk failed a read or write";
            retryAfterSeconds = 10;
            break;
        case db::StoreCondition::corrupt:
            what = "the database is damaged; see `graincal store check`";
            break;
        case db::StoreCondition::ok:
            break;
    }
    nlohmann::json body = {{"error", what + ": " + error.what()}};
    if (condition != db::StoreCondition::ok) {
        body["reason_code"] = "database_" + std::string(db::conditionName(condition));
        body["sqlite_code"] = error.sqliteCode();
    }
    if (retryAfterSeconds) response.set_header("Retry-After", std::to_string(*retryAfterSeconds));
    sendJson(response, status, body);
}

}  // namespace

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
            answerStoreRefusal(error, response);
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

}  // namespace graincal::service
