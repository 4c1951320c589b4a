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
