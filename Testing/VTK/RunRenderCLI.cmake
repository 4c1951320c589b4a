# pss-render end to end: every bad flag or value exits non-zero with a message naming it;
# good runs write PNG and EXR files (EXR: OpenEXR magic 76 2f 31 01).
function (expect_failure flag)
  execute_process(COMMAND "${RENDER}" ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if (rc EQUAL 0)
    message(FATAL_ERROR "pss-render ${ARGN} succeeded; it must fail")
  endif ()
  string(FIND "${err}" "${flag}" at)
  if (at EQUAL -1)
    message(FATAL_ERROR "pss-render ${ARGN}: the message does not name ${flag}:\n${err}")
  endif ()
  message(STATUS "pss-render ${ARGN}: exit ${rc}, ${err}")
endfunction ()

expect_failure(--bogus --bogus)
expect_failure(--coefficients --coefficients 7)
expect_failure(--precision --precision 12)
expect_failure(--size --size 0x5)
expect_failure(--size --size wide)
expect_failure(--camera-position --camera-position 1,2)
expect_failure(--anisotropy --anisotropy 2)
expect_failure(--method --method magic)
expect_failure(--steps --steps 64)
expect_failure(--rectification --rectification sideways)
expect_failure(--preset --preset ludicrous)
expect_failure(--no-shadows --no-shadows)
expect_failure(--rectification --method raymarch --rectification linear)
expect_failure(--scene --scene no-such-scene)
expect_failure(--output --output frame.jpg)
expect_failure(--light-direction --light-direction 0,0,0)
expect_failure(--extinction --extinction)
expect_failure(--epipole-disc --epipole-disc 45)
expect_failure(--max-pieces --max-pieces 0)
expect_failure(--shadow-map --shadow-map 9000x10)
expect_failure(--shadow-map --shadow-map 1.5x10)
expect_failure(--image-sample-distance --image-sample-distance 0)
expect_failure(--image-sample-distance --image-sample-distance 1.5)
expect_failure(--depth-offset --depth-offset nan)
expect_failure(--ringing-suppression --ringing-suppression --no-ringing-suppression)
expect_failure(--no-lanczos --method raymarch --no-lanczos)
expect_failure(--height-fog --height-fog -1)
expect_failure(--height-fog --height-fog 1,2,3)
expect_failure(--height-fog --height-fog fog)
expect_failure(--medium --medium "${WORKDIR}/no-such-density.vti")
expect_failure(--medium --medium "${DATA}/porous_scaffold.vtk")
expect_failure(--medium-scale --medium-scale 2)
expect_failure(--medium-scale --medium plume --medium-scale 0)
expect_failure(--medium --medium plume --medium-array smoke)
expect_failure(--height-fog --medium plume --height-fog 1)
expect_failure(--optical-depth --medium plume --medium-scale 2 --optical-depth 1)
expect_failure(--extinction --medium plume --extinction 0.1)

# A density volume: the log names it, with its grid.
execute_process(COMMAND "${RENDER}" --scene spheres --size 160x90 --medium plume --medium-scale 3
    --method raymarch --output "${WORKDIR}/cli-medium.png"
  RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
if (NOT rc EQUAL 0 OR NOT log MATCHES "sigma_t 3 per world unit times the density of 67 x 125 x 64 points \\(density volume\\)")
  message(FATAL_ERROR "pss-render --medium plume (${rc}):\n${log}\n${err}")
endif ()

# Height fog: the log names it, with the scale height the frame used (H 0: derived).
foreach (fog 1 0,0.5)
  execute_process(COMMAND "${RENDER}" --scene spheres --size 160x90 --height-fog ${fog}
      --output "${WORKDIR}/cli-fog.png"
    RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
  if (NOT rc EQUAL 0 OR NOT log MATCHES "falling by e per [0-9.e+-]+ up \\(height fog\\)")
    message(FATAL_ERROR "pss-render --height-fog ${fog} (${rc}):\n${log}\n${err}")
  endif ()
endforeach ()

# The light 3 degrees off the spheres' view direction, behind the camera: the anti-epipole is
# on screen and the composite ray-marches its disc; with --epipole-disc 0 it does not.
foreach (disc 4 0)
  execute_process(COMMAND "${RENDER}" --scene spheres --size 160x90 --epipole-disc ${disc}
      --light-direction 0.05,-0.263,-0.965 --output "${WORKDIR}/cli-epipole.png"
    RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
  string(FIND "${log}" "epipole disc" at)
  if (NOT rc EQUAL 0 OR (disc EQUAL 4 AND at EQUAL -1) OR (disc EQUAL 0 AND NOT at EQUAL -1))
    message(FATAL_ERROR "pss-render --epipole-disc ${disc} (${rc}):\n${log}\n${err}")
  endif ()
endforeach ()

# A mesh file as the scene (the scaffold's volume, read by vtkDataSetReader, its surface).
execute_process(COMMAND "${RENDER}" --scene "${DATA}/porous_scaffold.vtk" --size 160x90
    --output "${WORKDIR}/cli-mesh.png"
  RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
if (NOT rc EQUAL 0 OR NOT EXISTS "${WORKDIR}/cli-mesh.png" OR err MATCHES "no scattering")
  message(FATAL_ERROR "pss-render --scene FILE failed (${rc}):\n${log}\n${err}")
endif ()
# A mesh file is staged for shafts (pss::scenes::StageOverFloor: a floor under it, a sun
# behind it): its shadow carries a good part of the in-scattering, 0.16 of it in relative RMS
# (0.014 when it was lit from above the camera with no floor, its shadow mostly behind it).
foreach (shadows on off)
  set(flag "")
  if (shadows STREQUAL off)
    set(flag --no-shadows)
  endif ()
  execute_process(COMMAND "${RENDER}" --scene "${DATA}/porous_scaffold.vtk" --size 160x90
      --method raymarch --scattering-only ${flag} --output "${WORKDIR}/cli-mesh-${shadows}.exr"
    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "pss-render --scene FILE --scattering-only ${flag} failed (${rc}):\n${err}")
  endif ()
endforeach ()
execute_process(COMMAND "${COMPARE}" "${WORKDIR}/cli-mesh-on.exr" "${WORKDIR}/cli-mesh-off.exr"
  OUTPUT_VARIABLE compared RESULT_VARIABLE rc)
string(REGEX MATCH "relative_rmse ([0-9.e+-]+)" match "${compared}")
if (NOT rc EQUAL 0 OR NOT match OR CMAKE_MATCH_1 LESS 0.08)
  message(FATAL_ERROR "a mesh file's shadow carries too little of its in-scattering: ${compared}")
endif ()
message(STATUS "a mesh file's shadow against none: ${compared}")
expect_failure(--scene --scene "${DATA}/generate_scaffold.py")

# Missing and corrupt mesh files: exit non-zero, the message names the file. VTK 9.1's PLY
# reader crashes on a truncated ASCII file: pss-render checks the header against the data.
set(bad "${WORKDIR}/corrupt")
file(MAKE_DIRECTORY "${bad}")
expect_failure("${bad}/missing.ply" --scene "${bad}/missing.ply")
execute_process(COMMAND head -c 4096 "${DATA}/porous_scaffold.vtk" OUTPUT_FILE "${bad}/truncated.vtk")
file(WRITE "${bad}/truncated.ply" "ply\nformat ascii 1.0\nelement vertex 1000000\nproperty float x\n"
  "property float y\nproperty float z\nend_header\n0 0 0\n1 1\n")
file(WRITE "${bad}/truncated-binary.ply" "ply\nformat binary_little_endian 1.0\nelement vertex 500\n"
  "property float x\nproperty float y\nproperty float z\nend_header\nabc")
file(WRITE "${bad}/broken.stl" "solid s\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n")
file(WRITE "${bad}/broken.obj" "v 0 0 0\nv 1 0 0\nf 1 2 999\nf -7 x 3\n")
file(WRITE "${bad}/truncated.vtp" "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n"
  "<PolyData><Piece NumberOfPoints=\"100\" NumberOfPolys=\"5\">\n<Points><DataArray")
# A binary STL of 20 triangles whose coordinates are NaN (bytes 0xff).
execute_process(COMMAND "${PYTHON}" -c
  "import sys; sys.stdout.buffer.write(bytes(80) + (20).to_bytes(4, 'little') + bytes([255]) * 50 * 20)"
  OUTPUT_FILE "${bad}/nan.stl")
foreach (file truncated.vtk truncated.ply truncated-binary.ply broken.stl broken.obj truncated.vtp nan.stl)
  expect_failure("${file}" --scene "${bad}/${file}")
endforeach ()
expect_failure(--albedo --albedo nan)

# Positional lights: bad flags named; a spot and a point light render with both methods.
expect_failure(--light-type --light-type laser)
expect_failure(--light-position --light-type spot)
expect_failure(--light-cone-angle --light-type spot --light-position 0,4,0 --light-cone-angle 120)
expect_failure(--light-cone-angle --light-type point --light-position 0,4,0 --light-cone-angle 45)
expect_failure(--light-cone-angle --light-cone-angle 30)
expect_failure(--light-attenuation --light-type point --light-position 0,4,0 --light-attenuation 0,0,0)
expect_failure(--add-light --add-light "laser position=1,2,3")
expect_failure("--add-light cone-angle" --add-light "spot position=0,4,0 cone-angle=120")
expect_failure("--add-light position" --add-light "point")
expect_failure("--add-light brightness" --add-light "directional brightness=3")
expect_failure("--add-light" --add-light "spot position")
# Several lights: the scene's sun, a spot and a point light.
execute_process(COMMAND "${RENDER}" --scene spheres --size 160x90
    --add-light "spot position=2.5,3.5,6 focal-point=0,0,0 cone-angle=30 intensity=5 attenuation=0,0,1"
    --add-light "point position=-1,2.5,1 intensity=0.5 color=1,0.8,0.6" --output "${WORKDIR}/cli-lights.png"
  RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
if (NOT rc EQUAL 0 OR NOT EXISTS "${WORKDIR}/cli-lights.png" OR err MATCHES "no scattering")
  message(FATAL_ERROR "pss-render --add-light failed (${rc}):\n${log}\n${err}")
endif ()
foreach (light "spot;--light-cone-angle;25" "point;--light-attenuation;0,0,1")
  list(GET light 0 type)
  list(SUBLIST light 1 2 extra)
  foreach (method prefiltered raymarch)
    set(out "${WORKDIR}/cli-${type}-${method}.png")
    execute_process(COMMAND "${RENDER}" --scene spheres --size 160x90 --light-type ${type}
        --light-position 0.5,4.5,0.5 ${extra} --method ${method} --output "${out}"
      RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
    if (NOT rc EQUAL 0 OR NOT EXISTS "${out}" OR err MATCHES "no scattering")
      message(FATAL_ERROR "pss-render --light-type ${type} --method ${method} failed (${rc}):\n${log}\n${err}")
    endif ()
  endforeach ()
endforeach ()

# The adaptive quality's timed choice for a spot: the log line says what it timed and what it
# kept; --no-timed-choice keeps the prefiltered method, and is the prefiltered method's flag.
foreach (choice "" "--no-timed-choice")
  execute_process(COMMAND "${RENDER}" --scene spheres --size 160x90 --light-type spot
      --light-position 0.5,4.5,0.5 ${choice} --output "${WORKDIR}/cli-timed.png"
    RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
  set(said "timed: the ray march \\([0-9]+ steps\\) ran [0-9.]+x the speed of the prefiltered level, so it (marches|prefilters)")
  if (NOT rc EQUAL 0 OR (choice STREQUAL "" AND NOT log MATCHES "${said}") OR
      (choice STREQUAL "--no-timed-choice" AND (log MATCHES "timed:" OR log MATCHES "ray marched")))
    message(FATAL_ERROR "pss-render --light-type spot ${choice}: the log does not say the choice (${rc}):\n${log}\n${err}")
  endif ()
endforeach ()
expect_failure(--no-timed-choice --method raymarch --no-timed-choice)

# OpenVDB files as the scene: the plume's first grid at the default iso, a grid and
# an iso by name as a volume; a missing grid, an iso outside the values, --iso without a .vdb,
# and a truncated file exit non-zero naming what is wrong.
foreach (args "--scene;${DATA}/plume.vdb" "--scene;${DATA}/plume.vdb;--grid;density;--iso;0.3;--volume")
  execute_process(COMMAND "${RENDER}" ${args} --size 160x90 --output "${WORKDIR}/cli-vdb.png"
    RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
  if (NOT rc EQUAL 0 OR NOT EXISTS "${WORKDIR}/cli-vdb.png" OR NOT err MATCHES "grid 'density'")
    message(FATAL_ERROR "pss-render ${args} failed (${rc}):\n${log}\n${err}")
  endif ()
  file(REMOVE "${WORKDIR}/cli-vdb.png")
endforeach ()
expect_failure(--grid --scene "${DATA}/plume.vdb" --grid temperature)
expect_failure(--iso --scene "${DATA}/plume.vdb" --iso 5)
expect_failure(--iso --scene spheres --iso 0.5)
execute_process(COMMAND head -c 30000 "${DATA}/plume.vdb" OUTPUT_FILE "${bad}/truncated.vdb")
expect_failure("${bad}/truncated.vdb" --scene "${bad}/truncated.vdb")

foreach (format png exr hdr)
  set(out "${WORKDIR}/cli-test.${format}")
  file(REMOVE "${out}")
  execute_process(COMMAND "${RENDER}" --scene spheres --size 160x90 --scattering-only
      --method raymarch --steps 32 --timing --output "${out}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
  if (NOT rc EQUAL 0 OR NOT EXISTS "${out}")
    message(FATAL_ERROR "pss-render --output ${out} failed (${rc}):\n${log}\n${err}")
  endif ()
  foreach (stage "stage scene" "stage shadow map" "stage composite" "timer: ")
    string(FIND "${log}" "${stage}" at)
    if (at EQUAL -1)
      message(FATAL_ERROR "--timing printed no '${stage}':\n${log}")
    endif ()
  endforeach ()
  file(READ "${out}" header LIMIT 4 HEX)
  if (format STREQUAL "exr" AND NOT header STREQUAL "762f3101")
    message(FATAL_ERROR "${out} is not OpenEXR (header ${header})")
  endif ()
  if (format STREQUAL "hdr" AND NOT header STREQUAL "233f5241") # "#?RA"DIANCE
    message(FATAL_ERROR "${out} is not Radiance HDR (header ${header})")
  endif ()
  message(STATUS "${log}")
endforeach ()

# pss-compare reads all three: the HDR and the PNG against the EXR of the same frame.
foreach (format png hdr)
  execute_process(COMMAND "${COMPARE}" "${WORKDIR}/cli-test.${format}" "${WORKDIR}/cli-test.exr"
    RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
  if (NOT rc EQUAL 0 OR NOT log MATCHES "relative_rmse")
    message(FATAL_ERROR "pss-compare cli-test.${format} cli-test.exr failed (${rc}):\n${log}\n${err}")
  endif ()
  message(STATUS "pss-compare ${format} against exr: ${log}")
endforeach ()
