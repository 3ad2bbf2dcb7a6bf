cmake_minimum_required(VERSION 3.20)
project(graincal VERSION 0.1.0 LANGUAGES CXX)

# The suite itself runs optimised (a DEM test in a debug build is ~20x slower);
# timed work uses Release (-O3).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GRAINCAL_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(GRAINCAL_NATIVE "Tune for the building machine (-march=native)" OFF)

add_compile_options(-Wall -Wextra)
if(GRAINCAL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GRAINCAL_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Sweeps, calibrations and serve's workers over MPI ranks (Open MPI's C API); without it
# everything builds and runs on threads as before.
# MPI_CXX without its C++ bindings is the C API, compiled as C++.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX QUIET)
option(GRAINCAL_MPI "Run studies and serve's workers over MPI ranks (on when MPI is found)"
       ${MPI_CXX_FOUND})
if(GRAINCAL_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# Every build tree of a branch shares one compiler cache (CCACHE_BASEDIR makes it path-free).
find_program(GRAINCAL_CCACHE ccache)
if(GRAINCAL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${GRAINCAL_CCACHE})
endif()

find_package(nlohmann_json 3.10 REQUIRED)
include(cmake/GraincalLibrary.cmake)

enable_testing()

# The stages of the pipeline, bottom up: each folder is a library with a public
# include/graincal/<stage>/ and a private src/, and includes only the folders listed before it.
add_subdirectory(engine)          # DEM core
add_subdirectory(store)           # SQLite store
add_subdirectory(interpretation)  # curve fits and soil parameters
add_subdirectory(contract)        # the declared fields of every request and result
add_subdirectory(lab)             # the virtual tests, the lab spec read into them, the report
add_subdirectory(calibration)     # designs, correlations, the calibration
add_subdirectory(service)         # jobs, material export, HTTP
add_subdirectory(bench)           # graincal bench
add_subdirectory(app)             # the graincal command
add_subdirectory(tests)
