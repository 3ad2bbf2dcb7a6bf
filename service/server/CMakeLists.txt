# The HTTP service: the JSON API, the job queue that runs the laboratory, and the web page's
# static files. Debian ships cpp-httplib as a compiled library whose pkg-config file carries the
# feature macros the library was built with; they must match or the classes differ in layout.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

# The OpenAPI document is compiled in, so a binary always serves the description it was built
# with; editing the file re-runs the configuration.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json GRAINCAL_OPENAPI_DOCUMENT)
configure_file(src/openapi_document.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp
               @ONLY)

add_library(graincal_server STATIC
  src/access_control.cpp
  src/calibration_candidates_json.cpp
  src/calibrations_api.cpp
  src/cluster.cpp
  src/correlations_api.cpp
  src/json_response.cpp
  src/laboratory.cpp
  src/liggghts_material.cpp
  src/material_api.cpp
  src/material_export.cpp
  src/request_parameters.cpp
  src/request_body.cpp
  src/request_gate.cpp
  src/dem_laboratory.cpp
  src/router.cpp
  src/run_admission.cpp
  src/run_broker.cpp
  src/run_execution.cpp
  src/run_json.cpp
  src/runs_api.cpp
  src/serve_command.cpp
  src/server.cpp
  src/server_log.cpp
  src/static_files.cpp
  src/studies.cpp
  src/study_json.cpp
  src/study_queue.cpp
  src/sweep_measurements_api.cpp
  src/sweeps_api.cpp
  src/system_api.cpp
  src/worker_pool.cpp
  src/yade_material.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp
)
target_include_directories(graincal_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(graincal_server
  PUBLIC graincal_service graincal_db nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::CPP_HTTPLIB CLI11::CLI11)
if(GRAINCAL_MPI)
  target_sources(graincal_server PRIVATE src/mpi_session.cpp src/rank_coordinator.cpp
                                         src/rank_worker.cpp)
  target_compile_definitions(graincal_server PRIVATE GRAINCAL_MPI=1)
  target_link_libraries(graincal_server PRIVATE MPI::MPI_CXX)
endif()
