# Unit tests of runtime/io, runtime/draw, runtime/progress and tools/jobs.
add_executable(vboxrt_io_tests
  AtomicFileTest.cpp
  DatFileTest.cpp
  VtkWriterTest.cpp
  FrameDrawingTest.cpp
  HistoryTest.cpp
  ProgressTest.cpp
  PushSceneTest.cpp
  RunOutputsTest.cpp
  SavFormatTest.cpp
  JobScriptTest.cpp
  WorldCheckpointTest.cpp
  WorldFrameTest.cpp
)
target_link_libraries(vboxrt_io_tests PRIVATE vboxrt vboxc_jobs GTest::gtest_main)
gtest_discover_tests(vboxrt_io_tests DISCOVERY_TIMEOUT 30)
