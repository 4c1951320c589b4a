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
  COMMAND ${PSS_PVPYTHON} ${script} --plugin ${plugin} -V ${baseline} -T ${temp}
    --output ${temp}/plugin-pvpython.png --state ${temp}/plugin.pvsm)
add_test(NAME Plugin.pvbatch
  COMMAND ${PSS_PVBATCH} ${script} --plugin ${plugin} -V ${baseline} -T ${temp}
    --output ${temp}/plugin-pvbatch.png)
add_test(NAME Plugin.ClientServer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/RunClientServer.sh ${PSS_PVSERVER} ${PSS_PVPYTHON} 11171
    ${script} --plugin ${plugin} -V ${baseline} -T ${temp} --output ${temp}/plugin-cs.png)
# Tests that print a verdict run through RunChecked.sh, which also fails on a non-zero exit
# code (ctest's PASS_REGULAR_EXPRESSION alone ignores it).
set(checked ${CMAKE_CURRENT_SOURCE_DIR}/RunChecked.sh)
add_test(NAME Plugin.UserScene
  COMMAND ${checked} "TestPluginUserScene passed"
    ${PSS_PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/TestPluginUserScene.py --plugin ${plugin}
    -B ${PROJECT_SOURCE_DIR}/Testing/Data/Baseline -T ${temp})
add_test(NAME Plugin.Lights
  COMMAND ${checked} "TestPluginLights passed"
    ${PSS_PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/TestPluginLights.py --plugin ${plugin}
    -B ${PROJECT_SOURCE_DIR}/Testing/Data/Baseline -T ${temp}
    --data-dir ${PROJECT_SOURCE_DIR}/Testing/Data)
# A dataset shown as Volume as the medium.
add_test(NAME Plugin.Density
  COMMAND ${checked} "TestPluginDensity passed"
    ${PSS_PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/TestPluginDensity.py --plugin ${plugin}
    --output-dir ${temp})
# The OpenVDB reader, in pvpython and pvbatch.
foreach (program pvpython pvbatch)
  string(TOUPPER ${program} upper)
  add_test(NAME Plugin.OpenVDB.${program}
    COMMAND ${checked} "TestPluginOpenVDB passed"
      ${PSS_${upper}} ${CMAKE_CURRENT_SOURCE_DIR}/TestPluginOpenVDB.py --plugin ${plugin}
      --data-dir ${PROJECT_SOURCE_DIR}/Data --output-dir ${temp}/openvdb-${program})
  file(MAKE_DIRECTORY ${temp}/openvdb-${program})
endforeach ()
# A clean exit after screenshots, projections, methods, presets and resizes: the view deleted
# by the script's end or by Delete, in pvbatch, pvpython and under MPI.
set(pss_exit ${CMAKE_CURRENT_SOURCE_DIR}/TestPluginExit.py --plugin ${plugin})
add_test(NAME Plugin.Exit.pvbatch COMMAND ${checked} "TestPluginExit passed"
  ${PSS_PVBATCH} ${pss_exit} --output-dir ${temp}/exit-pvbatch)
add_test(NAME Plugin.Exit.pvpython COMMAND ${checked} "TestPluginExit passed"
  ${PSS_PVPYTHON} ${pss_exit} --output-dir ${temp}/exit-pvpython --delete)
add_test(NAME Plugin.Exit.mpi2 COMMAND ${checked} "TestPluginExit passed"
  mpiexec --allow-run-as-root --oversubscribe -np 2 -x DISPLAY -x LD_LIBRARY_PATH -x PYTHONPATH
  ${PSS_PVBATCH} --mpi ${pss_exit} --output-dir ${temp}/exit-mpi2 --delete)
add_test(NAME Plugin.Exit.mpi3 COMMAND ${checked} "TestPluginExit passed"
  mpiexec --allow-run-as-root --oversubscribe -np 3 -x DISPLAY -x LD_LIBRARY_PATH -x PYTHONPATH
  ${PSS_PVBATCH} --mpi ${pss_exit} --output-dir ${temp}/exit-mpi3)
add_test(NAME Plugin.Exit.short.pvbatch COMMAND ${checked} "TestPluginExit passed"
  ${PSS_PVBATCH} ${pss_exit} --output-dir ${temp}/exit-short --short)
add_test(NAME Plugin.Exit.short.mpi3 COMMAND ${checked} "TestPluginExit passed"
  mpiexec --allow-run-as-root --oversubscribe -np 3 -x DISPLAY -x LD_LIBRARY_PATH -x PYTHONPATH
  ${PSS_PVBATCH} --mpi ${pss_exit} --output-dir ${temp}/exit-short-mpi3 --short)
add_test(NAME Plugin.Exit.sysexit.pvbatch COMMAND ${checked} "TestPluginExit passed"
  ${PSS_PVBATCH} ${pss_exit} --output-dir ${temp}/exit-sysexit --short --sys-exit)
# Every property of the view tried, within and past its XML domain, rendering between changes.
add_test(NAME Plugin.Fuzz.pvpython COMMAND ${checked} "FuzzPluginView passed"
  ${PSS_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/FuzzPluginView.py --plugin ${plugin}
    --xml ${PROJECT_SOURCE_DIR}/Plugin/LightScattering/Views/LightScatteringView.xml
    --output-dir ${temp}/fuzz-view)
# Parallel ParaView: serial pvbatch renders the reference images (a fixture), then
# mpiexec pvbatch --mpi on 2 and 3 ranks and a pvpython client of a 2-rank pvserver render the
# same cases, compared by TestPluginParallel.py.
set(pss_parallel ${CMAKE_CURRENT_SOURCE_DIR}/RunParallel.sh)
set(pss_parallel_args ${PSS_PVBATCH} ${PSS_PVSERVER} ${PSS_PVPYTHON} 11173 ${plugin}
  ${PROJECT_SOURCE_DIR}/Data ${temp}/parallel)
add_test(NAME Plugin.Parallel.serial COMMAND ${pss_parallel} serial 1 ${pss_parallel_args})
add_test(NAME Plugin.Parallel.mpi2 COMMAND ${pss_parallel} mpi 2 ${pss_parallel_args})
add_test(NAME Plugin.Parallel.mpi3 COMMAND ${pss_parallel} mpi 3 ${pss_parallel_args})
add_test(NAME Plugin.Parallel.ClientServer2 COMMAND ${pss_parallel} client-server 2 ${pss_parallel_args})
set_tests_properties(Plugin.Parallel.serial PROPERTIES FIXTURES_SETUP pss_parallel_reference)
set_tests_properties(Plugin.Parallel.mpi2 Plugin.Parallel.mpi3 Plugin.Parallel.ClientServer2
  PROPERTIES FIXTURES_REQUIRED pss_parallel_reference)
set_tests_properties(Plugin.Parallel.serial Plugin.Parallel.mpi2 Plugin.Parallel.mpi3
  Plugin.Parallel.ClientServer2 PROPERTIES ENVIRONMENT "PV_PLUGIN_PATH=" RUN_SERIAL ON)
add_test(NAME Plugin.GUI
  COMMAND ${checked} "LightScatteringRenderView created in the GUI: Render View (Light Scattering)"
    ${PSS_PARAVIEW} --dr --script=${CMAKE_CURRENT_SOURCE_DIR}/gui_create_view.py --exit)
set_tests_properties(Plugin.GUI PROPERTIES ENVIRONMENT "PV_PLUGIN_PATH=${PSS_PLUGIN_DIR}")
# These load the plugin themselves: with PV_PLUGIN_PATH set (./pss env sets it) ParaView would
# load it at startup already, and a second LoadPlugin of the same plugin fails on the server.
set_tests_properties(Plugin.pvpython Plugin.pvbatch Plugin.ClientServer Plugin.UserScene
  Plugin.Lights Plugin.Exit.pvbatch Plugin.Exit.pvpython Plugin.Exit.mpi2 Plugin.Exit.mpi3
  Plugin.Exit.short.pvbatch Plugin.Exit.short.mpi3 Plugin.Exit.sysexit.pvbatch Plugin.Fuzz.pvpython
  PROPERTIES ENVIRONMENT "PV_PLUGIN_PATH=")
# ParaView's session and ports: one at a time.
set_tests_properties(Plugin.pvpython Plugin.pvbatch Plugin.ClientServer Plugin.UserScene Plugin.GUI
  Plugin.Lights Plugin.Exit.pvbatch Plugin.Exit.pvpython Plugin.Exit.mpi2 Plugin.Exit.mpi3
  Plugin.Exit.short.pvbatch Plugin.Exit.short.mpi3 Plugin.Exit.sysexit.pvbatch Plugin.Fuzz.pvpython PROPERTIES RUN_SERIAL ON)
