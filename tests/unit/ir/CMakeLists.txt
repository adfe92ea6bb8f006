# Unit tests of ir/: values, printer, verifier and the analysis passes.
add_executable(ir_unit_tests SceneIrTest.cpp)
target_link_libraries(ir_unit_tests PRIVATE vboxc_ir GTest::gtest_main)
gtest_discover_tests(ir_unit_tests DISCOVERY_MODE PRE_TEST)
