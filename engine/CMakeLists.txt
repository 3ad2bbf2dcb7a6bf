# The DEM core: particles, materials, contact laws, the cell list, walls and servo, the integrator
# and its diagnostics. Depends on Eigen and the standard library only.
graincal_stage_library(graincal_engine
  SOURCES
  src/contact_laws.cpp
  src/material.cpp
  src/simulation.cpp
  src/verlet_list.cpp
  PUBLIC Eigen3::Eigen
)
