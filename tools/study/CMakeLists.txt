# vboxc_study: `vboxc --study dt` (issue 6), the time-step accuracy study: Scene IR refinement,
# final-state comparison, the cairo plot, and the driver's one entry point (TimeStepStudy.h).
add_library(vboxc_study STATIC
  ErrorPlot.cpp
  FinalStateDifference.cpp
  TimeStepRefinement.cpp
  TimeStepStudy.cpp)
target_include_directories(vboxc_study PUBLIC "${PROJECT_SOURCE_DIR}/tools" PRIVATE "${PROJECT_SOURCE_DIR}/runtime")
target_link_libraries(vboxc_study PUBLIC vboxc_ir PRIVATE vboxc_codegen vboxrt CLI11::CLI11 PkgConfig::CAIRO)
target_compile_options(vboxc_study PRIVATE -Wall -Wextra)
