# Unit tests of the GPU-free core: GoogleTest, one executable, each test a ctest entry.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(pssCoreTests
  AnalyticScene.cxx
  TestEpipolarGeometry.cxx
  TestExtremes.cxx
  TestFourierBasis.cxx
  TestLightShadowProjection.cxx
  TestLinearRectification.cxx
  TestMediumScale.cxx
  TestParallelRectification.cxx
  TestRectificationChoice.cxx
  TestReprojectionRectification.cxx
  TestScatteringOracle.cxx
  TestSliceCount.cxx
  TestTransmittanceWeights.cxx)
target_link_libraries(pssCoreTests PRIVATE PSS::ScatteringCore GTest::gtest_main)
gtest_discover_tests(pssCoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
