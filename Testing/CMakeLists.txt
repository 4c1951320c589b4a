# Test suites: Core/ (GoogleTest, no GL), VTK/ (VTK classes and rendering under a display),
# Install/ (the CMake package), Python/ (the wrapped package, VTK 9.1 only), Plugin/ (ParaView).
add_subdirectory(Core)
add_subdirectory(VTK)
add_subdirectory(Install)
if (PSS_WITH_PARAVIEW)
  add_subdirectory(Plugin)
elseif (PSS_WITH_PYTHON)
  add_subdirectory(Python)
endif ()

# Every doc section the code and the docs cite (`docs/X.md, "Heading"`) exists.
add_test(NAME Tools.DocCitations
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/Docs/check_doc_citations.py ${PROJECT_SOURCE_DIR})

# ./pss refuses a configuration it does not know before it installs or builds anything (it
# would otherwise run every configuration's tests).
foreach (pss_command IN ITEMS "test" "build" "env")
  add_test(NAME Tools.pss.UnknownConfiguration.${pss_command}
    COMMAND ${PROJECT_SOURCE_DIR}/pss ${pss_command} no-such-configuration)
  set_tests_properties(Tools.pss.UnknownConfiguration.${pss_command} PROPERTIES TIMEOUT 30
    PASS_REGULAR_EXPRESSION "unknown configuration 'no-such-configuration' \\(expected one of: vtk9.1 paraview5.11 vtk9.1-osmesa vtk9.1-egl vtk9.1-asan vtk9.1-osmesa-asan\\)")
endforeach ()

# The GPU bundle (./pss gpu-bundle) built, unpacked and its run.sh --smoke run on llvmpipe
# through EGL: in the EGL configuration only, whose VTK the bundle is built against.
if (VTK_OPENGL_HAS_EGL)
  add_test(NAME Tools.GpuBundle
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/Benchmark/gpu/test_bundle.sh ${PROJECT_SOURCE_DIR}
      ${CMAKE_BINARY_DIR}/Testing/Temporary)
  set_tests_properties(Tools.GpuBundle PROPERTIES TIMEOUT 1800 RUN_SERIAL TRUE)
endif ()
