# The graincal command, the laboratory's JSON contract, and the HTTP service (server/).
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(graincal_service STATIC
  src/lab_report.cpp
  src/lab_runner.cpp
  src/calibration_spec.cpp
  src/lab_spec.cpp
  src/lab_spec_table.cpp
  src/measurements.cpp
  src/outputs.cpp
  src/packing_source.cpp
  src/result_fields.cpp
  src/spec_fields.cpp
  src/spec_schema.cpp
  src/spec_table.cpp
  src/stored_packings.cpp
  src/sweep_spec.cpp
)
target_include_directories(graincal_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(graincal_service PUBLIC graincal_engine graincal_optimizer graincal_db
                                              nlohmann_json::nlohmann_json Threads::Threads)

add_subdirectory(server)

# sweep and calibrate, apart so that tests can run them with a laboratory of their own.
add_library(graincal_study_commands STATIC
  src/commands/json_file.cpp
  src/commands/study_commands.cpp
)
target_include_directories(graincal_study_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/commands)
target_link_libraries(graincal_study_commands PUBLIC graincal_server CLI11::CLI11)

add_executable(graincal
  src/main.cpp
  src/commands/bench_command.cpp
  src/commands/quasi_static_bench.cpp
  src/commands/recovery_bench.cpp
  src/commands/scatter_bench.cpp
  src/commands/run_command.cpp
  src/commands/scheduling_bench.cpp
  src/commands/schema_command.cpp
)
target_include_directories(graincal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(graincal PRIVATE graincal_study_commands graincal_service graincal_server
                                       CLI11::CLI11)
