# Curve interpretation: the study's models and the laboratory constructions, fitted to the curves
# the virtual laboratory produces. Pure numerics: no engine, db or service.
find_package(NLopt REQUIRED)

add_library(graincal_optimizer STATIC
  src/compression_indices.cpp
  src/curve_extrema.cpp
  src/curve_sketch.cpp
  src/deviator_fit.cpp
  src/deviator_model.cpp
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
  src/soft_grains.cpp
  src/spikes.cpp
  src/validation.cpp
  src/volumetric_fit.cpp
  src/volumetric_model.cpp
)
target_include_directories(graincal_optimizer
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(graincal_optimizer PUBLIC Eigen3::Eigen NLopt::nlopt)
