# The DEM engine and the virtual laboratory. Depends on Eigen and the standard library only.
add_library(graincal_engine STATIC
  src/contact_laws.cpp
  src/material.cpp
  src/simulation.cpp
  src/verlet_list.cpp
  src/lab/conditions.cpp
  src/lab/grading.cpp
  src/lab/oedometer.cpp
  src/lab/packing.cpp
  src/lab/packing_text.cpp
  src/lab/sample.cpp
  src/lab/shear_test.cpp
  src/lab/unload_reload_loop.cpp
)
target_include_directories(graincal_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(graincal_engine PUBLIC Eigen3::Eigen)
