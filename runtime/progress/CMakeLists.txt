# vboxrt_progress: the STEPBAR progress line and the end-of-run summary (text and summary.json).
add_library(vboxrt_progress OBJECT RunSummary.cpp StepBar.cpp)
target_include_directories(vboxrt_progress PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(vboxrt_progress PUBLIC vboxrt_io nlohmann_json::nlohmann_json)
set_target_properties(vboxrt_progress PROPERTIES POSITION_INDEPENDENT_CODE ON)
