# layout_study: the pair-list layout study (docs/performance.md, "The pair list sliced by rows
# (study)"). LayoutKernels.cpp is compiled twice with the kernels' options: by the project's
# g++ (the reference path's flags) and by clang-19 (the specialised path's); the driver runs
# both on the captured state of vboxsim's scene. Built by the normal build; the timing run is
# by hand (bench/layout/run.sh), ctest runs only the bit check on a small scene.
set(layout_flags -O3 -march=native -ffp-contract=off -fno-math-errno)
# vboxc vectorises the specialised kernels at 512 bits on an AVX-512 host
# (codegen/TargetSelection.cpp); clang's x86 tuning alone would prefer 256.
set(layout_clang_flags -mprefer-vector-width=512 -Wno-invalid-feature-combination)
set(layout_clang_obj "${CMAKE_CURRENT_BINARY_DIR}/LayoutKernels.clang.o")
add_custom_command(OUTPUT "${layout_clang_obj}"
  COMMAND "${VBOXC_CLANG}" -std=c++20 ${layout_flags} ${layout_clang_flags} -fno-exceptions -fno-rtti -fPIE
          -DLAYOUT_COMPILER=clang
          "-I${PROJECT_SOURCE_DIR}/runtime" "-I${PROJECT_SOURCE_DIR}/runtime/include"
          -c "${CMAKE_CURRENT_SOURCE_DIR}/LayoutKernels.cpp" -o "${layout_clang_obj}"
          -MD -MF "${layout_clang_obj}.d"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/LayoutKernels.cpp"
  DEPFILE "${layout_clang_obj}.d"
  COMMENT "Layout study kernels (clang-19)"
  VERBATIM)
add_executable(layout_study LayoutStudy.cpp LayoutKernels.cpp "${layout_clang_obj}")
set_source_files_properties(LayoutKernels.cpp PROPERTIES
  COMPILE_OPTIONS "${layout_flags};-fno-exceptions;-fno-rtti"
  COMPILE_DEFINITIONS LAYOUT_COMPILER=gcc)
target_link_libraries(layout_study PRIVATE vbox_push_like_scene)
target_include_directories(layout_study PRIVATE "${PROJECT_SOURCE_DIR}/runtime")
set_target_properties(layout_study PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
# Every output of the sliced and CSR passes bit for bit the engine kernel's, on 300 particles.
add_test(NAME LayoutStudy.SlicedBitsOnSmallPile
  COMMAND layout_study --columns 30 --rows 10 --settle 1500 --push 20 --reps 2 --sigmas 1,8,64)
