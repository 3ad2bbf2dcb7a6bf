add_executable(optimizer_tests
  calibration_candidates_test.cpp
  calibration_definitions_test.cpp
  calibration_request_test.cpp
  calibration_test.cpp
  calibration_uncertainty_test.cpp
  compression_indices_test.cpp
  correlations_test.cpp
  definitions_test.cpp
  design_test.cpp
  deviator_fit_test.cpp
  dilatancy_test.cpp
  initial_slope_test.cpp
  input_validation_test.cpp
  janbu_test.cpp
  mohr_coulomb_test.cpp
  oedometer_test.cpp
  pacheco_silva_test.cpp
  plane_strain_elasticity_test.cpp
  soft_grains_test.cpp
  volumetric_fit_test.cpp
)
# Boost.Math: the calibration tests check the t-tests' numbers against Student's t.
find_package(Boost REQUIRED)
target_link_libraries(optimizer_tests PRIVATE graincal_optimizer Boost::headers GTest::gtest_main)
# The prefix lets `ctest -R optimizer` select this library's suites.
gtest_discover_tests(optimizer_tests TEST_PREFIX "optimizer.")
