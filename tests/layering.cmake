# The arrows between the stages point only downward: every #include "graincal/<stage>/..." in a
# stage's sources names the stage itself or one it may use. A new arrow is a decision; make it
# here, with the reason, not by accident in an include line.
#   cmake -DSOURCE_DIR=<repo> -P tests/layering.cmake
cmake_minimum_required(VERSION 3.20)
set(may_use_engine "")
set(may_use_store "")
set(may_use_interpretation "")
set(may_use_contract engine)                # the names of contact laws and profiles
set(may_use_lab engine contract interpretation store)  # packings are cached in the store
set(may_use_calibration engine contract interpretation lab store)
set(may_use_jobs engine contract interpretation lab calibration store)
set(may_use_export engine contract interpretation lab calibration store)
set(may_use_http engine contract interpretation lab calibration store jobs export)
set(may_use_bench engine contract interpretation lab calibration store jobs export)

set(stage_dirs engine store interpretation contract lab calibration service/jobs service/export
               service/http bench)
set(violations "")
foreach(dir IN LISTS stage_dirs)
  get_filename_component(stage ${dir} NAME)
  file(GLOB_RECURSE sources ${SOURCE_DIR}/${dir}/*.cpp ${SOURCE_DIR}/${dir}/*.hpp
       ${SOURCE_DIR}/${dir}/*.ipp ${SOURCE_DIR}/${dir}/*.in)
  foreach(source IN LISTS sources)
    file(STRINGS ${source} includes REGEX "^#include \"graincal/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"graincal/([a-z_]+)/.*" "\\1" target ${line})
      if(NOT target STREQUAL stage AND NOT target IN_LIST may_use_${stage})
        file(RELATIVE_PATH shown ${SOURCE_DIR} ${source})
        list(APPEND violations "${shown}: ${stage} includes ${target} (${line})")
      endif()
    endforeach()
  endforeach()
endforeach()
if(violations)
  list(JOIN violations "\n" text)
  message(FATAL_ERROR "includes that point up or sideways:\n${text}")
endif()
message(STATUS "every include points down the pipeline")
