find_package(GTest REQUIRED)
include(GoogleTest)

# One folder per library, as the tree has them; each registers its GoogleTest suites with CTest.
# studies/ runs sweeps and calibrations on the DEM laboratory; web/ is the page's browser test.
foreach(suite engine store interpretation contract lab calibration service studies)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()

# The folders' arrows, checked on the sources as they are.
add_test(NAME layering.IncludesPointDownThePipeline
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake)
