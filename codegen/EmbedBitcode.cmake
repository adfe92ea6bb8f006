# EmbedBitcode.cmake: compiles C++ kernel sources to one LLVM bitcode file with clang-19 and
# embeds its bytes in a static library, so vboxc can bind and specialise the runtime's physics
# (ARCHITECTURE.md §2, STYLE.md §4: the runtime as bitcode).
#
#   vboxc_embed_bitcode(<target> SYMBOL <identifier> SOURCES <file>...
#                       [INCLUDE_DIRECTORIES <dir>...] [FLAGS <clang flag>...])
#
# creates the static library <target>, whose public header <vboxc/bitcode/<identifier>.h>
# declares `std::string_view vbox::bitcode::<identifier>()`, the linked bitcode's bytes.
# The .bc file itself is `${CMAKE_CURRENT_BINARY_DIR}/<target>/<identifier>.bc` (also in the
# target property VBOXC_BITCODE_FILE) for tools such as llvm-dis. Include this file from any
# directory: include(${PROJECT_SOURCE_DIR}/codegen/EmbedBitcode.cmake).
#
# Flags, and why:
# - target x86-64 generic: vboxc retargets the IR to the host (or --target-cpu) when it
#   specialises, so the bitcode must not assume any CPU;
# - -O2 without vectorisation or unrolling: the IR is simplified (inlined helpers, SSA) but
#   loops are left for vboxc's O3 to vectorise after the scene's constants have folded, at the
#   real CPU's vector width;
# - -ffp-contract=off and no fast-math: the native reference build uses the same, so the
#   reference path, the JIT and the AOT program round identically; -fno-math-errno lets sqrt
#   be the IEEE instruction (bit-identical either way, but vectorisable);
# - no exceptions, RTTI, unwind tables or stack protector: kernels are freestanding chunk
#   functions over POD data (TEAM.md kernel rules). Not -ffreestanding itself: it would stop
#   clang recognising sqrt/fabs as builtins.
function(vboxc_embed_bitcode target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "SYMBOL" "SOURCES;INCLUDE_DIRECTORIES;FLAGS")
  if(NOT ARG_SYMBOL OR NOT ARG_SOURCES)
    message(FATAL_ERROR "vboxc_embed_bitcode(${target}): SYMBOL and SOURCES are required")
  endif()
  set(work "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  file(MAKE_DIRECTORY "${work}/include/vboxc/bitcode")
  vboxc_compile_bitcode_(linked "${work}")

  set(VBOXC_BITCODE_SYMBOL "${ARG_SYMBOL}")
  set(VBOXC_BITCODE_PATH "${linked}")
  configure_file("${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbeddedBitcode.h.in"
    "${work}/include/vboxc/bitcode/${ARG_SYMBOL}.h" @ONLY)
  configure_file("${CMAKE_CURRENT_FUNCTION_LIST_DIR}/EmbeddedBitcode.cpp.in"
    "${work}/${ARG_SYMBOL}.cpp" @ONLY)
  set_source_files_properties("${work}/${ARG_SYMBOL}.cpp" PROPERTIES OBJECT_DEPENDS "${linked}")

  add_library(${target} STATIC "${work}/${ARG_SYMBOL}.cpp" "${linked}")
  target_include_directories(${target} PUBLIC "${work}/include")
  set_target_properties(${target} PROPERTIES VBOXC_BITCODE_FILE "${linked}")
endfunction()

# Compiles ARG_SOURCES of the caller to one linked .bc in `work`; sets `out` to its path.
macro(vboxc_compile_bitcode_ out work)
  if(NOT EXISTS "${VBOXC_CLANG}")
    message(FATAL_ERROR "vboxc_embed_bitcode: clang 19 not found at '${VBOXC_CLANG}' (install clang-19)")
  endif()
  set(llvm_link "${LLVM_TOOLS_BINARY_DIR}/llvm-link")

  set(flags --target=x86_64-unknown-linux-gnu -march=x86-64 -mtune=generic -std=c++20
      -O2 -fno-vectorize -fno-slp-vectorize -fno-unroll-loops
      -ffp-contract=off -fno-math-errno
      -fno-exceptions -fno-rtti -fno-asynchronous-unwind-tables -fno-unwind-tables
      -fno-stack-protector -fno-threadsafe-statics -fno-plt -fPIC
      ${ARG_FLAGS})
  foreach(dir IN LISTS ARG_INCLUDE_DIRECTORIES)
    list(APPEND flags "-I${dir}")
  endforeach()

  set(parts "")
  foreach(src IN LISTS ARG_SOURCES)
    get_filename_component(abs "${src}" ABSOLUTE)
    get_filename_component(stem "${src}" NAME_WE)
    set(bc "${work}/${stem}.part.bc")
    add_custom_command(OUTPUT "${bc}"
      COMMAND "${VBOXC_CLANG}" ${flags} -emit-llvm -c "${abs}" -o "${bc}" -MD -MF "${bc}.d"
      DEPENDS "${abs}"
      DEPFILE "${bc}.d"
      COMMENT "Bitcode ${stem}.cpp (clang-19)"
      VERBATIM)
    list(APPEND parts "${bc}")
  endforeach()

  set(linked "${work}/${ARG_SYMBOL}.bc")
  add_custom_command(OUTPUT "${linked}"
    COMMAND "${llvm_link}" ${parts} -o "${linked}"
    DEPENDS ${parts}
    COMMENT "Bitcode ${ARG_SYMBOL}.bc (llvm-link)"
    VERBATIM)

  set(${out} "${linked}")
endmacro()
