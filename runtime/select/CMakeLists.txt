# vboxrt_select: the RANGE selector shared by PROP, BOND, FIX, FREE, INI, DEL, EXP.
add_library(vboxrt_select OBJECT Selector.cpp)
target_include_directories(vboxrt_select PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
set_target_properties(vboxrt_select PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(vboxrt_select PRIVATE -ffp-contract=off -Wall -Wextra)
