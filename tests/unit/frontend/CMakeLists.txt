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
