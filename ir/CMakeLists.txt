# ir: the Scene IR (ops, values, selectors), its printer and verifier, and its analysis
# passes (one per file, factories in Passes.h). No LLVM here.
add_library(vboxc_ir STATIC
  Analyses.cpp
  FeatureSetPass.cpp
  MaterialTablePass.cpp
  Pass.cpp
  Printer.cpp
  Scene.cpp
  StabilityEstimatePass.cpp
  Value.cpp
  Verifier.cpp)
target_include_directories(vboxc_ir PUBLIC "${PROJECT_SOURCE_DIR}")
# The stability estimate is the stability engineer's (runtime/stability), shared with the checker.
target_link_libraries(vboxc_ir PUBLIC vboxrt_stability)
# The builder reads the front end's checked AST (frontend/Checker.h).
if(TARGET vboxc_frontend)
  target_sources(vboxc_ir PRIVATE BuildScene.cpp RestoredState.cpp)
  target_link_libraries(vboxc_ir PUBLIC vboxc_frontend)
endif()
