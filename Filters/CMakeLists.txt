# PSS::FiltersScattering: data and image helpers. Image comparison goes through OpenImageIO.
# Through pkg-config: Debian's OpenImageIOConfig.cmake names /usr/include/opencv4 in its
# interface, so loading it would drag in OpenCV's headers that OpenImageIO's API never needs.
if (PSS_WITH_OPENIMAGEIO)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(pss_oiio REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
  vtk_module_add_module(PSS::FiltersScattering
    CLASSES vtkScatteringImageIO vtkScatteringImageMetrics)
  vtk_module_link(PSS::FiltersScattering PRIVATE PkgConfig::pss_oiio)
  vtk_module_definitions(PSS::FiltersScattering PRIVATE PSS_WITH_OPENIMAGEIO)
else ()
  # PNG only, through VTK's reader and writer (the GPU bundle's build).
  vtk_module_add_module(PSS::FiltersScattering CLASSES vtkScatteringImageIO)
endif ()
