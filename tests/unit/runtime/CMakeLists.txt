# Unit tests of the DEM engine (runtime/): PHYSICS.md §12 validation cases, lists, determinism.
# Other runtime areas append their add_subdirectory lines below.
add_executable(vboxrt_engine_tests
  CApiTest.cpp
  FreeFallTest.cpp)
target_link_libraries(vboxrt_engine_tests PRIVATE vboxrt GTest::gtest_main)
target_compile_definitions(vboxrt_engine_tests PRIVATE
  VBOX_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data/contact")
gtest_discover_tests(vboxrt_engine_tests DISCOVERY_TIMEOUT 60)
