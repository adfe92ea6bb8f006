# libFuzzer target over the whole front end (lexer, parser, checker, renderers), built by
# clang-19 with ASan+UBSan from the same sources as vboxc_frontend (a second compiler, so a
# custom command rather than a target of this g++ build). ctest runs it for a bounded 60 s,
# seeded with examples/; any crash, leak or UB report fails the test.
if(NOT VBOXC_FUZZ)
  return()
endif()
find_program(VBOXC_CLANGXX19 NAMES clang++-19 HINTS "${LLVM_TOOLS_BINARY_DIR}")
if(NOT VBOXC_CLANGXX19)
  message(WARNING "clang++-19 not found: the front-end fuzz target is skipped")
  return()
endif()

set(fuzzer "${CMAKE_CURRENT_BINARY_DIR}/vboxc-frontend-fuzzer")
# The runtime rules the checker calls (time step, RANGE, the LOAD reader), compiled with it.
set(runtime_src "${CMAKE_SOURCE_DIR}/runtime/stability/CriticalTimeStep.cpp"
    "${CMAKE_SOURCE_DIR}/runtime/stability/PackTimeStep.cpp"
    "${CMAKE_SOURCE_DIR}/runtime/stability/GenCollapse.cpp"
    "${CMAKE_SOURCE_DIR}/runtime/select/Selector.cpp" "${CMAKE_SOURCE_DIR}/runtime/generate/LoadXyr.cpp"
    "${CMAKE_SOURCE_DIR}/runtime/io/AtomicFile.cpp" "${CMAKE_SOURCE_DIR}/runtime/io/IoStatus.cpp"
    "${CMAKE_SOURCE_DIR}/runtime/io/SavReader.cpp" "${CMAKE_SOURCE_DIR}/runtime/io/SavWriter.cpp")
file(GLOB frontend_headers "${CMAKE_SOURCE_DIR}/frontend/*.h" "${CMAKE_SOURCE_DIR}/frontend/*.def"
     "${CMAKE_SOURCE_DIR}/runtime/stability/*.h" "${CMAKE_SOURCE_DIR}/runtime/select/*.h"
     "${CMAKE_SOURCE_DIR}/runtime/generate/LoadXyr.h" "${CMAKE_SOURCE_DIR}/runtime/io/*.h")
add_custom_command(
  OUTPUT "${fuzzer}"
  COMMAND "${VBOXC_CLANGXX19}" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
          -fno-sanitize-recover=undefined -ffp-contract=off
          "-DFUZZ_FILES_DIR=\"${CMAKE_SOURCE_DIR}/tests/lit/Inputs\""
          -I "${CMAKE_SOURCE_DIR}/frontend" -I "${CMAKE_SOURCE_DIR}/runtime" -I "${CMAKE_SOURCE_DIR}/runtime/include"
          "${CMAKE_CURRENT_SOURCE_DIR}/FrontendFuzzer.cpp" ${VBOXC_FRONTEND_SOURCES} ${runtime_src}
          -lxxhash -o "${fuzzer}"
  DEPENDS FrontendFuzzer.cpp ${VBOXC_FRONTEND_SOURCES} ${runtime_src} ${frontend_headers}
  COMMENT "Building the front-end fuzzer with clang-19 (ASan, UBSan, libFuzzer)"
  VERBATIM)
add_custom_target(frontend_fuzzer ALL DEPENDS "${fuzzer}")

# New inputs go to a corpus in the build tree; examples/ seeds it and stays untouched.
set(corpus "${CMAKE_CURRENT_BINARY_DIR}/corpus")
add_test(NAME frontend_fuzz_60s
  COMMAND sh -c "mkdir -p '${corpus}' && exec '${fuzzer}' -max_total_time=60 -rss_limit_mb=2048 -timeout=10 -max_len=16384 -print_final_stats=1 '${corpus}' '${CMAKE_SOURCE_DIR}/examples'")
