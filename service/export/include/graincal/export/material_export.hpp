#pragma once
// Folder map — service/export/, the calibrated material written for other DEM codes. It may
// include calibration/, lab/ and below; service/http/ serves it.
//
// A calibrated material, written for the DEM code the user runs: a graincal lab spec (the
// calibration's test at its reference stress with the particle parameters found), a Yade
// script fragment (FrictMat for the grains and the walls, Hertz–Mindlin engine lines with the
// damping ratios that give graincal's restitution) or a LIGGGHTS block (fix property/global for
// atom type 1, the grains, and 2, the walls, and the pair style).
//
// Contact-law profiles. DEM codes differ in the tangential law, the wall contacts and the
// damping (engine/include/graincal/engine/contact_laws/profiles.hpp), so a calibration holds for
// the profile it was made under: its request's numerics.profile ("graincal" for a request stored
// before profiles existed). Each format is native to one profile; exporting to a code of another
// profile keeps the parameters and says, in a warning and in the text, that the code's response
// will differ and how to calibrate for it.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace graincal::service {

enum class MaterialFormat { graincal, yade, liggghts };

/// "graincal", "yade", "liggghts"; nothing for another name.
std::optional<MaterialFormat> parseMaterialFormat(std::string_view name);
std::string_view formatName(MaterialFormat format);
/// The contact-law profile of the code a format is for.
std::string_view nativeProfile(MaterialFormat format);
/// The profile a calibration request was made under.
std::string calibrationProfile(const nlohmann::json& request);

struct MaterialExport {
    std::string text;       ///< what to paste into the code (or save as `filename`)
    std::string mediaType;  ///< of the text: application/json, text/x-python, text/plain
    std::string filename;
    std::string profile;  ///< the calibration's
    /// Where the material does not carry over as it is (another profile, a graincal option the
    /// code lacks, an unsettled answer). Also written into the text as comments where the
    /// format allows.
    std::vector<std::string> warnings;
};

/// Thrown when a calibration has nothing to export or uses a law the export does not cover.
class MaterialExportError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// `request`: the calibration's canonical request; `answer`: its answer (needs "parameters").
MaterialExport exportMaterial(std::int64_t calibrationId, const nlohmann::json& request,
                              const nlohmann::json& answer, MaterialFormat format);

}  // namespace graincal::service
