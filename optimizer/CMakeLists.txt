# Curve interpretation: the study's models and the laboratory constructions, fitted to the curves
# the virtual laboratory produces; designs of sweeps, micro-macro correlations and the
# calibration (inverse design against a VirtualLaboratory). Pure numerics: no engine, db or
# service.
find_package(NLopt REQUIRED)
# Boost.Math (header-only): the normal and Student's t distributions of the calibration's verdicts.
find_package(Boost REQUIRED)

add_library(graincal_optimizer STATIC
  src/calibration.cpp
  src/calibration_candidates.cpp
  src/calibration_explanation.cpp
  src/calibration_explanation_uncertainty.cpp
  src/calibration_intervals.cpp
  src/calibration_kriging.cpp
  src/calibration_measurements.cpp
  src/calibration_noise.cpp
  src/calibration_objective.cpp
  src/calibration_search.cpp
  src/calibration_space.cpp
  src/calibration_statistics.cpp
  src/calibration_surrogate.cpp
  src/calibration_validation.cpp
  src/calibration_verdict.cpp
  src/calibration_verification.cpp
  src/compression_indices.cpp
  src/correlations.cpp
  src/curve_extrema.cpp
  src/curve_sketch.cpp
  src/deviator_fit.cpp
  src/deviator_model.cpp
  src/design.cpp
  src/dilatancy.cpp
  src/fit_quality.cpp
  src/initial_slope.cpp
  src/janbu.cpp
  src/least_squares.cpp
  src/linear_regression.cpp
  src/mobilised_friction.cpp
  src/mohr_coulomb.cpp
  src/oedometer.cpp
  src/pacheco_silva.cpp
  src/plane_strain_elasticity.cpp
  src/rational_saturation.cpp
  src/soft_grains.cpp
  src/spikes.cpp
  src/unload_reload.cpp
  src/validation.cpp
  src/volumetric_fit.cpp
  src/volumetric_model.cpp
)
target_include_directories(graincal_optimizer
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(graincal_optimizer PUBLIC Eigen3::Eigen NLopt::nlopt PRIVATE Boost::headers)
