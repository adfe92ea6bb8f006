# codegen: LLVM plumbing (embedded runtime bitcode, constant binding, O3 for the chosen CPU,
# ORC JIT, object emission, executable linking) and, later, the Scene IR lowering.
# Only vboxc links it: generated programs and libvboxrt must not need LLVM.
include(EmbedBitcode.cmake)

add_library(vboxc_codegen STATIC
  BitcodeLoader.cpp
  ConstantBinding.cpp
  ExecutableLinker.cpp
  JitSession.cpp
  ObjectEmitter.cpp
  Optimizer.cpp
  TargetSelection.cpp)
target_include_directories(vboxc_codegen PUBLIC "${PROJECT_SOURCE_DIR}")
target_include_directories(vboxc_codegen SYSTEM PUBLIC ${LLVM_INCLUDE_DIRS})
separate_arguments(VBOXC_LLVM_DEFINITIONS NATIVE_COMMAND "${LLVM_DEFINITIONS}")
target_compile_definitions(vboxc_codegen PUBLIC ${VBOXC_LLVM_DEFINITIONS})
target_link_libraries(vboxc_codegen PUBLIC LLVM)
