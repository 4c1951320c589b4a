# Python tests, against Debian's VTK 9.1 (python3-vtk9 unpacked in .deps) and our package.
# They run the system's /usr/bin/python3, whose ABI Debian's vtkmodules are built for.
set(pss_vtk_python ${VTK_PREFIX_PATH}/${VTK_PYTHONPATH})
if (NOT EXISTS ${pss_vtk_python})
  get_filename_component(pss_vtk_python "${VTK_DIR}/../../../python3/dist-packages" ABSOLUTE)
endif ()
set(pss_python_env
  "PYTHONPATH=${pss_vtk_python}:${PSS_PYTHONPATH}"
  "LD_LIBRARY_PATH=${VTK_PREFIX_PATH}/lib/x86_64-linux-gnu:${CMAKE_BINARY_DIR}/lib")

add_test(NAME Python.TestPythonPass
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/TestPythonPass.py
    -B ${PROJECT_SOURCE_DIR}/Testing/Data/Baseline -T ${CMAKE_BINARY_DIR}/Testing/Temporary)
add_test(NAME Python.ExampleGodRays
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/Examples/Python/god_rays.py
    --output ${CMAKE_BINARY_DIR}/Testing/Temporary/god_rays.png --size 320 180)
add_test(NAME Python.ExampleSlider
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/Examples/Python/slider.py --frames 3)
foreach (mode surface volume)
  set(flag)
  if (mode STREQUAL "volume")
    set(flag --volume)
  endif ()
  add_test(NAME Python.ExampleOpenVDB.${mode}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/Examples/Python/openvdb_plume.py ${flag}
      --output ${CMAKE_BINARY_DIR}/Testing/Temporary/openvdb_plume_${mode}.png --size 320 180)
  set_tests_properties(Python.ExampleOpenVDB.${mode} PROPERTIES ENVIRONMENT "${pss_python_env}"
    PASS_REGULAR_EXPRESSION "grids: \\[\\('density', 'float', 'fog volume'\\)\\].*wrote ")
endforeach ()
# Smoke as the medium: the plume's density over buildings, ray-marched.
add_test(NAME Python.ExampleSmokeMedium
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/Examples/Python/smoke_medium.py
    --output ${CMAKE_BINARY_DIR}/Testing/Temporary/smoke_medium.png --size 320 180 --steps 64)
set_tests_properties(Python.ExampleSmokeMedium PROPERTIES ENVIRONMENT "${pss_python_env}"
  PASS_REGULAR_EXPRESSION "wrote .*67 x 125 x 64 points, as the medium")
# The ParaView view's XML defaults and ranges against the passes (no ParaView needed).
add_test(NAME Python.TestViewProperties
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/TestViewProperties.py
    ${PROJECT_SOURCE_DIR}/Plugin/LightScattering/Views/LightScatteringView.xml)
set_tests_properties(Python.TestPythonPass Python.ExampleGodRays Python.ExampleSlider
  Python.TestViewProperties PROPERTIES ENVIRONMENT "${pss_python_env}")
set_tests_properties(Python.ExampleSlider PROPERTIES PASS_REGULAR_EXPRESSION "extinction 0.300: scattered True")
