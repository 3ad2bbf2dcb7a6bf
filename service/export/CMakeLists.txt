# The calibrated material for other codes (graincal, Yade, LIGGGHTS), in their conventions.
graincal_stage_library(graincal_export
  SOURCES
  src/liggghts_material.cpp
  src/material_export.cpp
  src/yade_material.cpp
  PUBLIC graincal_calibration graincal_lab nlohmann_json::nlohmann_json
)
