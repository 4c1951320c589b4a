paraview_add_plugin(LightScattering
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES PSS::LightScatteringView PSS::IOOpenVDB
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Views/vtk.module"
    "${PROJECT_SOURCE_DIR}/Filters/OpenVDB/vtk.module"
  XML_DOCUMENTATION OFF)
