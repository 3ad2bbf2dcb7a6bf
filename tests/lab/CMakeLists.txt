# The virtual laboratory through its JSON contract: small DEM packings and tests, the lab spec's
# table, the report written from fixed curves (graincal/lab/report.hpp), and the fingerprints that
# pin the engine's and the interpretation's output.
add_executable(lab_tests
  determinism_test.cpp
  fingerprint_test.cpp
  lab_definitions_test.cpp
  lab_physics_test.cpp
  lab_spec_test.cpp
  packing_test.cpp
  profile_test.cpp
  result_fields_test.cpp
  result_table_test.cpp
  yade_servo_test.cpp
)
# The definitions and result-field tests also read reports back as the calibration does.
target_link_libraries(lab_tests PRIVATE graincal_lab graincal_calibration GTest::gtest_main)
target_compile_definitions(lab_tests PRIVATE GRAINCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(lab_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # source_file.hpp
gtest_discover_tests(lab_tests TEST_PREFIX "lab." DISCOVERY_TIMEOUT 60)
