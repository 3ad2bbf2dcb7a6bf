# The virtual laboratory: gradings, packings, samples, the oedometer and the biaxial/triaxial
# tests on the engine; a lab spec (contract) read into them and run, packings kept in the store,
# the curves interpreted into the lab report, and the outputs (CSV, VTK).
graincal_stage_library(graincal_lab
  SOURCES
  src/conditions.cpp
  src/grading.cpp
  src/lab_spec.cpp
  src/oedometer.cpp
  src/outputs.cpp
  src/packability.cpp
  src/packing.cpp
  src/packing_source.cpp
  src/packing_text.cpp
  src/report.cpp
  src/runner.cpp
  src/sample.cpp
  src/shear_test.cpp
  src/shear_test_setup.cpp
  src/stored_packings.cpp
  src/unload_reload_loop.cpp
  PUBLIC graincal_engine graincal_contract graincal_interpretation graincal_store nlohmann_json::nlohmann_json Threads::Threads
)
