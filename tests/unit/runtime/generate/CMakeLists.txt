add_executable(RandomTest RandomTest.cpp)
target_include_directories(RandomTest PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(RandomTest PRIVATE GTest::gtest_main)
gtest_discover_tests(RandomTest)

# Object libraries link their objects only into direct consumers: name all three.
foreach(test GenPlacementTest GLineTest BallCommandTest BoxCheckTest LoadXyrTest ExportXyrTest)
  add_executable(${test} ${test}.cpp)
  target_link_libraries(${test} PRIVATE vboxrt_generate vboxrt_select vboxrt_io GTest::gtest_main)
  gtest_discover_tests(${test})
endforeach()
target_compile_definitions(LoadXyrTest PRIVATE
  VBOX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Not a test: prints GEN times and packing fractions for docs/generation.md.
add_executable(gen_placement_bench GenPlacementBench.cpp)
target_link_libraries(gen_placement_bench PRIVATE vboxrt_generate vboxrt_select vboxrt_io)
