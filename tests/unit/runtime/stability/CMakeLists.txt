# Unit tests of the critical time step estimates (PHYSICS.md §9, §12 V2, V3, V4, V10) and of
# the predictions written in the stability suite (tests/stability/*.py).
add_executable(stability_tests CriticalTimeStepTest.cpp SuitePredictionTest.cpp)
target_link_libraries(stability_tests PRIVATE vboxrt_stability GTest::gtest_main)
target_compile_definitions(stability_tests PRIVATE
  VBOX_STABILITY_SUITE_DIR="${PROJECT_SOURCE_DIR}/tests/stability")
gtest_discover_tests(stability_tests)

# The suite's LOAD-based scenes run through the engine's C ABI (needs libvboxrt).
if(TARGET vboxrt)
  add_executable(stability_engine_tests EngineSuiteTest.cpp ImpactConvergenceTest.cpp)
  target_link_libraries(stability_engine_tests PRIVATE vboxrt GTest::gtest_main)
  target_compile_definitions(stability_engine_tests PRIVATE
    VBOX_STABILITY_SUITE_DIR="${PROJECT_SOURCE_DIR}/tests/stability")
  gtest_discover_tests(stability_engine_tests DISCOVERY_TIMEOUT 60)
endif()

# The starting pack's estimate from its real contacts (PackTimeStep.h; used by vboxc --check).
add_executable(pack_time_step_tests PackTimeStepTest.cpp)
target_link_libraries(pack_time_step_tests PRIVATE vboxrt_stability GTest::gtest_main)
gtest_discover_tests(pack_time_step_tests)

# The collapse of a generated pack under gravity (GenCollapse.h; used by vboxc --check).
add_executable(gen_collapse_tests GenCollapseTest.cpp)
target_link_libraries(gen_collapse_tests PRIVATE vboxrt_stability GTest::gtest_main)
gtest_discover_tests(gen_collapse_tests)
