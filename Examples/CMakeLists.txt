# Built-in scenes (a small library the demo, the render CLI and the tests share) and programs.
set(pss_data_dir "${PROJECT_SOURCE_DIR}/Data")

add_library(pssScenes STATIC Scenes/pssScenes.cxx Scenes/pssScenes.h)
set_target_properties(pssScenes PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(pssScenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Scenes)
target_compile_definitions(pssScenes PRIVATE PSS_DATA_DIR="${pss_data_dir}")
target_link_libraries(pssScenes PUBLIC
  VTK::CommonCore VTK::RenderingCore
  PRIVATE glm::glm VTK::FiltersCore VTK::FiltersSources VTK::IOLegacy VTK::IOXML VTK::CommonDataModel
    VTK::CommonExecutionModel VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
if (PSS_WITH_OPENVDB)
  target_link_libraries(pssScenes PRIVATE PSS::IOOpenVDB)
  target_compile_definitions(pssScenes PRIVATE PSS_WITH_OPENVDB)
endif ()

add_executable(pss-demo Demo/pss-demo.cxx)
target_link_libraries(pss-demo PRIVATE pssScenes PSS::RenderingScattering
  VTK::RenderingOpenGL2 VTK::IOImage VTK::RenderingCore VTK::CommonCore)
vtk_module_autoinit(TARGETS pss-demo MODULES VTK::RenderingOpenGL2)

add_executable(pss-render Render/pss-render.cxx Render/pssRenderFlags.cxx Render/pssRenderScene.cxx
  Render/pssRenderDisplay.cxx Render/pssRenderTiming.cxx)
target_link_libraries(pss-render PRIVATE pssScenes PSS::RenderingScattering PSS::FiltersScattering
  VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore VTK::CommonDataModel
  VTK::FiltersGeometry VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::opengl)
if (VTK_OPENGL_HAS_EGL)
  # A VTK built for EGL (vtk9.1-egl): pss-render checks its device first (pssRenderDisplay).
  find_package(OpenGL REQUIRED COMPONENTS EGL)
  target_link_libraries(pss-render PRIVATE OpenGL::EGL)
  target_compile_definitions(pss-render PRIVATE PSS_WITH_EGL)
endif ()
vtk_module_autoinit(TARGETS pss-render MODULES VTK::RenderingOpenGL2)

if (PSS_WITH_OPENIMAGEIO)
  add_executable(pss-compare Compare/pss-compare.cxx)
  target_link_libraries(pss-compare PRIVATE PSS::FiltersScattering VTK::CommonCore VTK::CommonDataModel)
endif ()

if (PSS_WITH_OPENVDB)
  # The generator of Data/plume.vdb (through OpenVDB's API; Data.PlumeGenerator checks the file).
  add_executable(pss-generate-plume ${PROJECT_SOURCE_DIR}/Data/generate_plume.cxx)
  target_include_directories(pss-generate-plume PRIVATE ${PSS_OPENVDB_INCLUDE_DIR})
  target_link_libraries(pss-generate-plume PRIVATE ${PSS_OPENVDB_LIBRARIES})
endif ()
