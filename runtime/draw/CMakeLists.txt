# vboxrt_draw: the cairo drawing of a frame (PS, PDF, SVG, PNG, JPEG), colour tables, top surface,
# and the PLOT of histories.
find_package(JPEG REQUIRED)
add_library(vboxrt_draw OBJECT
  CairoSupport.cpp
  ColourTable.cpp
  FrameDrawing.cpp
  HistoryPlot.cpp
  TopSurface.cpp
)
target_include_directories(vboxrt_draw PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(vboxrt_draw PUBLIC vboxrt_io PkgConfig::CAIRO JPEG::JPEG)
set_target_properties(vboxrt_draw PROPERTIES POSITION_INDEPENDENT_CODE ON)
