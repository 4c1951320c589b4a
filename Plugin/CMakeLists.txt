# The ParaView 5.11 plugin "LightScattering": a render view with the scattering passes
# (docs/environment.md). Built in the paraview5.11 configuration only.
paraview_plugin_scan(
  PLUGIN_FILES ${CMAKE_CURRENT_SOURCE_DIR}/LightScattering/paraview.plugin
  PROVIDES_PLUGINS pss_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${pss_plugins}
  RUNTIME_DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY_DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY_SUBDIRECTORY paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins
  TARGET PSS::paraview_plugins
  INSTALL_HEADERS OFF)
# Where the plugin lands in the build tree: PV_PLUGIN_PATH for the tests and ./pss env.
set(PSS_PLUGIN_DIR
  ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/LightScattering
  PARENT_SCOPE)
