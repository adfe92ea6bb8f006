# vboxc_jobs: cluster job scripts for `vboxc --emit-job` (the driver links it).
add_library(vboxc_jobs OBJECT JobScript.cpp)
target_include_directories(vboxc_jobs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vboxc_jobs PUBLIC vboxrt)
set_target_properties(vboxc_jobs PROPERTIES POSITION_INDEPENDENT_CODE ON)
