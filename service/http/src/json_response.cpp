#include "json_response.hpp"

namespace graincal::service {

void sendJson(httplib::Response& response, int status, const nlohmann::json& body) {
    response.status = status;
    // Replacing invalid UTF-8 keeps a hostile byte echoed in a message from turning the answer
    // into an exception.
    response.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace),
                         "application/json");
    response.set_header("Cache-Control", "no-store");
}

void sendError(httplib::Response& response, int status, const std::string& message,
               const std::optional<std::string>& field) {
    nlohmann::json body = {{"error", message}};
    if (field) body["field"] = *field;
    sendJson(response, status, body);
}

}  // namespace graincal::service
