add_executable(RandomTest RandomTest.cpp)
target_include_directories(RandomTest PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(RandomTest PRIVATE GTest::gtest_main)
gtest_discover_tests(RandomTest)
