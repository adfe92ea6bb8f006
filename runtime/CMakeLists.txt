# runtime: the DEM engine library (libvboxrt.a) that generated programs link.
# Each area builds an OBJECT library in its own folder; the engine folds them into vboxrt.
foreach(area stability select generate io draw progress)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()
