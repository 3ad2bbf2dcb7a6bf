add_executable(calibration_tests
  calibration_candidates_test.cpp
  calibration_definitions_test.cpp
  calibration_dilatancy_test.cpp
  calibration_fidelity_test.cpp
  calibration_hard_lab_test.cpp
  calibration_oedometer_test.cpp
  calibration_request_test.cpp
  calibration_stress_exponent_test.cpp
  calibration_test.cpp
  calibration_uncertainty_test.cpp
  correlations_test.cpp
  design_test.cpp
  soil_report_test.cpp
)
# Boost.Math: the calibration tests check the t-tests' numbers against Student's t.
find_package(Boost REQUIRED)
# calibration/src: the model's own test (calibration_hard_lab_test.cpp) fits it directly.
target_include_directories(calibration_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/interpretation
                                                     ${PROJECT_SOURCE_DIR}/calibration/src)
target_link_libraries(calibration_tests PRIVATE graincal_calibration Boost::headers
                                                GTest::gtest_main)
gtest_discover_tests(calibration_tests TEST_PREFIX "calibration.")
