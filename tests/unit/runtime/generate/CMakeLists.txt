add_executable(RandomTest RandomTest.cpp)
target_include_directories(RandomTest PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(RandomTest PRIVATE GTest::gtest_main)
gtest_discover_tests(RandomTest)

# Linked against the whole runtime (libvboxrt.a): SceneCommands calls into the engine's World.
foreach(test GenPlacementTest GLineTest BallCommandTest BoxCheckTest LoadXyrTest ExportXyrTest
             SceneCommandsTest)
  add_executable(${test} ${test}.cpp)
  target_link_libraries(${test} PRIVATE vboxrt GTest::gtest_main)
  gtest_discover_tests(${test})
endforeach()
target_compile_definitions(LoadXyrTest PRIVATE
  VBOX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Not a test: prints GEN times and packing fractions for docs/generation.md.
add_executable(gen_placement_bench GenPlacementBench.cpp)
target_link_libraries(gen_placement_bench PRIVATE vboxrt)
