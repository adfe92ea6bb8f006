# runtime: the DEM engine as the static library libvboxrt.a (reference path, C ABI vboxrt.h),
# plus the clang-19 bitcode of the step kernels that vboxc embeds and specialises.
#
# Both builds of the kernels use -ffp-contract=off and no fast-math, so the reference path
# and the specialised one give bit-identical results (TEAM.md).
set(VBOXRT_FP_FLAGS -ffp-contract=off -fno-math-errno)
option(VBOXRT_NATIVE "Build the runtime for the host CPU (-march=native)" ON)
set(VBOXRT_ARCH_FLAGS "")
if(VBOXRT_NATIVE)
  set(VBOXRT_ARCH_FLAGS -march=native)
endif()

# Other runtime areas add themselves as OBJECT libraries folded into libvboxrt.a.
set(VBOXRT_PARTS generate select io draw progress stability)
foreach(part IN LISTS VBOXRT_PARTS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()

set(VBOXRT_KERNEL_SOURCES
  kernels/ContactForceKernel.cpp
  kernels/IntegrateKernel.cpp)

add_library(vboxrt_engine OBJECT
  ${VBOXRT_KERNEL_SOURCES}
  ParallelFor.cpp
  particles/ParticleStore.cpp
  particles/Walls.cpp
  neighbour/CellGrid.cpp
  neighbour/VerletList.cpp
  integrate/EnergyLedger.cpp
  integrate/InstabilityGuard.cpp
  engine/World.cpp
  engine/BondTable.cpp
  engine/OutputsApi.cpp
  engine/CApi.cpp)
target_include_directories(vboxrt_engine PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_options(vboxrt_engine PRIVATE
  -O3 ${VBOXRT_ARCH_FLAGS} ${VBOXRT_FP_FLAGS} -ffunction-sections -fdata-sections
  -Wall -Wextra)
target_compile_options(vboxrt_engine PUBLIC ${OpenMP_CXX_FLAGS})
set_target_properties(vboxrt_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(VBOXRT_OBJECTS $<TARGET_OBJECTS:vboxrt_engine>)
foreach(part IN LISTS VBOXRT_PARTS)
  if(TARGET vboxrt_${part})
    list(APPEND VBOXRT_OBJECTS $<TARGET_OBJECTS:vboxrt_${part}>)
  endif()
endforeach()
add_library(vboxrt STATIC ${VBOXRT_OBJECTS})
target_include_directories(vboxrt PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(vboxrt PUBLIC OpenMP::OpenMP_CXX)
foreach(part IN LISTS VBOXRT_PARTS)
  if(TARGET vboxrt_${part})
    target_link_libraries(vboxrt PUBLIC $<BUILD_INTERFACE:vboxrt_${part}>)
  endif()
endforeach()

# Kernel bitcode (ARCHITECTURE.md §2): one .bc per kernel source, linked into
# ${VBOXRT_KERNEL_BITCODE}. Freestanding-style flags: no exceptions, no RTTI, no OpenMP; no
# -march, so the bitcode inlines into code generated for any x86-64 CPU.
set(VBOXRT_KERNEL_BITCODE "${CMAKE_CURRENT_BINARY_DIR}/vboxrt_kernels.bc"
  CACHE INTERNAL "bitcode of the step kernels for vboxc to embed")
set(kernel_bcs "")
foreach(src IN LISTS VBOXRT_KERNEL_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  set(bc "${CMAKE_CURRENT_BINARY_DIR}/kernels/${name}.bc")
  add_custom_command(OUTPUT "${bc}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/kernels"
    COMMAND "${VBOXC_CLANG}" -std=c++20 -O2 ${VBOXRT_FP_FLAGS}
            -fno-exceptions -fno-rtti -emit-llvm -c
            -I "${CMAKE_CURRENT_SOURCE_DIR}" -I "${CMAKE_CURRENT_SOURCE_DIR}/include"
            "${CMAKE_CURRENT_SOURCE_DIR}/${src}" -o "${bc}"
    DEPENDS "${src}" contact/HertzMindlin.h contact/LinearSpring.h contact/ShearSpring.h
            contact/LocalDamping.h contact/ContactBond.h contact/ElasticBond.h
            kernels/BranchFree.h
            include/vbox_kernel.h
    COMMENT "Kernel bitcode ${name}.bc (clang-19)"
    VERBATIM)
  list(APPEND kernel_bcs "${bc}")
endforeach()
add_custom_command(OUTPUT "${VBOXRT_KERNEL_BITCODE}"
  COMMAND "${LLVM_TOOLS_BINARY_DIR}/llvm-link" ${kernel_bcs} -o "${VBOXRT_KERNEL_BITCODE}"
  DEPENDS ${kernel_bcs}
  COMMENT "Linking vboxrt_kernels.bc"
  VERBATIM)
add_custom_target(vboxrt_kernels_bitcode ALL DEPENDS "${VBOXRT_KERNEL_BITCODE}")
