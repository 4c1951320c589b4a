# PSS::RenderingScattering: the passes and their GPU code. The GPU-free core (Core/) is a
# plain library that this module links; it holds every formula.
set(classes
  vtkMinMaxScatteringPass
  vtkPrefilterSettings
  vtkPrefilteredScatteringPass
  vtkRayMarchedScatteringPass
  vtkRectifiedMapSettings
  vtkRectifiedScatteringPass
  vtkScatteringCapturePass
  vtkScatteringColorRangePass
  vtkScatteringPass)

# The adapter from VTK's camera and lights to the core, and the tests' read-backs, speak in
# core (GLM) types: C++ only.
set(nowrap_classes
  vtkScatteringGeometry
  vtkScatteringReadBack)
# Helpers of the passes: not wrapped, not installed.
set(private_classes
  vtkLightDepthMap
  vtkScatteringVolumeShadow)
set(private_headers
  vtkMinMaxTrees.h
  vtkPrefilteredLightStages.h
  vtkRectifiedRayBlock.h
  vtkRectifiedStages.h
  vtkScatteringComposite.h
  vtkScatteringDelegateTarget.h
  vtkScatteringFrameBlock.h
  vtkScatteringFrameInput.h
  vtkScatteringGL.h
  vtkScatteringLightPattern.h
  vtkScatteringLightState.h
  vtkScatteringParallel.h
  vtkScatteringPassHost.h
  vtkScatteringRayMarch.h
  vtkScatteringShaderSource.h
  vtkScatteringShadowMaps.h
  vtkScatteringStageHost.h
  vtkScatteringStageTimer.h
  vtkScatteringTransmittanceMap.h
  vtkScatteringUpsampling.h)
set(private_sources
  vtkMinMaxTrees.cxx
  vtkPrefilteredComposite.cxx
  vtkPrefilteredPrefilter.cxx
  vtkRectifiedRay.cxx
  vtkRectifiedShadowMap.cxx
  vtkScatteringComposite.cxx
  vtkScatteringDelegateTarget.cxx
  vtkScatteringFrameInput.cxx
  vtkScatteringGL.cxx
  vtkScatteringLightPattern.cxx
  vtkScatteringLightState.cxx
  vtkScatteringParallel.cxx
  vtkScatteringRayMarch.cxx
  vtkScatteringShaderSource.cxx
  vtkScatteringShadowMaps.cxx
  vtkScatteringStageTimer.cxx
  vtkScatteringTransmittanceMap.cxx
  vtkScatteringUpsampling.cxx)

# Shaders live as files (shaders/*.glsl) and are embedded at build time as C strings named
# after the file (pssPrefilter.comp.glsl -> const char* pssPrefilter).
set(shaders
  shaders/pssBuildMinMax.comp.glsl
  shaders/pssCompositeCommon.glsl
  shaders/pssCompositeMinMax.glsl
  shaders/pssCompositePrefiltered.glsl
  shaders/pssCompositeRayMarched.glsl
  shaders/pssFindSilhouettes.comp.glsl
  shaders/pssFourierBasis.glsl
  shaders/pssLargestColor.comp.glsl
  shaders/pssLightDepth.glsl
  shaders/pssLightPattern.glsl
  shaders/pssMeasureEdges.comp.glsl
  shaders/pssRectifiedDepth.glsl
  shaders/pssRectifiedRay.glsl
  shaders/pssPrefilter.comp.glsl
  shaders/pssRectifyReprojection.comp.glsl
  shaders/pssRectifyPositional.comp.glsl
  shaders/pssScatteringCommon.glsl
  shaders/pssSceneLight.glsl
  shaders/pssShadowMarch.glsl
  shaders/pssShadowFaces.glsl
  shaders/pssViewRay.glsl
  shaders/pssVolumeTransmittance.glsl)
set(shader_sources)
set(shader_headers)
foreach (shader IN LISTS shaders)
  vtk_encode_string(INPUT ${shader} HEADER_OUTPUT header SOURCE_OUTPUT source)
  list(APPEND shader_sources ${source})
  list(APPEND shader_headers ${header})
endforeach ()

vtk_module_add_module(PSS::RenderingScattering
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES ${private_sources} ${shader_sources}
  PRIVATE_HEADERS ${private_headers} ${shader_headers})
vtk_module_link(PSS::RenderingScattering PUBLIC PSS::ScatteringCore)
