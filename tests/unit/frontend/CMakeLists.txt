# Unit tests of the front end (frontend/): one file per source file.
add_executable(vboxc_frontend_tests
  SourceManagerTest.cpp
  SpellingTest.cpp
  LexerTest.cpp
  ParserTest.cpp
  CheckerTest.cpp
)
target_link_libraries(vboxc_frontend_tests PRIVATE vboxc_frontend GTest::gtest_main)
gtest_discover_tests(vboxc_frontend_tests)

# make_checkpoint writes examples/0000046000.sav (a real checkpoint made by the runtime):
#   cmake --build build --target make_checkpoint && build/tests/unit/frontend/make_checkpoint examples/0000046000.sav
add_executable(make_checkpoint MakeCheckpoint.cpp)
target_link_libraries(make_checkpoint PRIVATE vboxrt)
