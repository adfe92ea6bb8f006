# runtime: the DEM engine as the static library libvboxrt.a (reference path, C ABI vboxrt.h).
# vboxc compiles the same kernel sources (VBOXRT_KERNEL_SOURCES' kernels/) to the bitcode it
# embeds and specialises (codegen/EmbedBitcode.cmake).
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
  neighbour/PairSlices.cpp
  integrate/EnergyLedger.cpp
  integrate/InstabilityGuard.cpp
  engine/World.cpp
  engine/BondTable.cpp
  engine/MemoryPolicy.cpp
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

