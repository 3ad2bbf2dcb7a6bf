#include "correlations_api.hpp"

#include "json_response.hpp"
#include "request_parameters.hpp"
#include "study_json.hpp"

namespace graincal::service {

CorrelationsApi::CorrelationsApi(db::Store& store) : store_(store) {}

void CorrelationsApi::addRoutes(Router& router) {
    router.add("GET", "/api/correlations", this, &CorrelationsApi::list);
    router.add("GET", "/api/correlations/{id}", "correlation", this, &CorrelationsApi::show);
}

void CorrelationsApi::show(httplib::Response& response, std::int64_t correlationId) {
    const std::optional<db::CorrelationRecord> correlation = store_.getCorrelation(correlationId);
    if (!correlation) throw ApiError(404, "no correlation " + std::to_string(correlationId));
    sendJson(response, 200, correlationToJson(*correlation));
}

void CorrelationsApi::list(const httplib::Request& request, httplib::Response& response) {
    checkQueryParameters(request, {"sweep_id"});
    const std::optional<std::int64_t> sweepId = idParameter(request, "sweep_id");
    // A filter naming no sweep is a mistake, not a sweep without correlations.
    if (sweepId && !store_.getSweep(*sweepId)) {
        throw ApiError(404, "no sweep " + std::to_string(*sweepId));
    }
    nlohmann::json items = nlohmann::json::array();
    for (const db::CorrelationRecord& correlation : store_.listCorrelations(sweepId))
        items.push_back(correlationToJson(correlation));
    sendJson(response, 200, {{"items", std::move(items)}});
}

}  // namespace graincal::service
