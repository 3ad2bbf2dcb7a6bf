add_executable(lab_service_tests
  lab_definitions_test.cpp
  fingerprint_test.cpp
  lab_physics_test.cpp
  lab_spec_test.cpp
  result_fields_test.cpp
  profile_test.cpp
)
target_link_libraries(lab_service_tests PRIVATE graincal_service GTest::gtest_main)
# The result's writer (service/src/lab_report.hpp) is tested directly on synthetic curves, and the
# interpretation's fingerprint reads it too.
target_include_directories(lab_service_tests PRIVATE ${PROJECT_SOURCE_DIR}/service/src)
target_compile_definitions(lab_service_tests PRIVATE GRAINCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(lab_service_tests TEST_PREFIX "lab." DISCOVERY_TIMEOUT 60)
