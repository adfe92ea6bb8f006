# vbox: the VBOX-compatible front of `vboxc --run` (tools/vbox/Main.cpp), installed beside vboxc.
add_executable(vbox Main.cpp)
target_link_libraries(vbox PRIVATE CLI11::CLI11)
target_compile_options(vbox PRIVATE -Wall -Wextra)
set_target_properties(vbox PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
target_compile_definitions(vbox PRIVATE VBOXC_VERSION="${PROJECT_VERSION}")
add_dependencies(vbox vboxc)
