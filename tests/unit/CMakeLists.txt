# Unit tests, one subdirectory per area (present areas only).
foreach(area frontend runtime ir codegen io study)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()
