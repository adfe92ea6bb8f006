# tools: the drivers (vboxc, vbox, vboxplot, vboxsim) and tool libraries, one folder each.
foreach(tool jobs vboxc vboxplot vboxsim study)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt")
    add_subdirectory(${tool})
  endif()
endforeach()
add_subdirectory(vbox) # the VBOX-compatible front of vboxc --run
