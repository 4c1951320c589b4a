# PSS::RenderingScattering: the passes and their GPU code. The GPU-free core (Core/) is a
# plain library that this module links; it holds every formula.
# The folders follow the architecture (docs/architecture.md):
#   Passes/       the wrapped classes a user creates and sets (installed headers)
#   Frame/        one frame's input, its stage timer, the lights' states and the composite
#   Stages/       the stage objects every method shares: shadow maps, ray march, volumes, pattern
#   Rectified/    stage 1 of the rectified methods: the rectified shadow map and its ray block
#   Prefiltered/  stages 2 and 3 of the prefiltered method: the filtered basis and its composite
#   MinMax/       stage 2 of the min-max march: the trees over the rectified rows
#   GL/           OpenGL objects and the programs' sources
#   shaders/      the GLSL: common/ (helpers, each formula once), stages/, composite/
set(classes
  Passes/vtkMinMaxScatteringPass
  Passes/vtkPrefilterSettings
  Passes/vtkPrefilteredScatteringPass
  Passes/vtkRayMarchedScatteringPass
  Passes/vtkRectifiedMapSettings
  Passes/vtkRectifiedScatteringPass
  Passes/vtkScatteringCapturePass
  Passes/vtkScatteringColorRangePass
  Passes/vtkScatteringFrameReport
  Passes/vtkScatteringMedium
  Passes/vtkScatteringPass)

# The adapter from VTK's camera and lights to the core, and the tests' read-backs, speak in
# core (GLM) types: C++ only.
set(nowrap_classes
  Passes/vtkScatteringGeometry
  Passes/vtkScatteringReadBack)
# Helpers of the passes: not wrapped, not installed.
set(private_classes
  Stages/vtkLightDepthMap
  Stages/vtkScatteringVolumeShadow)
set(private_headers
  Frame/Composite.h
  Frame/DelegateTarget.h
  Frame/FrameBlock.h
  Frame/FrameInput.h
  Frame/LightMethod.h
  Frame/LightState.h
  Frame/MethodState.h
  Frame/Parameter.h
  Frame/Parallel.h
  Frame/PassHost.h
  Frame/StageHost.h
  Frame/StageTimer.h
  Frame/Upsampling.h
  GL/GLObjects.h
  GL/ShaderSource.h
  MinMax/MinMaxTrees.h
  Prefiltered/PrefilteredLightStages.h
  Rectified/RectifiedRayBlock.h
  Rectified/RectifiedStages.h
  Stages/DensityTexture.h
  Stages/LightPatternTexture.h
  Stages/RayMarch.h
  Stages/ShadowMaps.h
  Stages/TransmittanceMap.h)
set(private_sources
  Frame/Composite.cxx
  Frame/DelegateTarget.cxx
  Frame/FrameInput.cxx
  Frame/LightState.cxx
  Frame/Parallel.cxx
  Frame/StageTimer.cxx
  Frame/Upsampling.cxx
  GL/GLObjects.cxx
  GL/ShaderSource.cxx
  MinMax/MinMaxTrees.cxx
  Prefiltered/Prefilter.cxx
  Prefiltered/PrefilteredComposite.cxx
  Rectified/RectifiedRay.cxx
  Rectified/RectifiedShadowMap.cxx
  Stages/DensityTexture.cxx
  Stages/LightPatternTexture.cxx
  Stages/RayMarch.cxx
  Stages/ShadowMaps.cxx
  Stages/TransmittanceMap.cxx)

# Shaders live as files (shaders/*/*.glsl) and are embedded at build time as C strings named
# after the file (pssPrefilter.comp.glsl -> const char* pssPrefilter).
set(shaders
  shaders/common/pssFourierBasis.glsl
  shaders/common/pssLightDepth.glsl
  shaders/common/pssLightPattern.glsl
  shaders/common/pssMedium.glsl
  shaders/common/pssRectifiedDepth.glsl
  shaders/common/pssRectifiedRay.glsl
  shaders/common/pssRectifiedTexel.glsl
  shaders/common/pssScatteringCommon.glsl
  shaders/common/pssSceneLight.glsl
  shaders/common/pssShadowFaces.glsl
  shaders/common/pssShadowMarch.glsl
  shaders/common/pssViewRay.glsl
  shaders/common/pssVolumeTransmittance.glsl
  shaders/composite/pssCompositeCommon.glsl
  shaders/composite/pssCompositeMinMax.glsl
  shaders/composite/pssCompositePrefiltered.glsl
  shaders/composite/pssCompositeRayMarched.glsl
  shaders/composite/pssFindSilhouettes.comp.glsl
  shaders/composite/pssLargestColor.comp.glsl
  shaders/stages/pssBuildMinMax.comp.glsl
  shaders/stages/pssMeasureEdges.comp.glsl
  shaders/stages/pssPrefilter.comp.glsl
  shaders/stages/pssRectifyPositional.comp.glsl
  shaders/stages/pssRectifyReprojection.comp.glsl)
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
# The public headers by their names (as installed); the private ones by their folder.
vtk_module_include(PSS::RenderingScattering
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Passes>"
  PRIVATE "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
