# The ParaView plugin under pvpython, pvbatch, client-server and the GUI (ParaView
# configuration only; run under Xvfb by ./pss test).
find_program(PSS_PVPYTHON pvpython REQUIRED)
find_program(PSS_PVBATCH pvbatch REQUIRED)
find_program(PSS_PVSERVER pvserver REQUIRED)
find_program(PSS_PARAVIEW paraview REQUIRED)
set(plugin ${PSS_PLUGIN_DIR}/LightScattering.so)
set(temp ${CMAKE_BINARY_DIR}/Testing/Temporary)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/TestPluginView.py)
set(baseline ${PROJECT_SOURCE_DIR}/Testing/Data/Baseline/TestPluginView.png)

add_test(NAME Plugin.pvpython
  COMMAND ${PSS_PVPYTHON} ${script} --plugin ${plugin} --baseline ${baseline}
    --output ${temp}/plugin-pvpython.png --state ${temp}/plugin.pvsm)
add_test(NAME Plugin.pvbatch
  COMMAND ${PSS_PVBATCH} ${script} --plugin ${plugin} --baseline ${baseline}
    --output ${temp}/plugin-pvbatch.png)
add_test(NAME Plugin.ClientServer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/RunClientServer.sh ${PSS_PVSERVER} ${PSS_PVPYTHON} 11171
    ${script} --plugin ${plugin} --baseline ${baseline} --output ${temp}/plugin-cs.png)
add_test(NAME Plugin.UserScene
  COMMAND ${PSS_PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/TestPluginUserScene.py --plugin ${plugin}
    --baseline-dir ${PROJECT_SOURCE_DIR}/Testing/Data/Baseline --output-dir ${temp})
set_tests_properties(Plugin.UserScene PROPERTIES PASS_REGULAR_EXPRESSION "TestPluginUserScene passed")
add_test(NAME Plugin.Lights
  COMMAND ${PSS_PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/TestPluginLights.py --plugin ${plugin}
    --baseline-dir ${PROJECT_SOURCE_DIR}/Testing/Data/Baseline --output-dir ${temp}
    --data-dir ${PROJECT_SOURCE_DIR}/Testing/Data)
set_tests_properties(Plugin.Lights PROPERTIES PASS_REGULAR_EXPRESSION "TestPluginLights passed")
add_test(NAME Plugin.GUI
  COMMAND ${PSS_PARAVIEW} --dr --script=${CMAKE_CURRENT_SOURCE_DIR}/gui_create_view.py --exit)
set_tests_properties(Plugin.GUI PROPERTIES
  ENVIRONMENT "PV_PLUGIN_PATH=${PSS_PLUGIN_DIR}"
  PASS_REGULAR_EXPRESSION "LightScatteringRenderView created in the GUI: Render View \\(Light Scattering\\)")
# These load the plugin themselves: with PV_PLUGIN_PATH set (./pss env sets it) ParaView would
# load it at startup already, and a second LoadPlugin of the same plugin fails on the server.
set_tests_properties(Plugin.pvpython Plugin.pvbatch Plugin.ClientServer Plugin.UserScene
  Plugin.Lights PROPERTIES ENVIRONMENT "PV_PLUGIN_PATH=")
# ParaView's session and ports: one at a time.
set_tests_properties(Plugin.pvpython Plugin.pvbatch Plugin.ClientServer Plugin.UserScene Plugin.GUI
  Plugin.Lights PROPERTIES RUN_SERIAL ON)
