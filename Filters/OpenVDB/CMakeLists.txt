# PSS::IOOpenVDB: the OpenVDB reader. Built by the top level in the VTK configuration and by
# the ParaView plugin in the ParaView one (which wraps it for client-server and registers its
# proxy, vtkOpenVDBReader.xml).
# OpenVDB is found by the top level (PSS_OPENVDB_INCLUDE_DIR, PSS_OPENVDB_LIBRARIES).

vtk_module_add_module(PSS::IOOpenVDB
  CLASSES vtkOpenVDBReader
  SOURCES pssOpenVDBStream.cxx
  PRIVATE_HEADERS pssOpenVDBStream.h)
vtk_module_include(PSS::IOOpenVDB PRIVATE ${PSS_OPENVDB_INCLUDE_DIR})
vtk_module_link(PSS::IOOpenVDB PRIVATE ${PSS_OPENVDB_LIBRARIES})

# The process the reader reads a file in first (vtkOpenVDBReader::ReadInSeparateProcess). The
# reader looks for it beside its own library: built there, installed there.
add_executable(pss-openvdb-sanitize pss-openvdb-sanitize.cxx pssOpenVDBStream.cxx)
target_include_directories(pss-openvdb-sanitize PRIVATE ${PSS_OPENVDB_INCLUDE_DIR})
target_link_libraries(pss-openvdb-sanitize PRIVATE ${PSS_OPENVDB_LIBRARIES})
set_target_properties(pss-openvdb-sanitize PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
# vtk_module_build's library destination (the top level's lib/, or the plugin's folder).
if (DEFINED _vtk_build_LIBRARY_DESTINATION)
  set(pss_sanitize_destination "${_vtk_build_LIBRARY_DESTINATION}")
else ()
  set(pss_sanitize_destination "${CMAKE_INSTALL_LIBDIR}")
endif ()
install(TARGETS pss-openvdb-sanitize RUNTIME DESTINATION "${pss_sanitize_destination}")
if (COMMAND paraview_add_server_manager_xmls)
  paraview_add_server_manager_xmls(XMLS vtkOpenVDBReader.xml)
endif ()
