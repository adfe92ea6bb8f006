# Unit tests of ir/: values, printer, verifier and the analysis passes.
add_executable(ir_unit_tests SceneIrTest.cpp)
target_link_libraries(ir_unit_tests PRIVATE vboxc_ir GTest::gtest_main)
# Scripts that RES examples/0000046000.sav resolve it there.
target_compile_definitions(ir_unit_tests PRIVATE VBOX_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
gtest_discover_tests(ir_unit_tests DISCOVERY_MODE PRE_TEST)
