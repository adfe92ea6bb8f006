# Unit tests of the critical time step estimates (PHYSICS.md §9, §12 V2, V10).
add_executable(stability_tests CriticalTimeStepTest.cpp)
target_link_libraries(stability_tests PRIVATE vboxrt_stability GTest::gtest_main)
gtest_discover_tests(stability_tests)
