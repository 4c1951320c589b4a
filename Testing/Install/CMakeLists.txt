# The CMake package works from another project: install into a scratch prefix, then configure,
# build and run a consumer that uses all three libraries through find_package.
if (PSS_WITH_PARAVIEW)
  set(pss_consumer_args -DParaView_DIR=${ParaView_DIR} -DPSS_WITH_PARAVIEW=ON)
else ()
  set(pss_consumer_args -DVTK_DIR=${VTK_DIR} -DPSS_WITH_PARAVIEW=OFF)
endif ()
if (PSS_SANITIZE)
  # A program linked against sanitized libraries must be sanitized itself (the runtime first).
  list(APPEND pss_consumer_args "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined")
endif ()
add_test(NAME Install.FindPackageConsumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    "-DCONSUMER_ARGS=${pss_consumer_args}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunInstallTest.cmake)
set_tests_properties(Install.FindPackageConsumer PROPERTIES TIMEOUT 600)
