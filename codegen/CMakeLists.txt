# codegen: LLVM plumbing (embedded runtime bitcode, constant binding, O3 for the chosen CPU,
# ORC JIT, object emission, executable linking) and, later, the Scene IR lowering.
# Only vboxc links it: generated programs and libvboxrt must not need LLVM.
include(EmbedBitcode.cmake)

add_library(vboxc_codegen STATIC
  BitcodeLoader.cpp
  ConstantBinding.cpp
  ExecutableLinker.cpp
  JitSession.cpp
  KernelPartition.cpp
  ObjectEmitter.cpp
  Optimizer.cpp
  TargetSelection.cpp)
target_include_directories(vboxc_codegen PUBLIC "${PROJECT_SOURCE_DIR}")
target_include_directories(vboxc_codegen SYSTEM PUBLIC ${LLVM_INCLUDE_DIRS})
separate_arguments(VBOXC_LLVM_DEFINITIONS NATIVE_COMMAND "${LLVM_DEFINITIONS}")
target_compile_definitions(vboxc_codegen PUBLIC ${VBOXC_LLVM_DEFINITIONS})
target_link_libraries(vboxc_codegen PUBLIC LLVM)

# Scene lowering and the compile pipeline need the engine (kernel bitcode, vboxrt.h) and the
# front end; they join the library once those parts are in the tree.
if(TARGET vboxrt)
  # The engine's kernel sources, compiled with this directory's flags: unvectorised, so
  # vboxc's O3 vectorises them for the real CPU after the scene's constants fold
  # (docs/design.md §4).
  file(GLOB VBOXC_KERNEL_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/runtime/kernels/*.cpp")
  vboxc_embed_bitcode(vboxc_kernels_bitcode
    SYMBOL vboxrt_kernels
    SOURCES ${VBOXC_KERNEL_SOURCES}
    INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/runtime" "${PROJECT_SOURCE_DIR}/runtime/include")
  vboxc_embed_bitcode(vboxc_support_bitcode
    SYMBOL scene_support
    SOURCES support/SceneSupport.cpp
    INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}/support" "${PROJECT_SOURCE_DIR}/runtime"
                        "${PROJECT_SOURCE_DIR}/runtime/include")
  target_sources(vboxc_codegen PRIVATE LowerScene.cpp Pipeline.cpp)
  target_include_directories(vboxc_codegen PRIVATE "${PROJECT_SOURCE_DIR}/runtime/include")
  target_link_libraries(vboxc_codegen PUBLIC vboxc_ir PRIVATE vboxc_kernels_bitcode vboxc_support_bitcode)
  target_compile_definitions(vboxc_codegen PRIVATE VBOXC_RUNTIME_LIBRARY="$<TARGET_FILE:vboxrt>")
  add_dependencies(vboxc_codegen vboxrt)
endif()

# Generated programs link libvboxrt.a with --gc-sections (ExecutableLinker), so a scene without
# PS or VTK output carries no cairo or VTK code: every runtime part must put each function in
# its own section (the engine's objects already do). Until the parts set this themselves:
foreach(part vboxrt_io vboxrt_draw vboxrt_progress vboxrt_generate vboxrt_select)
  if(TARGET ${part})
    target_compile_options(${part} PRIVATE -ffunction-sections -fdata-sections)
  endif()
endforeach()
