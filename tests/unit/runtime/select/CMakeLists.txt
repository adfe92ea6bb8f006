add_executable(SelectorTest SelectorTest.cpp)
target_link_libraries(SelectorTest PRIVATE vboxrt_select GTest::gtest_main)
gtest_discover_tests(SelectorTest)
