# graincal_stage_library(<name> SOURCES <cpp>... [PUBLIC <targets>...] [PRIVATE <targets>...])
# One stage of the pipeline: a static library whose public headers are include/graincal/<stage>/
# and whose src/ is private, so a folder's arrows are exactly its PUBLIC and PRIVATE lists.
function(graincal_stage_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
endfunction()
