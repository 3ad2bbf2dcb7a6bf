# The DEM core: particles, materials, contact laws, the cell list, walls and servo, the integrator
# and its diagnostics. Depends on Eigen and the standard library only.
add_library(graincal_engine STATIC
  src/contact_laws.cpp
  src/material.cpp
  src/simulation.cpp
  src/verlet_list.cpp
)
target_include_directories(graincal_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(graincal_engine PUBLIC Eigen3::Eigen)
