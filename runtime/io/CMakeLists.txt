# vboxrt_io: atomic files, all_*.dat, VTK (.vtu/.pvd), the SAV checkpoint, stop signals, HIST.
add_library(vboxrt_io OBJECT
  AtomicFile.cpp
  DatFile.cpp
  Frame.cpp
  History.cpp
  VtkWriter.cpp
  IoStatus.cpp
  RunOutputs.cpp
  RunPictures.cpp
  SavReader.cpp
  SavWriter.cpp
  StopSignal.cpp
  WorldCheckpoint.cpp
  WorldFrame.cpp
)
target_include_directories(vboxrt_io PUBLIC ${PROJECT_SOURCE_DIR}/runtime ${PROJECT_SOURCE_DIR}/runtime/include)
target_compile_options(vboxrt_io PUBLIC ${OpenMP_CXX_FLAGS})
target_link_libraries(vboxrt_io PUBLIC ZLIB::ZLIB PkgConfig::XXHASH)
set_target_properties(vboxrt_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
