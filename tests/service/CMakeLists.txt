# The HTTP service's tests: real servers on loopback ports and real SQLite files in temporary
# directories, with a small deterministic laboratory in place of the DEM one, for sweeps and
# calibrations a synthetic one that answers real lab specs from a closed-form model, and for soil
# reports one whose every test follows Hardening Soil exactly.
find_package(SQLite3 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(server_test_backends STATIC hardening_soil_run_backend.cpp model_run_backend.cpp
                                        scripted_run_backend.cpp)
target_link_libraries(server_test_backends PUBLIC graincal_http)

# serve, sweep and calibrate with the test laboratories, for the tests that kill and restart a
# process or run it under mpirun.
add_executable(server_test_main server_test_main.cpp)
target_link_libraries(server_test_main PRIVATE server_test_backends graincal_study_commands
                                               CLI11::CLI11)

# The loopback server, its raw HTTP client and the load generator, without GoogleTest: the load
# test and the latency benchmark (bench/server_bench.cpp) measure the same server the same way.
add_library(server_loopback STATIC load_generator.cpp loopback_server.cpp)
target_include_directories(server_loopback PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(server_loopback PUBLIC server_test_backends)

add_library(server_test_support STATIC
  server_test_support.cpp
  study_test_support.cpp
)
target_link_libraries(server_test_support PUBLIC server_loopback GTest::gtest
                                          PRIVATE SQLite::SQLite3)

add_executable(server_tests
  access_test.cpp
  calibration_progress_test.cpp
  calibrations_api_test.cpp
  dem_measurements_test.cpp
  hostile_requests_test.cpp
  job_queue_test.cpp
  load_test.cpp
  material_api_test.cpp
  material_export_test.cpp
  process_test.cpp
  runs_api_test.cpp
  contract_tables_test.cpp
  schema_api_test.cpp
  soil_reports_api_test.cpp
  static_files_test.cpp
  store_faults_api_test.cpp
  sweep_measurements_test.cpp
  sweeps_api_test.cpp
)
target_link_libraries(server_tests PRIVATE server_test_support faulty_disk GTest::gtest_main)
target_compile_definitions(server_tests
  PRIVATE GRAINCAL_SERVER_TEST_MAIN="$<TARGET_FILE:server_test_main>"
          GRAINCAL_HOLD_WRITE_LOCK="$<TARGET_FILE:hold_write_lock>"
          GRAINCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(server_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # source_file.hpp
add_dependencies(server_tests server_test_main hold_write_lock)
gtest_discover_tests(server_tests TEST_PREFIX "server.")

# The commands under mpirun -np 3 --oversubscribe (CI runs as root, hence
# --allow-run-as-root); only where graincal is built with MPI.
if(GRAINCAL_MPI)
  add_executable(cluster_tests cluster_test.cpp)
  target_link_libraries(cluster_tests PRIVATE server_test_support GTest::gtest_main)
  target_compile_definitions(cluster_tests PRIVATE
    GRAINCAL_SERVER_TEST_MAIN="$<TARGET_FILE:server_test_main>"
    GRAINCAL_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(cluster_tests server_test_main)
  gtest_discover_tests(cluster_tests TEST_PREFIX "cluster.")
endif()
