# The graincal command: run, serve, sweep, calibrate, schema, store and bench.
find_package(CLI11 REQUIRED)

# sweep and calibrate, apart so that tests can run them with a laboratory of their own.
add_library(graincal_study_commands STATIC
  src/command_files.cpp
  src/study_commands.cpp
)
target_include_directories(graincal_study_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(graincal_study_commands PUBLIC graincal_jobs CLI11::CLI11)

add_executable(graincal
  src/bench_command.cpp
  src/main.cpp
  src/run_command.cpp
  src/schema_command.cpp
  src/store_command.cpp
)
target_link_libraries(graincal PRIVATE graincal_study_commands graincal_bench graincal_http
                                       CLI11::CLI11)
