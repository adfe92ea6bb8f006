add_executable(RandomTest RandomTest.cpp)
target_include_directories(RandomTest PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(RandomTest PRIVATE GTest::gtest_main)
gtest_discover_tests(RandomTest)

add_executable(GenPlacementTest GenPlacementTest.cpp)
target_link_libraries(GenPlacementTest PRIVATE vboxrt_generate vboxrt_select GTest::gtest_main)
gtest_discover_tests(GenPlacementTest)

# Not a test: prints GEN times and packing fractions for docs/generation.md.
add_executable(gen_placement_bench GenPlacementBench.cpp)
target_link_libraries(gen_placement_bench PRIVATE vboxrt_generate vboxrt_select)
