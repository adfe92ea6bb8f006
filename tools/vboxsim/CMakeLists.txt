# vboxsim: a small C++ driver that builds the push-like benchmark scene through the C ABI.
# The scene itself is a library of its own: the pair-layout study (bench/layout) builds it too.
add_library(vbox_push_like_scene STATIC PushLikeScene.cpp)
target_include_directories(vbox_push_like_scene PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vbox_push_like_scene PUBLIC vboxrt)
add_executable(vboxsim Main.cpp)
target_link_libraries(vboxsim PRIVATE vbox_push_like_scene)
set_target_properties(vboxsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
