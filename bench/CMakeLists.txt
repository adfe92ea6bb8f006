# bench: benchmarks, one folder each (present ones only); results are reported in docs/.
foreach(bench check compile engine generate)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${bench}/CMakeLists.txt")
    add_subdirectory(${bench})
  endif()
endforeach()
