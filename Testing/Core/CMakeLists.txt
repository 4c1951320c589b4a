# Unit tests of the GPU-free core: GoogleTest, one executable, each test a ctest entry.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(pssCoreTests
  AnalyticScene.cxx
  TestAdaptiveQuality.cxx
  TestDepthAwareUpsampling.cxx
  TestEpipolarGeometry.cxx
  TestEpipoleDisc.cxx
  TestExtremes.cxx
  TestFourierBasis.cxx
  TestDensityVolume.cxx
  TestHeightFog.cxx
  TestLightShadowProjection.cxx
  TestLightTransmittanceMap.cxx
  TestLinearRectification.cxx
  TestMediumScale.cxx
  TestMinMaxHierarchy.cxx
  TestParallelRectification.cxx
  TestPositionalMarch.cxx
  TestVolumeTransmittance.cxx
  TestVolumeVisibility.cxx
  TestPrefilterSettings.cxx
  TestPositionalRectification.cxx
  TestRectifiedRayForm.cxx
  TestRectificationChoice.cxx
  TestReprojectionRectification.cxx
  TestScatteringOracle.cxx
  TestSceneLight.cxx
  TestShaderIncludes.cxx
  TestSliceCount.cxx
  TestTransmittanceWeights.cxx)
target_link_libraries(pssCoreTests PRIVATE PSS::ScatteringCore GTest::gtest_main)
if (PSS_SANITIZE)
  # The core opens no OpenGL context: its leaks are checked too (docs/environment.md).
  set(pss_core_test_properties PROPERTIES ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=1")
endif ()
gtest_discover_tests(pssCoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60 ${pss_core_test_properties})

# The same tests under AddressSanitizer and UndefinedBehaviorSanitizer: the core's
# sources compiled again with both, into one more executable, in the VTK 9.1 configuration
# only (the core does not depend on VTK; building it twice more would only cost time).
option(PSS_SANITIZE_CORE_TESTS "Also run the core tests under ASan and UBSan" ON)
if (PSS_SANITIZE_CORE_TESTS AND NOT PSS_WITH_PARAVIEW AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  get_target_property(pss_core_dir pssScatteringCore SOURCE_DIR)
  get_target_property(pss_core_sources pssScatteringCore SOURCES)
  list(FILTER pss_core_sources INCLUDE REGEX "\\.cxx$")
  list(TRANSFORM pss_core_sources PREPEND "${pss_core_dir}/")
  get_target_property(pss_core_tests pssCoreTests SOURCES)
  add_executable(pssCoreTestsSanitized ${pss_core_tests} ${pss_core_sources})
  target_include_directories(pssCoreTestsSanitized PRIVATE ${pss_core_dir})
  set(pss_sanitize -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(pssCoreTestsSanitized PRIVATE ${pss_sanitize} -O1 -g)
  target_link_options(pssCoreTestsSanitized PRIVATE ${pss_sanitize})
  target_compile_features(pssCoreTestsSanitized PRIVATE cxx_std_17)
  target_link_libraries(pssCoreTestsSanitized PRIVATE glm::glm GTest::gtest_main)
  add_test(NAME Core.Sanitized COMMAND pssCoreTestsSanitized)
  set_tests_properties(Core.Sanitized PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1")
endif ()
