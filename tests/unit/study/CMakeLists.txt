# Unit tests of tools/study (vboxc --study dt): the Scene IR refinement and the final-state
# difference.
add_executable(study_unit_tests StudyTest.cpp)
target_link_libraries(study_unit_tests PRIVATE vboxc_study vboxrt GTest::gtest_main)
target_include_directories(study_unit_tests PRIVATE "${PROJECT_SOURCE_DIR}/runtime")
gtest_discover_tests(study_unit_tests)
