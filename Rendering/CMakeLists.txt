# PSS::RenderingScattering: the passes and their GPU code. The GPU-free core (Core/) is a
# plain library that this module links; it holds every formula.
set(classes
  vtkScatteringGeometry)

vtk_module_add_module(PSS::RenderingScattering
  # The geometry adapter speaks in core (GLM) types: C++ only.
  NOWRAP_CLASSES ${classes})
vtk_module_link(PSS::RenderingScattering PUBLIC PSS::ScatteringCore)
