#pragma once
// Every answer of the API is JSON. A handler that refuses a request throws ApiError; the request
// gate turns it into {"error": message, "field": pointer} with its status, so handlers read as
// the happy path plus the checks.

#include <httplib.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <stdexcept>
#include <string>

#include "graincal/store/store.hpp"

namespace graincal::service {

class ApiError : public std::runtime_error {
  public:
    ApiError(int status, const std::string& message, std::optional<std::string> field = {})
        : std::runtime_error(message), status_(status), field_(std::move(field)) {}
    int status() const { return status_; }
    const std::optional<std::string>& field() const { return field_; }

  private:
    int status_;
    std::optional<std::string> field_;
};

void sendJson(httplib::Response& response, int status, const nlohmann::json& body);
void sendError(httplib::Response& response, int status, const std::string& message,
               const std::optional<std::string>& field = {});

/// 200 with one page of a listing: {"items": [toJson(record), ...], "total", "limit", "offset"}.
template <class Record, class ToJson>
void sendPage(httplib::Response& response, const db::Page<Record>& page, const db::Paging& paging,
              const ToJson& toJson) {
    nlohmann::json items = nlohmann::json::array();
    for (const Record& record : page.items)
        items.push_back(toJson(record));
    sendJson(response, 200,
             {{"items", std::move(items)},
              {"total", page.total},
              {"limit", paging.limit},
              {"offset", paging.offset}});
}

}  // namespace graincal::service
