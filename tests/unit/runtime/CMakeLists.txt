# Unit tests of the runtime, one subdirectory per area (present areas only).
foreach(area stability select generate engine)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()

# The DEM engine (runtime/): PHYSICS.md §12 validation cases, lists, determinism.
add_executable(vboxrt_engine_tests
  BondTableTest.cpp
  CApiTest.cpp
  ContactBondTest.cpp
  DeterminismTest.cpp
  ElasticBondTest.cpp
  EnergyTest.cpp
  FreeFallTest.cpp
  FusedStepTest.cpp
  FrictionTest.cpp
  InstabilityGuardTest.cpp
  HertzMindlinTest.cpp
  LinearSpringTest.cpp
  LocalDampingTest.cpp
  MemoryPolicyTest.cpp
  ParallelForTest.cpp
  ParticleStoreTest.cpp
  RestoreTest.cpp
  PairSlicesTest.cpp
  VerletListTest.cpp
  WallTest.cpp)
target_link_libraries(vboxrt_engine_tests PRIVATE vboxrt GTest::gtest_main)
# Passive OpenMP waiting: the 2-thread cases stay fast on a machine shared with other builds.
gtest_discover_tests(vboxrt_engine_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
