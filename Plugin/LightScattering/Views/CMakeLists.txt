vtk_module_add_module(PSS::LightScatteringView
  CLASSES vtkPVLightScatteringView)
paraview_add_server_manager_xmls(
  XMLS LightScatteringView.xml)
