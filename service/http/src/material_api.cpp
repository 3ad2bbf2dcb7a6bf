#include "material_api.hpp"

#include "graincal/export/material_export.hpp"
#include "graincal/lab/runner.hpp"
#include "json_response.hpp"
#include "request_parameters.hpp"

namespace graincal::service {

using nlohmann::json;

MaterialApi::MaterialApi(db::Store& store) : store_(store) {}

void MaterialApi::addRoutes(Router& router) {
    router.add("GET", "/api/calibrations/{id}/material",
               [this](const auto& request, auto& response, const PathParameters& parameters) {
                   show(request, response, parseId(parameters[0], "calibration"));
               });
}

void MaterialApi::show(const httplib::Request& request, httplib::Response& response,
                       std::int64_t calibrationId) {
    checkQueryParameters(request, {"format"});
    const std::optional<std::string> name = queryParameter(request, "format");
    const std::optional<MaterialFormat> format =
        name ? parseMaterialFormat(*name) : std::optional<MaterialFormat>();
    if (!format) {
        throw ApiError(400,
                       "format must be graincal, yade or liggghts" +
                           (name ? ", got '" + *name + "'" : std::string(", and is required")),
                       "format");
    }
    const std::optional<db::CalibrationRecord> calibration = store_.getCalibration(calibrationId);
    if (!calibration) throw ApiError(404, "no calibration " + std::to_string(calibrationId));
    if (!calibration->answerJson) {
        throw ApiError(409, "calibration " + std::to_string(calibrationId) + " is " +
                                std::string(db::statusName(calibration->status)) +
                                " and has no answer to export");
    }
    MaterialExport material;
    try {
        material = exportMaterial(calibrationId, json::parse(calibration->targetsJson),
                                  json::parse(*calibration->answerJson), *format);
    } catch (const MaterialExportError& error) {
        throw ApiError(409, error.what());
    } catch (const contract::SpecError& error) {
        throw ApiError(
            409, std::string("the calibration's stored request no longer reads: ") + error.what());
    }
    sendJson(response, 200,
             {{"calibration_id", calibrationId},
              {"format", formatName(*format)},
              {"profile", material.profile},
              {"native_profile", nativeProfile(*format)},
              {"filename", material.filename},
              {"media_type", material.mediaType},
              {"text", material.text},
              {"warnings", material.warnings}});
}

}  // namespace graincal::service
