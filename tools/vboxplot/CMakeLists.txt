# vboxplot (and its alias vbox2jpg): pictures and animations of a run's all_*.dat files.
find_library(GIF_LIBRARY gif REQUIRED)
add_library(vboxplot_lib OBJECT GifAnimation.cpp Mp4Animation.cpp PlotDirectory.cpp)
target_include_directories(vboxplot_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vboxplot_lib PUBLIC vboxrt ${GIF_LIBRARY})

add_executable(vboxplot Main.cpp)
target_link_libraries(vboxplot PRIVATE vboxplot_lib vboxrt CLI11::CLI11)
set_target_properties(vboxplot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# vbox2jpg is the manual's name for the same program.
add_custom_command(TARGET vboxplot POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink vboxplot ${CMAKE_BINARY_DIR}/bin/vbox2jpg)
