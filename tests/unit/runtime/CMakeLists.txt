# Unit tests of the runtime, one subdirectory per area (present areas only).
foreach(area stability select generate engine)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()
