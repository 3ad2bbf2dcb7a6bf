#pragma once
// GET /api/sweeps/{id}/measurements: what each run of a sweep measured, as the correlations read
// it (service/measurements.hpp), so that a fitted law can be drawn over its data points:
// {"sweep_id", "items": [{"run_id", "status", "friction_deg", "E_MPa", "poisson",
// "rolling_resistance", "seed", "confining_kPa", "ok", "reason", "peak_friction_deg",
// "residual_friction_deg", "E_initial_MPa", "E50_MPa", "poisson_ratio", "porosity"}]} in the
// sweep's run order; values a run did not give are null.

#include "graincal/store/store.hpp"
#include "router.hpp"

namespace graincal::service {

class SweepMeasurementsApi {
  public:
    explicit SweepMeasurementsApi(db::Store& store);
    void addRoutes(Router& router);

  private:
    void show(httplib::Response& response, std::int64_t sweepId);

    db::Store& store_;
};

}  // namespace graincal::service
