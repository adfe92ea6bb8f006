# vboxrt_stability: critical time step estimates (PHYSICS.md §9), pure functions used by the
# checker, the Scene IR stability analysis and the engine (SET FRAC, instability guard).
add_library(vboxrt_stability OBJECT CriticalTimeStep.cpp PackTimeStep.cpp GenCollapse.cpp)
# Callers include "stability/CriticalTimeStep.h" and "stability/PackTimeStep.h".
target_include_directories(vboxrt_stability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(vboxrt_stability PRIVATE -ffp-contract=off -Wall -Wextra)
set_target_properties(vboxrt_stability PROPERTIES POSITION_INDEPENDENT_CODE ON)
