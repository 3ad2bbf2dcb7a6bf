find_package(GTest REQUIRED)
include(GoogleTest)

# One folder per library; each registers its GoogleTest suites with CTest.
foreach(suite engine optimizer db service)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()

# Benchmarks are built, never run by the suite.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
