# bench/compile: compile-time benchmarks of vboxc (codegen plumbing; per-example compile times).
add_executable(bench_codegen_plumbing PlumbingTimes.cpp)
target_include_directories(bench_codegen_plumbing PRIVATE "${PROJECT_SOURCE_DIR}/tests/unit/codegen")
target_link_libraries(bench_codegen_plumbing PRIVATE vboxc_codegen codegen_fixture_bitcode)
