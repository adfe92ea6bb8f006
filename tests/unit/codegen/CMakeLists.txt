# Unit tests of codegen/ on a small kernel fixture compiled both natively and to bitcode.
vboxc_embed_bitcode(codegen_fixture_bitcode
  SYMBOL spring_fixture
  SOURCES fixture/SpringKernel.cpp)

add_library(codegen_fixture_host STATIC fixture/HostReport.cpp)

add_executable(codegen_unit_tests CodegenPlumbingTest.cpp KernelPartitionTest.cpp
  fixture/SpringKernel.cpp)
target_compile_options(codegen_unit_tests PRIVATE -ffp-contract=off -fno-math-errno)
target_include_directories(codegen_unit_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(codegen_unit_tests PRIVATE
  VBOXC_FIXTURE_HOST_LIB="$<TARGET_FILE:codegen_fixture_host>")
add_dependencies(codegen_unit_tests codegen_fixture_host)
target_link_libraries(codegen_unit_tests PRIVATE vboxc_codegen codegen_fixture_bitcode GTest::gtest_main)
gtest_discover_tests(codegen_unit_tests DISCOVERY_MODE PRE_TEST)
