# The GPU-free core: every formula of the method (and the shaders' include expansion), C++17
# and GLM only (no GL, no VTK), so that
# it builds and is unit-tested anywhere and serves as the oracle of the GPU stages.
set(pss_core_sources
  EpipolarGeometry.cxx
  AdaptiveQuality.cxx
  DepthAwareUpsampling.cxx
  EpipoleDisc.cxx
  FourierBasis.cxx
  DensityVolume.cxx
  HeightFog.cxx
  LightPattern.cxx
  LightShadowProjection.cxx
  MinMaxHierarchy.cxx
  PrefilterSettings.cxx
  LinearRectification.cxx
  MediumScale.cxx
  ParallelRectification.cxx
  PositionalMarch.cxx
  PositionalRectification.cxx
  Rectification.cxx
  RectificationSelection.cxx
  ReprojectionRectification.cxx
  ScatteringOracle.cxx
  ScatteringPhysics.cxx
  SceneLight.cxx
  ShaderIncludes.cxx
  TransmittanceWeights.cxx
  VolumeTransmittance.cxx
  LightTransmittanceMap.cxx
  VolumeVisibility.cxx)
set(pss_core_headers
  EpipolarGeometry.h
  AdaptiveQuality.h
  DepthAwareUpsampling.h
  EpipoleDisc.h
  FourierBasis.h
  DensityVolume.h
  HeightFog.h
  LightPattern.h
  LightShadowProjection.h
  MinMaxHierarchy.h
  PrefilterSettings.h
  LinearRectification.h
  MediumScale.h
  ParallelRectification.h
  PositionalMarch.h
  PositionalRectification.h
  Rectification.h
  RectificationSelection.h
  ReprojectionRectification.h
  ScatteringOracle.h
  ScatteringPhysics.h
  SceneLight.h
  ShaderIncludes.h
  TransmittanceWeights.h
  VolumeTransmittance.h
  LightTransmittanceMap.h
  VolumeVisibility.h)

add_library(pssScatteringCore ${pss_core_sources} ${pss_core_headers})
add_library(PSS::ScatteringCore ALIAS pssScatteringCore)
set_target_properties(pssScatteringCore PROPERTIES
  EXPORT_NAME ScatteringCore
  POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION})
target_compile_features(pssScatteringCore PUBLIC cxx_std_17)
target_include_directories(pssScatteringCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pss/Core>)
target_link_libraries(pssScatteringCore PUBLIC glm::glm)

install(TARGETS pssScatteringCore EXPORT PSS
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${pss_core_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pss/Core)
