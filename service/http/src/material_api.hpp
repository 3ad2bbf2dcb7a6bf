#pragma once
// GET /api/calibrations/{id}/material?format=graincal|yade|liggghts: a finished calibration's
// material for the user's DEM code (graincal/server/material_export.hpp), as JSON:
// {"calibration_id", "format", "profile", "native_profile", "filename", "media_type", "text",
// "warnings"}. 400 names the format parameter when it is missing or unknown; 404 for no such
// calibration; 409 while it has no answer, or for a contact law the export does not cover.

#include "graincal/store/store.hpp"
#include "router.hpp"

namespace graincal::service {

class MaterialApi {
  public:
    explicit MaterialApi(db::Store& store);
    void addRoutes(Router& router);

  private:
    void show(const httplib::Request& request, httplib::Response& response,
              std::int64_t calibrationId);

    db::Store& store_;
};

}  // namespace graincal::service
