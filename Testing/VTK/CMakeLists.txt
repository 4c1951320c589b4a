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
foreach (name TestClosedForm)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE pssScenes PSS::RenderingScattering PSS::FiltersScattering
    VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore VTK::CommonDataModel VTK::opengl)
  vtk_module_autoinit(TARGETS ${name} MODULES VTK::RenderingOpenGL2)
  add_test(NAME Rendering.${name} COMMAND ${name})
endforeach ()
