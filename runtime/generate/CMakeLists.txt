# vboxrt_generate: GEN, GLINE, BALL, LOAD, EXP and the BOX checks (docs/generation.md).
add_library(vboxrt_generate OBJECT GenPlacement.cpp)
target_include_directories(vboxrt_generate PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(vboxrt_generate PUBLIC vboxrt_select)
set_target_properties(vboxrt_generate PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(vboxrt_generate PRIVATE -ffp-contract=off -Wall -Wextra)
