# The HTTP service: router, the JSON API over the store and the jobs, the page's static files,
# and graincal serve. Debian ships cpp-httplib as a compiled library whose pkg-config file carries
# the feature macros the library was built with; they must match or the classes differ in layout.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(CLI11 REQUIRED)

graincal_stage_library(graincal_http
  SOURCES
  src/access_control.cpp
  src/calibrations_api.cpp
  src/correlations_api.cpp
  src/json_response.cpp
  src/material_api.cpp
  src/request_body.cpp
  src/request_gate.cpp
  src/request_parameters.cpp
  src/router.cpp
  src/run_admission.cpp
  src/run_json.cpp
  src/runs_api.cpp
  src/serve_command.cpp
  src/server.cpp
  src/static_files.cpp
  src/study_json.cpp
  src/sweep_measurements_api.cpp
  src/soil_reports_api.cpp
  src/sweeps_api.cpp
  src/system_api.cpp
  PUBLIC graincal_jobs graincal_export graincal_contract graincal_store nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::CPP_HTTPLIB CLI11::CLI11
)
