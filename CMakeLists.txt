cmake_minimum_required(VERSION 3.16)
# C as well as CXX: VTK's CMake package with Debian's MPI build needs it (docs/environment.md).
project(PrefilteredScattering VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(BUILD_SHARED_LIBS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Rendering tests must not be Debug: VTK's test driver then enables floating-point traps and
  # Mesa llvmpipe dies with SIGFPE creating the context (docs/environment.md).
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})

option(PSS_WITH_PARAVIEW "Build against ParaView 5.11's VTK (and the ParaView plugin)" OFF)
option(BUILD_TESTING "Build the tests" ON)
# The Python package needs a VTK wrapped for Python (Debian's is; the OSMesa VTK of the
# vtk9.1-osmesa configuration is not).
option(PSS_WITH_PYTHON "Wrap the modules for Python (VTK 9.1 only)" ON)
# Both on but for the GPU bundle (./pss gpu-bundle), whose pss-render must travel light:
# Debian's OpenImageIO brings 300 libraries (ffmpeg, GDAL, OpenCV), OpenVDB 57 MB. Off, images
# are PNG only (through VTK's own reader and writer), there is no image comparison
# (vtkScatteringImageMetrics, pss-compare) and no .vdb scene; the tests need both.
option(PSS_WITH_OPENIMAGEIO "Image files (PNG, EXR, HDR) and comparisons through OpenImageIO" ON)
option(PSS_WITH_OPENVDB "The OpenVDB reader and .vdb scenes" ON)
if (BUILD_TESTING AND NOT (PSS_WITH_OPENIMAGEIO AND PSS_WITH_OPENVDB))
  message(FATAL_ERROR "the tests need PSS_WITH_OPENIMAGEIO and PSS_WITH_OPENVDB (or BUILD_TESTING OFF)")
endif ()
if (NOT PSS_WITH_OPENVDB AND (PSS_WITH_PYTHON OR PSS_WITH_PARAVIEW))
  # The Python package and the plugin hold the OpenVDB reader.
  message(FATAL_ERROR "PSS_WITH_OPENVDB OFF needs PSS_WITH_PYTHON and PSS_WITH_PARAVIEW OFF")
endif ()
include(CTest)

# The sanitized configuration (./pss test asan): the project's own libraries, programs and
# tests under AddressSanitizer and UndefinedBehaviorSanitizer, VTK and the other dependencies
# as they are. The run-time options and suppressions are Testing/Sanitizers' (./pss env asan).
option(PSS_SANITIZE "Build the project with -fsanitize=address,undefined" OFF)
if (PSS_SANITIZE)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "PSS_SANITIZE needs GCC or Clang")
  endif ()
  if (PSS_WITH_PYTHON OR PSS_WITH_PARAVIEW)
    # A sanitized library loaded into an unsanitized python3 or ParaView needs the runtime
    # preloaded into that process; the configuration tests the C++ side alone.
    message(FATAL_ERROR "PSS_SANITIZE needs PSS_WITH_PYTHON and PSS_WITH_PARAVIEW OFF")
  endif ()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  # The core's own sanitized test executable would repeat what the whole build now is.
  set(PSS_SANITIZE_CORE_TESTS OFF CACHE BOOL "" FORCE)
endif ()

find_package(glm REQUIRED)

# The GPU-free core first: it needs neither VTK nor GL.
add_subdirectory(Rendering/Core)

# The VTK modules the project uses (the modules' vtk.module files, the examples, the tests).
set(pss_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersGeometry FiltersSources
  IOGeometry IOImage IOLegacy IOPLY IOXML ParallelCore
  CommonComputationalGeometry ImagingCore RenderingCore RenderingOpenGL2
  RenderingFreeType RenderingVolume RenderingVolumeOpenGL2 TestingRendering)

if (PSS_WITH_PARAVIEW)
  # Order matters: ParaView's package wants Python found first, and RemotingViews keeps it
  # from requiring Qt (docs/environment.md).
  find_package(Python3 COMPONENTS Interpreter Development)
  find_package(ParaView REQUIRED COMPONENTS RemotingViews)
  find_package(VTK REQUIRED COMPONENTS ${pss_vtk_components})
  set(pss_vtk_flavour "ParaView ${ParaView_VERSION}")
else ()
  # Name the components: a bare find_package(VTK) pulls in every module's dependencies, Qt too.
  find_package(VTK 9.1 REQUIRED COMPONENTS ${pss_vtk_components})
  set(pss_vtk_flavour "VTK ${VTK_VERSION}")
endif ()
message(STATUS "PrefilteredScattering: building against ${pss_vtk_flavour}")

# OpenVDB, for the reader (Filters/OpenVDB), the data generator and the reader's test.
# Debian's OpenVDB 10 ships a FindOpenVDB.cmake that requires libboost-iostreams-dev for a
# feature (delayed loading through memory-mapped files) the project does not use: link the
# library directly. Its headers use Imath's half, whose symbols must be linked too, and TBB.
if (PSS_WITH_OPENVDB)
  find_path(PSS_OPENVDB_INCLUDE_DIR openvdb/openvdb.h REQUIRED)
  find_library(PSS_OPENVDB_LIBRARY openvdb REQUIRED)
  find_library(PSS_IMATH_LIBRARY NAMES Imath-3_1 Imath REQUIRED)
  find_package(TBB REQUIRED)
  set(PSS_OPENVDB_LIBRARIES ${PSS_OPENVDB_LIBRARY} ${PSS_IMATH_LIBRARY} TBB::tbb)
endif ()

set(pss_cmake_destination ${CMAKE_INSTALL_LIBDIR}/cmake/PrefilteredScattering)
# The OpenVDB reader (PSS::IOOpenVDB) is a module of ours too; in the ParaView configuration
# the plugin builds it instead, so that ParaView wraps it for client-server and registers its
# reader proxy (Plugin/LightScattering/CMakeLists.txt).
set(pss_module_files
  ${CMAKE_CURRENT_SOURCE_DIR}/Rendering/vtk.module
  ${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module)
set(pss_requested_modules PSS::RenderingScattering PSS::FiltersScattering)
if (NOT PSS_WITH_PARAVIEW AND PSS_WITH_OPENVDB)
  list(APPEND pss_module_files ${CMAKE_CURRENT_SOURCE_DIR}/Filters/OpenVDB/vtk.module)
  list(APPEND pss_requested_modules PSS::IOOpenVDB)
endif ()
vtk_module_scan(
  MODULE_FILES ${pss_module_files}
  REQUEST_MODULES ${pss_requested_modules}
  PROVIDES_MODULES pss_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${pss_modules}
  PACKAGE PrefilteredScattering
  INSTALL_EXPORT PSS
  TARGET_NAMESPACE PSS
  HEADERS_DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pss
  CMAKE_DESTINATION ${pss_cmake_destination}
  TEST_DIRECTORY_NAME NONE)

# Python: a package "prefilteredscattering" of our wrapped modules, against Debian's VTK 9.1
# and python3-vtk9 (in ParaView the plugin's classes are reached through proxies instead).
if (NOT PSS_WITH_PARAVIEW AND NOT PSS_WITH_PYTHON)
  # The tests' scripts (the accuracy study, the CLI's checks) need the interpreter alone.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
elseif (NOT PSS_WITH_PARAVIEW)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
  vtk_module_python_default_destination(pss_python_destination)
  vtk_module_wrap_python(
    MODULES ${pss_modules}
    TARGET PSS::Python
    PYTHON_PACKAGE prefilteredscattering
    MODULE_DESTINATION ${pss_python_destination}
    CMAKE_DESTINATION ${pss_cmake_destination}
    LIBRARY_DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INSTALL_HEADERS OFF
    INSTALL_EXPORT PSSPython
    BUILD_STATIC OFF)
  # The package's __init__ gathers the modules: from prefilteredscattering import vtk...
  set(pss_python_dir ${CMAKE_BINARY_DIR}/${pss_python_destination}/prefilteredscattering)
  configure_file(Wrapping/Python/__init__.py ${pss_python_dir}/__init__.py COPYONLY)
  install(FILES Wrapping/Python/__init__.py
    DESTINATION ${pss_python_destination}/prefilteredscattering)
  set(PSS_PYTHONPATH ${CMAKE_BINARY_DIR}/${pss_python_destination})
endif ()

add_subdirectory(Examples)
if (PSS_WITH_PARAVIEW)
  add_subdirectory(Plugin)
endif ()
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

# The CMake package: find_package(PrefilteredScattering) in another project.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/PrefilteredScatteringConfig.cmake.in
  ${CMAKE_BINARY_DIR}/PrefilteredScatteringConfig.cmake
  INSTALL_DESTINATION ${pss_cmake_destination})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/PrefilteredScatteringConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_BINARY_DIR}/PrefilteredScatteringConfig.cmake
  ${CMAKE_BINARY_DIR}/PrefilteredScatteringConfigVersion.cmake
  DESTINATION ${pss_cmake_destination})
