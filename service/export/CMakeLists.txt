# The calibrated material for other codes (graincal, Yade, LIGGGHTS), in their conventions.
add_library(graincal_export STATIC
  src/liggghts_material.cpp
  src/material_export.cpp
  src/yade_material.cpp
)
target_include_directories(graincal_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(graincal_export PUBLIC graincal_calibration graincal_lab
                                              nlohmann_json::nlohmann_json)
