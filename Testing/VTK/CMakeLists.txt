# Tests of the VTK classes and programs. Each executable returns non-zero on failure.
# Rendering ones need a display: ./pss test runs ctest under Xvfb when there is none.
foreach (name TestScatteringGeometry TestScatteringImageMetrics)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE PSS::RenderingScattering PSS::FiltersScattering
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
  add_test(NAME VTK.${name} COMMAND ${name})
endforeach ()

add_executable(TestDemoRendering TestDemoRendering.cxx)
target_link_libraries(TestDemoRendering PRIVATE pssScenes
  VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS TestDemoRendering MODULES VTK::RenderingOpenGL2)
foreach (scene scaffold spheres)
  add_test(NAME Rendering.Scene.${scene} COMMAND TestDemoRendering ${scene})
endforeach ()
# The demo program itself, end to end: it must write its PNG.
add_test(NAME Rendering.DemoWritesPNG
  COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:pss-demo>
    -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/demo-test.png -P ${CMAKE_CURRENT_SOURCE_DIR}/RunDemo.cmake)

# The passes, rendered (under Xvfb): GPU against the core's oracle and against closed forms.
foreach (name TestAdaptiveQuality TestClosedForm TestDensityMedium TestHeightFog TestImageSampleDistance TestMinMaxScattering
    TestPassRobustness TestPrefilterOracle TestRectificationModes TestRectifiedShadowMap
    TestScatteringAccuracy TestTimedMethodChoice TestWindowLifetime)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE pssScenes PSS::RenderingScattering PSS::FiltersScattering
    VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore VTK::CommonDataModel VTK::CommonMath
    VTK::opengl)
  vtk_module_autoinit(TARGETS ${name} MODULES VTK::RenderingOpenGL2)
  if (NOT name MATCHES "TestScatteringAccuracy|TestRectifiedShadowMap|TestMinMaxScattering|TestImageSampleDistance")
    add_test(NAME Rendering.${name} COMMAND ${name})
  endif ()
endforeach ()
# A volume in the scene as the density (vtkOpenGLGPUVolumeRayCastMapper, made directly).
target_link_libraries(TestDensityMedium PRIVATE VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
# vtkCubeSource (an install tree's one include folder once hid the missing module).
target_link_libraries(TestRectificationModes PRIVATE VTK::FiltersSources)
# Bounds on the relative RMSE of the default configuration (M 16) against ray marching, per
# scene: about 1.3 times what was measured (docs/decisions.md). Thin, many occluders carry the
# most high-frequency visibility along the rays, which M = 16 frequencies smooth.
# Stage 1 alone, both rectifications (TestRectifiedShadowMap): the oracle's exact march over
# the GPU's 512^2 rectified map against ray marching; bounds 1.5 times what was measured.
# Around a point light (measured 0.0065, 0.0098, 0.0189):
foreach (case spheres:reprojection:0.002 spheres:linear:0.004 scaffold:reprojection:0.006
    scaffold:linear:0.02 colonnade:reprojection:0.04 colonnade:linear:0.03
    forest:reprojection:0.1 forest:linear:0.115
    spheres:positional:0.01 scaffold:positional:0.015 colonnade:positional:0.03)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 scene)
  list(GET parts 1 mode)
  list(GET parts 2 bound)
  add_test(NAME Rendering.RectifiedMap.${scene}.${mode}
    COMMAND TestRectifiedShadowMap ${scene} ${mode} ${bound})
endforeach ()
# The min-max march on every built-in scene: its tree and image against the core's
# and the oracle's over the same map, and ray marching within the map's resolution: measured
# 0.0013, 0.0035, 0.0269, 0.0659, 0.0019 and 0.0027 (linear), bounds about 1.3 times that.
foreach (case spheres:0.0017 scaffold:0.0046 colonnade:0.035 forest:0.086 plume:0.0025
    spheres:0.0035:linear)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 scene)
  list(GET parts 1 bound)
  list(LENGTH parts n)
  set(mode "")
  set(suffix "")
  if (n GREATER 2)
    list(GET parts 2 mode)
    set(suffix ".${mode}")
  endif ()
  add_test(NAME Rendering.MinMax.${scene}${suffix} COMMAND TestMinMaxScattering ${scene} ${bound} ${mode})
endforeach ()
# ImageSampleDistance 2: the GPU's upsampling against the core's, pixel by pixel
# (measured equal to 6e-9), and its relative RMSE against every pixel's own ray (240x136,
# sigma_t 0.08: the largest of the prefiltered pass's, two lights' and ray marching's measured
# 0.00052, 0.0361, 0.00932), bounds 1.3 times that.
foreach (case spheres:0.0007 forest:0.047 colonnade:0.0121)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 scene)
  list(GET parts 1 bound)
  add_test(NAME Rendering.ImageSampleDistance.${scene} COMMAND TestImageSampleDistance ${scene} ${bound})
endforeach ()
# The Balanced preset (the defaults before the adaptive mode) against ray marching
# (TestScatteringAccuracy): measured 0.0019, 0.0160, 0.0288, 0.0766 with the current
# reconstruction (the paper's: 0.0031, 0.0247, 0.0548, 0.0928); and the adaptive default
# (Fast, Balanced, Accurate, Accurate here): 0.0032, 0.0160, 0.0179, 0.0552. Bounds about 1.3
# times that.
foreach (scene_bound spheres:0.0025:0.0042 scaffold:0.021:0.021 colonnade:0.038:0.024
    forest:0.10:0.072)
  string(REPLACE ":" ";" parts ${scene_bound})
  list(GET parts 0 scene)
  list(GET parts 1 bound)
  list(GET parts 2 adaptive)
  add_test(NAME Rendering.Accuracy.${scene}
    COMMAND TestScatteringAccuracy ${scene} ${bound} --adaptive ${adaptive})
endforeach ()

# Regression images: baselines under Testing/Data/Baseline, looked at before they were
# committed; the image of a failed (or baseline-less) run goes to the build's Testing/Temporary.
add_executable(TestScatteringRegression TestScatteringRegression.cxx)
target_link_libraries(TestScatteringRegression PRIVATE pssScenes PSS::RenderingScattering
  PSS::FiltersScattering VTK::IOImage VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore
  VTK::CommonDataModel VTK::TestingRendering)
vtk_module_autoinit(TARGETS TestScatteringRegression MODULES VTK::RenderingOpenGL2)
target_compile_definitions(TestScatteringRegression PRIVATE
  PSS_TEST_DATA="${PROJECT_SOURCE_DIR}/Testing/Data")
set(pss_baselines ${PROJECT_SOURCE_DIR}/Testing/Data/Baseline)
set(pss_test_temp ${CMAKE_BINARY_DIR}/Testing/Temporary)
file(MAKE_DIRECTORY ${pss_test_temp})
foreach (case scaffold spheres colonnade forest spheres-raymarch chain spheres-spot spheres-point
    spheres-gobo plume plume-volume)
  add_test(NAME Rendering.Regression.${case}
    COMMAND TestScatteringRegression ${case} -V ${pss_baselines}/TestScatteringRegression-${case}.png
      -T ${pss_test_temp})
endforeach ()

# Image files through OpenImageIO, and the render CLI end to end.
find_package(PkgConfig REQUIRED)
pkg_check_modules(pss_test_oiio REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
add_executable(TestScatteringImageIO TestScatteringImageIO.cxx)
target_link_libraries(TestScatteringImageIO PRIVATE PSS::FiltersScattering VTK::CommonCore
  VTK::CommonDataModel PkgConfig::pss_test_oiio)
add_test(NAME VTK.TestScatteringImageIO COMMAND TestScatteringImageIO ${pss_test_temp})
if (PSS_SANITIZE)
  # These open no OpenGL context: their leaks are checked too (docs/environment.md).
  set_tests_properties(VTK.TestScatteringGeometry VTK.TestScatteringImageMetrics
    VTK.TestScatteringImageIO PROPERTIES ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=1")
  # The sanitizers' sweep of pss-render over the benchmark's configurations.
  add_test(NAME Sanitizers.RenderSweep
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/Testing/Sanitizers/sweep_render.py
      $<TARGET_FILE:pss-render> ${pss_test_temp}/sweep)
  set_tests_properties(Sanitizers.RenderSweep PROPERTIES TIMEOUT 3000)
endif ()
add_test(NAME Rendering.RenderCLI
  COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:pss-render> -DWORKDIR=${pss_test_temp}
    -DDATA=${PROJECT_SOURCE_DIR}/Data -DPYTHON=${Python3_EXECUTABLE}
    -DCOMPARE=$<TARGET_FILE:pss-compare> -P ${CMAKE_CURRENT_SOURCE_DIR}/RunRenderCLI.cmake)

# A user's file is the user's scene: a z-up mesh with the user's camera and light renders as its
# y-up twin does; a staged floor never stands between a given light and the data.
add_test(NAME Rendering.RenderCLI.UserStaging
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/user_staging.py $<TARGET_FILE:pss-render>
    $<TARGET_FILE:pss-compare> ${pss_test_temp}/user-staging)

# Every input tried: pss-render under seeded random flags (valid, at and past each range,
# malformed): no crash, hang or non-finite pixel, each refusal one message (PSS_FUZZ_CASES for
# a longer run).
add_test(NAME Rendering.RenderCLI.Fuzz
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_render.py $<TARGET_FILE:pss-render>
    ${pss_test_temp}/fuzz)
set_tests_properties(Rendering.RenderCLI.Fuzz PROPERTIES TIMEOUT 1200)

add_test(NAME Rendering.RenderCLI.Extremes
  COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:pss-render> -DWORKDIR=${pss_test_temp}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunRenderExtremes.cmake)

# A VTK built for EGL (vtk9.1-egl): the device VTK_DEFAULT_EGL_DEVICE_INDEX names renders; an
# index out of range and a machine with no EGL device (glvnd pointed at no vendor library) are
# refused with one message each, where VTK 9.1's window would crash.
if (VTK_OPENGL_HAS_EGL)
  foreach (case IN ITEMS "Device0@0@wrote .*egl-Device0.png"
      "DeviceIndex@7@error: VTK_DEFAULT_EGL_DEVICE_INDEX=7: there (is|are) [0-9]+ EGL device"
      "NoDevice@0@error: no EGL device")
    string(REPLACE "@" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 index)
    list(GET parts 2 expected)
    set(vendors "")
    if (name STREQUAL "NoDevice")
      set(vendors "__EGL_VENDOR_LIBRARY_FILENAMES=${pss_test_temp}/no-such-vendor.json")
    endif ()
    add_test(NAME Rendering.EGL.${name}
      COMMAND ${CMAKE_COMMAND} -E env VTK_DEFAULT_EGL_DEVICE_INDEX=${index} ${vendors}
        $<TARGET_FILE:pss-render> --scene spheres --size 64x36 --output ${pss_test_temp}/egl-${name}.png)
    set_tests_properties(Rendering.EGL.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}"
      TIMEOUT 60)
  endforeach ()
endif ()

# Parallel projection: bounds on the defaults' relative RMSE against ray marching,
# about 1.3 times what was measured (0.0080, 0.0135, 0.0339, 0.0371): a parallel camera keeps
# the paper's reconstruction (vtkPrefilteredScatteringPass::GetReconstruction).
foreach (case "spheres;0.0105" "scaffold;0.018" "colonnade;0.045" "forest;0.05")
  list(GET case 0 scene)
  list(GET case 1 bound)
  add_test(NAME Rendering.Accuracy.${scene}.parallel COMMAND TestScatteringAccuracy ${scene} ${bound} parallel)
endforeach ()

# The extremes and bad input: every case finite, no GL error, the expected
# messages once, and within its bound of the ray-marched reference (TestExtremeFrames.cxx).
add_executable(TestExtremeFrames TestExtremeFrames.cxx)
target_link_libraries(TestExtremeFrames PRIVATE pssScenes PSS::RenderingScattering
  PSS::FiltersScattering VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore
  VTK::CommonDataModel VTK::CommonMath VTK::opengl)
vtk_module_autoinit(TARGETS TestExtremeFrames MODULES VTK::RenderingOpenGL2)
foreach (case default extinction-0 extinction-1e-9 extinction-opaque albedo-0 albedo-1
    anisotropy-backward anisotropy-forward scale-1e-06 scale-0.001 scale-1000 scale-1e+06
    near-far-1e-7 light-0-deg-from-view light-0.01-deg-from-view light-179.99-deg-from-view
    light-180-deg-from-view light-30-deg-from-view camera-inside-occluder camera-under-ground
    m64-8bit window-1x1 window-3x2 window-161x97 window-over-max-texture map-over-max-texture
    no-compute-shaders nan-parameters negative-parameters no-light headlight-only light-off
    no-shadow-casters empty-renderer)
  add_test(NAME Rendering.Extremes.${case} COMMAND TestExtremeFrames ${case})
endforeach ()
set_tests_properties(Rendering.Extremes.window-over-max-texture PROPERTIES
  ENVIRONMENT PSS_SIMULATE_MAX_TEXTURE_SIZE=128)
set_tests_properties(Rendering.Extremes.map-over-max-texture PROPERTIES
  ENVIRONMENT PSS_SIMULATE_MAX_TEXTURE_SIZE=256)
set_tests_properties(Rendering.Extremes.no-compute-shaders PROPERTIES
  ENVIRONMENT PSS_SIMULATE_GL_VERSION=4.1)

# 1,000 frames in one process: no GL error, no leak of GL objects or memory (TestSoak.cxx).
add_executable(TestSoak TestSoak.cxx)
target_link_libraries(TestSoak PRIVATE pssScenes PSS::RenderingScattering PSS::FiltersScattering
  VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore VTK::CommonDataModel VTK::CommonMath
  VTK::opengl)
vtk_module_autoinit(TARGETS TestSoak MODULES VTK::RenderingOpenGL2)
add_test(NAME Rendering.Soak COMMAND TestSoak 1000)

# VTK's positional lights in the ray-marched pass: against the core's exact
# quadrature where unshadowed, shadows from the cube faces, the prefiltered pass's fallback.
# Bounds about 1.5 times what was measured (TestPositionalLights.cxx).
add_executable(TestPositionalLights TestPositionalLights.cxx)
target_link_libraries(TestPositionalLights PRIVATE pssScenes PSS::RenderingScattering
  PSS::FiltersScattering VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore
  VTK::CommonDataModel VTK::CommonMath VTK::opengl)
vtk_module_autoinit(TARGETS TestPositionalLights MODULES VTK::RenderingOpenGL2)
# Ray marching (equi-angular, 1024 steps) against the core, measured 0.00003 (a 30-degree
# spot), 0.00002 (VTK's default attenuation (1, 0, 0), as ParaView's Light Inspector makes
# it), below 0.00001 for an 80-degree spot, a point light and one whose peak is 0.03 wide
# (point-near); bounds there at 0.0001. The prefiltered pass at its defaults against 4096
# steps: 0.0051, 0.0042, 0.0078, 0.045, 0.0031 in the order below.
foreach (case spot:0.0001:0.0077 wide-spot:0.0001:0.0063 point:0.0001:0.012
    point-unattenuated:0.0001:0.068 point-near:0.0001:0.0046)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 light)
  list(GET parts 1 bound)
  list(GET parts 2 prefiltered)
  add_test(NAME Rendering.PositionalLight.${light}
    COMMAND TestPositionalLights ${light} ${bound} ${prefiltered})
endforeach ()

# Light patterns (gobos): both passes against the core where unshadowed, the
# prefiltered pass against ray marching over the spheres (TestLightPatterns.cxx). Measured:
# unshadowed, ray marching 0.00003 and 0.0095 (the spot's hard cone edge), the prefiltered
# pass 0.011 and 0.0031; shadowed, the prefiltered pass 0.0124 and 0.042. Bounds about 1.5
# times those.
add_executable(TestLightPatterns TestLightPatterns.cxx)
target_link_libraries(TestLightPatterns PRIVATE pssScenes PSS::RenderingScattering
  PSS::FiltersScattering VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore
  VTK::CommonDataModel VTK::CommonMath VTK::FiltersSources VTK::opengl)
vtk_module_autoinit(TARGETS TestLightPatterns MODULES VTK::RenderingOpenGL2)
foreach (case directional:0.017:0.019 spot:0.015:0.063)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 light)
  list(GET parts 1 bound)
  list(GET parts 2 prefiltered)
  add_test(NAME Rendering.LightPattern.${light}
    COMMAND TestLightPatterns ${light} ${bound} ${prefiltered})
endforeach ()

# Several lights at once: contributions add, a light that is off costs nothing, a
# warning beyond MAXIMUM_NUMBER_OF_LIGHTS (TestSeveralLights.cxx).
add_executable(TestSeveralLights TestSeveralLights.cxx)
target_link_libraries(TestSeveralLights PRIVATE pssScenes PSS::RenderingScattering
  PSS::FiltersScattering VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore
  VTK::CommonDataModel VTK::CommonMath VTK::opengl)
vtk_module_autoinit(TARGETS TestSeveralLights MODULES VTK::RenderingOpenGL2)
add_test(NAME Rendering.SeveralLights COMMAND TestSeveralLights)

# Scenes a user brings, at the pass's defaults: scales, volumes, translucency,
# points, lines and labels, viewports and tiled screenshots.
add_executable(TestUserScenes TestUserScenes.cxx)
target_link_libraries(TestUserScenes PRIVATE pssScenes PSS::RenderingScattering PSS::FiltersScattering
  VTK::CommonComputationalGeometry VTK::FiltersSources VTK::ImagingCore VTK::IOImage
  VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::RenderingCore
  VTK::RenderingFreeType VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::CommonTransforms
  VTK::opengl)
vtk_module_autoinit(TARGETS TestUserScenes
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingFreeType)
foreach (case scale volume translucent viewports tiles)
  add_test(NAME Rendering.UserScene.${case}
    COMMAND TestUserScenes ${case} ${pss_baselines} ${pss_test_temp})
endforeach ()

# The OpenVDB reader: the test writes its grids through OpenVDB's API.
add_executable(TestOpenVDBReader TestOpenVDBReader.cxx)
target_include_directories(TestOpenVDBReader PRIVATE ${PSS_OPENVDB_INCLUDE_DIR})
target_link_libraries(TestOpenVDBReader PRIVATE PSS::IOOpenVDB VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel ${PSS_OPENVDB_LIBRARIES})
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/openvdb-scratch)
add_test(NAME IO.OpenVDBReader COMMAND TestOpenVDBReader ${CMAKE_CURRENT_BINARY_DIR}/openvdb-scratch)
# Data/plume.vdb is what its generator writes: the same grid, voxel for voxel.
add_test(NAME Data.PlumeGenerator
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:pss-generate-plume>
    -DREADER_TEST=$<TARGET_FILE:TestOpenVDBReader> -DCOMMITTED=${PROJECT_SOURCE_DIR}/Data/plume.vdb
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/openvdb-scratch/plume-generated.vdb
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunPlumeGenerator.cmake)

# Volumes cast shafts: the plume as a volume against its isosurface.
add_executable(TestVolumeShadows TestVolumeShadows.cxx)
target_link_libraries(TestVolumeShadows PRIVATE pssScenes PSS::RenderingScattering
  PSS::FiltersScattering PSS::IOOpenVDB VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath VTK::opengl)
vtk_module_autoinit(TARGETS TestVolumeShadows MODULES VTK::RenderingOpenGL2)
# Measured 0.0009 and 0.0025 of the shadow signal: the caster is the isosurface's surface (the
# transfer function crosses 1/2 at the iso); the small rest is not analysed further.
foreach (case prefiltered:0.002 raymarch:0.005)
  string(REPLACE ":" ";" pair ${case})
  list(GET pair 0 method)
  list(GET pair 1 bound)
  add_test(NAME Rendering.VolumeShadows.${method} COMMAND TestVolumeShadows ${method} ${bound})
endforeach ()

# Graded volume shadows: a slab of constant opacity against exp(-sigma d).
add_executable(TestGradedVolumeShadows TestGradedVolumeShadows.cxx)
target_link_libraries(TestGradedVolumeShadows PRIVATE pssScenes PSS::RenderingScattering
  PSS::FiltersScattering  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingCore VTK::RenderingVolume
  VTK::FiltersSources VTK::CommonCore VTK::CommonDataModel VTK::opengl)
vtk_module_autoinit(TARGETS TestGradedVolumeShadows MODULES VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)
add_test(NAME Rendering.GradedVolumeShadows COMMAND TestGradedVolumeShadows)

# The prefiltered pass's graded volume shadows against ray marching with them, at M 16 and
# M 32: bounds on the RMSE over the volume's shadow (measured at M 16 / 32: the sphere 0.199 /
# 0.104, the plume 0.117 / 0.073, the thin plume 0.114 / 0.069; docs/accuracy.md), and its
# stage 2 against the core's graded texels (oracle).
add_executable(TestGradedVolumeAccuracy TestGradedVolumeAccuracy.cxx)
target_link_libraries(TestGradedVolumeAccuracy PRIVATE pssScenes PSS::RenderingScattering
  PSS::FiltersScattering VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingCore
  VTK::RenderingVolume VTK::FiltersSources VTK::CommonCore VTK::CommonDataModel VTK::opengl)
vtk_module_autoinit(TARGETS TestGradedVolumeAccuracy MODULES VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)
foreach (case IN ITEMS "sphere 0.25 0.13" "plume 0.15 0.1" "thinplume 0.15 0.09" "oracle")
  string(REPLACE " " ";" args "${case}")
  list(GET args 0 name)
  add_test(NAME Rendering.GradedAccuracy.${name} COMMAND TestGradedVolumeAccuracy ${args})
endforeach ()

# Accuracy where the paper is weak, through pss-render and pss-compare against ray
# marching at 2048 steps (Testing/Benchmark/pss_accuracy.py; "shadow" is the error over the
# shadow signal). Measured at 320x180 (docs/accuracy.md):
#  - the light 1 and 10 degrees off the view, in front and behind: default at most 0.189,
#    Accurate at most 0.121 (the bounds asked for: 0.3 and 0.15); without the epipole disc 10 degrees
#    behind 0.260 against 0.189;
#  - a thick medium (sigma_t D = 7): every preset at most 0.181, in one lookup 0.720;
#  - the presets ordered Fast >= Balanced >= Accurate on the built-in scenes and both epipole
#    views.
set(pss_accuracy ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/Testing/Benchmark/pss_accuracy.py
  --bin $<TARGET_FILE_DIR:pss-render>)
add_test(NAME Rendering.Accuracy.epipole COMMAND ${pss_accuracy} --out ${pss_test_temp}/accuracy-epipole
  --cases front-1,front-10,behind-1,behind-10 --configs default,accurate,no-disc
  --bound front-1:default:0.3 --bound front-10:default:0.3 --bound behind-1:default:0.3
  --bound behind-10:default:0.3 --bound front-1:accurate:0.15 --bound front-10:accurate:0.15
  --bound behind-1:accurate:0.15 --bound behind-10:accurate:0.15
  --worse behind-10:no-disc:default:1.2)
add_test(NAME Rendering.Accuracy.thick COMMAND ${pss_accuracy} --out ${pss_test_temp}/accuracy-thick
  --cases thick-front --configs default,fast,accurate,no-pieces
  --bound thick-front:default:0.25 --bound thick-front:fast:0.25 --bound thick-front:accurate:0.25
  --worse thick-front:no-pieces:default:3)
add_test(NAME Rendering.Accuracy.presets COMMAND ${pss_accuracy} --out ${pss_test_temp}/accuracy-presets
  --cases spheres,scaffold,colonnade,forest,plume,front-3,behind-3 --configs fast,balanced,accurate
  --ordered fast,balanced,accurate)
# Scenes nobody tuned the method for, at 640x360 (docs/accuracy.md,
# "Scenes nobody tuned: a scan and a grazing floor"):
#  - the Stanford bunny (glmark2-data's scan) over the staged floor: the default within 1% of
#    ray marching (measured 0.37%), and with the light behind the camera (1 and 10 degrees
#    below the view) Accurate at most 0.15 of the shadow signal (measured 0.100 and 0.066);
#  - a cone and a sphere on a floor of one quad seen at a grazing angle: the min-max march
#    within 0.1% over either map (measured 0.04% over the reprojection, 0.03% over the linear
#    map; 0.12% and 0.21%, in bands and rings, when each ray read its nearest row and tested
#    the receiver's own column unbiased).
add_test(NAME Rendering.Accuracy.scans COMMAND ${pss_accuracy} --out ${pss_test_temp}/accuracy-scans
  --size 640x360 --cases bunny,bunny-behind-1,bunny-behind --configs default,fast,balanced,accurate
  --bound-rel bunny:default:0.01 --bound bunny-behind-1:accurate:0.15
  --bound bunny-behind:accurate:0.15 --ordered fast,balanced,accurate)
add_test(NAME Rendering.Accuracy.grazing COMMAND ${pss_accuracy} --out ${pss_test_temp}/accuracy-grazing
  --size 640x360 --cases grazing --configs minmax-reprojection,minmax-linear
  --bound-rel grazing:minmax-reprojection:0.001 --bound-rel grazing:minmax-linear:0.001)
set_tests_properties(Rendering.Accuracy.epipole Rendering.Accuracy.thick Rendering.Accuracy.presets
  Rendering.Accuracy.scans Rendering.Accuracy.grazing PROPERTIES TIMEOUT 600)
