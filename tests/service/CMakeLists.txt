# The laboratory's JSON contract (lab/) and the HTTP service (server/).
foreach(part lab server studies)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
