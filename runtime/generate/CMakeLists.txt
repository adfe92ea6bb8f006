# vboxrt_generate: GEN, GLINE, BALL, LOAD, EXP and the BOX checks (docs/generation.md).
add_library(vboxrt_generate OBJECT
  BallCommand.cpp
  BoxCheck.cpp
  ExportXyr.cpp
  GenPlacement.cpp
  GLine.cpp
  LoadXyr.cpp
  SceneCommands.cpp
)
target_include_directories(vboxrt_generate PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
# SceneCommands applies the commands to the engine's World (headers only; libvboxrt.a holds both).
target_include_directories(vboxrt_generate PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include)
target_link_libraries(vboxrt_generate PUBLIC vboxrt_select vboxrt_io)
set_target_properties(vboxrt_generate PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(vboxrt_generate PRIVATE -ffp-contract=off -Wall -Wextra)
