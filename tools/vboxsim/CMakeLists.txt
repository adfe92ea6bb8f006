# vboxsim: a small C++ driver that builds the push-like benchmark scene through the C ABI.
add_executable(vboxsim Main.cpp PushLikeScene.cpp)
target_link_libraries(vboxsim PRIVATE vboxrt)
set_target_properties(vboxsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
