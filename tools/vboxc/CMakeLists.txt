# vboxc: the compiler driver (tools/vboxc/Main.cpp); lit expects ${CMAKE_BINARY_DIR}/bin/vboxc.
add_executable(vboxc Main.cpp)
target_link_libraries(vboxc PRIVATE vboxc_frontend CLI11::CLI11)
target_compile_options(vboxc PRIVATE -Wall -Wextra)
set_target_properties(vboxc PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
target_compile_definitions(vboxc PRIVATE VBOXC_VERSION="${PROJECT_VERSION}")
# Code generation (codegen/): the JIT of --run resolves the runtime in this executable, so its
# symbols are exported (TOOLCHAIN.md: ENABLE_EXPORTS).
target_link_libraries(vboxc PRIVATE vboxc_codegen vboxrt)
set_target_properties(vboxc PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(vboxc PRIVATE vboxc_study) # --study (tools/study)
target_link_libraries(vboxc PRIVATE vboxc_jobs) # --emit-job (tools/jobs)
