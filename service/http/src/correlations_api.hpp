#pragma once
// /api/correlations: the micro-macro correlations that sweeps fitted (read only; a sweep puts
// them when its runs end), all or those of one sweep.

#include <cstdint>

#include "graincal/store/store.hpp"
#include "router.hpp"

namespace graincal::service {

class CorrelationsApi {
  public:
    explicit CorrelationsApi(db::Store& store);
    void addRoutes(Router& router);

  private:
    void show(httplib::Response& response, std::int64_t correlationId);
    void list(const httplib::Request& request, httplib::Response& response);

    db::Store& store_;
};

}  // namespace graincal::service
