# Probe cases: hostile input, corrupt files and signals. Included at the end of
# tests/e2e/CMakeLists.txt (uses granular_e2e, check, granular, params, e2e,
# work from there). Every bad-input case must exit 2 with a message naming
# the argument, file or entry, and leave nothing written (--absent).
set(probe ${CMAKE_CURRENT_SOURCE_DIR}/probe)

# --set without an entry name: was a segfault (exit 139).
set(id 0)
foreach(bad "=5" "=" "= 5" " =5")
  math(EXPR id "${id} + 1")
  granular_e2e(probe_set_no_entry${id}
    --exit 2 --stderr "--set '${bad}'" --stderr "no entry name" --absent ${work}/probe_set_no_entry${id}
    -- ${granular} ${params}/dispersion-thesis.prm --set "${bad}" --output ${work}/probe_set_no_entry${id})
endforeach()
if(MPIEXEC_PROGRAM)
  granular_e2e(probe_set_no_entry_mpi
    --exit 2 --stderr "--set '=5'" --absent ${work}/probe_set_no_entry_mpi
    -- ${MPIEXEC_PROGRAM} --allow-run-as-root --oversubscribe -np 2
       ${granular} ${params}/dispersion-thesis.prm --set "=5" --output ${work}/probe_set_no_entry_mpi)
endif()

# include cycles (were a stack overflow, exit 139) and an include of a
# directory (was read as an empty file, exit 0).
granular_e2e(probe_include_self
  --exit 2 --stderr "include_self.prm line 3" --stderr "includes itself" --absent ${work}/probe_include_self
  -- ${granular} ${probe}/include_self.prm --output ${work}/probe_include_self)
granular_e2e(probe_include_mutual
  --exit 2 --stderr "include_a.prm -> include_b.prm -> include_a.prm" --absent ${work}/probe_include_mutual
  -- ${granular} ${probe}/include_a.prm --output ${work}/probe_include_mutual)
granular_e2e(probe_include_directory
  --exit 2 --stderr "include_directory.prm line 3" --stderr "is a directory" --absent ${work}/probe_include_directory
  -- ${granular} ${probe}/include_directory.prm --output ${work}/probe_include_directory)

# Not a parameter file: /dev/zero (never returned), a directory (the message
# said "no top-level 'set Scene' line").
granular_e2e(probe_dev_zero
  --exit 2 --stderr "/dev/zero' is not a regular file" --absent ${work}/probe_dev_zero
  -- ${granular} /dev/zero --output ${work}/probe_dev_zero)
set_tests_properties(e2e:probe_dev_zero PROPERTIES TIMEOUT 30)
granular_e2e(probe_directory_as_file
  --exit 2 --stderr "is a directory" --absent ${work}/probe_directory_as_file
  -- ${granular} ${probe} --output ${work}/probe_directory_as_file)

# A value below the smallest normal double passes Patterns::Double and then
# failed to convert (exit 1, "Can't convert"): in an override and in a file.
granular_e2e(probe_tiny_value_override
  --exit 2 --stderr "Media/Gravity = '1e-310'" --stderr "below the range of a double"
  --absent ${work}/probe_tiny_value_override
  -- ${granular} ${params}/dispersion-thesis.prm --set "Media/Gravity=1e-310"
     --output ${work}/probe_tiny_value_override)
granular_e2e(probe_tiny_value_file
  --exit 2 --stderr "tiny_value.prm: Media/Gravity = '1e-310'" --absent ${work}/probe_tiny_value_file
  -- ${granular} ${probe}/tiny_value.prm --output ${work}/probe_tiny_value_file)
granular_e2e(probe_tiny_value_plane_shear
  --exit 2 --stderr "Plane shear/Wall velocity = '3e-320'" --absent ${work}/probe_tiny_value_plane_shear
  -- ${granular} ${params}/plane-shear.prm --set "Plane shear/Wall velocity=3e-320"
     --output ${work}/probe_tiny_value_plane_shear)

# Two Scene lines that disagree (the first ran, summary.json named the
# second), in one file or through an include.
granular_e2e(probe_two_scenes
  --exit 2 --stderr "two_scenes.prm line 3" --stderr "'set Scene = plane_shear'" --absent ${work}/probe_two_scenes
  -- ${granular} ${probe}/two_scenes.prm --output ${work}/probe_two_scenes)
granular_e2e(probe_scene_in_include
  --exit 2 --stderr "'set Scene = plane_shear' (from an included file)" --absent ${work}/probe_scene_in_include
  -- ${granular} ${probe}/scene_in_include.prm --output ${work}/probe_scene_in_include)

# SIGTERM / SIGINT mid-run: summary.json with "status": "interrupted", exit
# 128 + signal, in a DEM scene and in a finite-element scene (which also
# leaves a checkpoint of the step it stopped at).
granular_e2e(probe_sigterm_dem_chute
  --exit 143 --status ${work}/probe_sigterm_dem_chute interrupted --stderr "stopped by SIGTERM"
  -- ${GRANULAR_PYTHON} ${probe}/interrupt.py --signal TERM --after 2 --dir ${work}/probe_sigterm_dem_chute
     -- ${granular} ${params}/dem-chute-tiny.prm --output ${work}/probe_sigterm_dem_chute)
granular_e2e(probe_sigint_chute_startup
  --exit 130 --status ${work}/probe_sigint_chute_startup interrupted --stderr "stopped by SIGINT"
  --file ${work}/probe_sigint_chute_startup checkpoint/manifest
  -- ${GRANULAR_PYTHON} ${probe}/interrupt.py --signal INT --after 2 --dir ${work}/probe_sigint_chute_startup
     -- ${granular} ${params}/chute-startup.prm --set "Time stepping/End time=30"
        --set "Chute startup/Field output interval=0" --output ${work}/probe_sigint_chute_startup)

# dem_chute checked its gravity only inside run(), after the output
# directory was made; the grain check names the subsection as the file does.
granular_e2e(probe_dem_chute_no_gravity
  --exit 2 --stderr "DEM/Gravity: dem_chute needs gravity" --absent ${work}/probe_dem_chute_no_gravity
  -- ${granular} ${params}/dem-chute-tiny.prm --set "DEM/Gravity=0,0,0"
     --output ${work}/probe_dem_chute_no_gravity)
# DEM chute/Inclination = 0 ran the whole DEM simulation and was refused
# only by the continuum profile after it (the timeout catches that).
granular_e2e(probe_dem_chute_flat
  --exit 2 --stderr "DEM chute/Inclination = 0.000000 deg: must be > 0" --absent ${work}/probe_dem_chute_flat
  -- ${granular} ${params}/dem-chute-tiny.prm --set "DEM chute/Inclination=0"
     --output ${work}/probe_dem_chute_flat)
set_tests_properties(e2e:probe_dem_chute_flat PROPERTIES TIMEOUT 30)
granular_e2e(probe_dem_chute_species_name
  --exit 2 --stderr "must match DEM/Species 1/Diameter and Density" --absent ${work}/probe_dem_chute_species_name
  -- ${granular} ${params}/dem-chute-tiny.prm --set "DEM/Species 1/Density=2000"
     --output ${work}/probe_dem_chute_species_name)

# DEM Time step = 1e-301 was accepted and the run never ended (its ETA
# printed -2147483648h): refused naming the entry and the allowed values.
granular_e2e(probe_dem_tiny_time_step
  --exit 2 --stderr "DEM/Time step = 1e-301 s: must be 0 (automatic) or in [1e-10, 1] s"
  --absent ${work}/probe_dem_tiny_time_step
  -- ${granular} ${params}/dem-chute-tiny.prm --set "DEM/Time step=1e-301"
     --output ${work}/probe_dem_tiny_time_step)
set_tests_properties(e2e:probe_dem_tiny_time_step PROPERTIES TIMEOUT 30)
granular_e2e(probe_dem_small_time_step
  --exit 2 --stderr "DEM/Time step = 5e-11 s" --absent ${work}/probe_dem_small_time_step
  -- ${granular} ${params}/dem-chute-tiny.prm --set "DEM/Time step=5e-11"
     --output ${work}/probe_dem_small_time_step)
set_tests_properties(e2e:probe_dem_small_time_step PROPERTIES TIMEOUT 30)

# One spelling, "regularization": the old "regularisation" entries are read
# for one release with a warning naming the new entry (in a file: deal.II's
# deprecated-alias warning; in --set: ours), and summary.json records the
# value under the new name only.
granular_e2e(probe_old_spelling_file
  --exit 0
  --stderr "deprecated spelling <Final regularisation shear rate> of the parameter <Final regularization shear rate>"
  --stderr "deprecated spelling <Initial regularisation shear rate> of the parameter <Initial regularization shear rate>"
  --parameter ${work}/probe_old_spelling_file "Stokes solver/Final regularization shear rate" 0.002
  --parameter ${work}/probe_old_spelling_file "Stokes solver/Initial regularization shear rate" 0.02
  --parameter ${work}/probe_old_spelling_file "Stokes solver/Final regularisation shear rate" None
  -- ${granular} ${probe}/old_spelling.prm --output ${work}/probe_old_spelling_file)
granular_e2e(probe_old_spelling_override
  --exit 0
  --stderr "'Regularisation reduction factor' is the old name of 'Regularization reduction factor'"
  --parameter ${work}/probe_old_spelling_override "Stokes solver/Regularization reduction factor" 0.2
  -- ${granular} ${params}/plane-shear.prm --set "Stokes solver/Regularisation reduction factor=0.2"
     --output ${work}/probe_old_spelling_override)
granular_e2e(probe_old_spelling_out_of_range
  --exit 2 --stderr "Regularisation reduction factor" --absent ${work}/probe_old_spelling_out_of_range
  -- ${granular} ${params}/plane-shear.prm --set "Stokes solver/Regularisation reduction factor=2"
     --output ${work}/probe_old_spelling_out_of_range)

# Corrupt copies of meshes/chute-graded.msh as Mesh file, made here at
# configure time: element 37 turned into a triangle (deal.II's read_msh
# crashed, exit 139), given -1 tags (read_msh looped for ever) and the
# interior node 5 moved across its neighbours' edge (a tangled mesh, which
# the solver then failed on: exit 3). Each is refused before anything is
# written, naming the file and the line.
file(READ ${CMAKE_SOURCE_DIR}/meshes/chute-graded.msh graded_mesh)
set(probe_meshes ${CMAKE_CURRENT_BINARY_DIR}/probe-meshes)
foreach(case "triangle|\n37 3 2 0 1 1 2 5 4\n|\n37 2 2 0 1 1 2 5\n|line 96: element 37 is of Gmsh type 2 (triangle)"
             "negative_tags|\n37 3 2 0 1 1 2 5 4\n|\n37 3 -1 0 1 1 2 5 4\n|line 96: element 37 has -1 tags"
             "tangled|\n5 0.00062500000000000001 0.0011433883271788018 0\n|\n5 0.00062500000000000001 0.0035 0\n|line 98: cell 39 is tangled at its corner node 5")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 from)
  list(GET fields 2 to)
  list(GET fields 3 message)
  string(REPLACE "\\n" "\n" from "${from}")
  string(REPLACE "\\n" "\n" to "${to}")
  string(REPLACE "${from}" "${to}" broken "${graded_mesh}")
  if(broken STREQUAL graded_mesh)
    message(FATAL_ERROR "probe mesh ${name}: the line to change is not in meshes/chute-graded.msh")
  endif()
  file(WRITE ${probe_meshes}/${name}.msh "${broken}")
  granular_e2e(probe_mesh_${name}
    --exit 2 --stderr "mesh file '${probe_meshes}/${name}.msh' ${message}" --absent ${work}/probe_mesh_${name}
    -- ${granular} ${params}/chute-graded.prm --set "Chute flow/Number of meshes=1"
       --set "Chute flow/Mesh file=${probe_meshes}/${name}.msh" --output ${work}/probe_mesh_${name})
  set_tests_properties(e2e:probe_mesh_${name} PROPERTIES TIMEOUT 60)
endforeach()

# The fuzzer: seeded mutations of the shipped params/*.prm, each run with a
# timeout; exit in {0, 2, 3}, no signal, no hang, nothing written on exit 2.
# Each run costs ~1 s of CPU (most of it MPI and library start-up; a valid
# mutant runs its scene, ~2 s): 150 mutants take ~80 s on 2 idle cores.
add_test(NAME e2e:probe_fuzz_params
  COMMAND ${GRANULAR_PYTHON} ${probe}/fuzz_params.py --granular ${granular} --params ${params}
          --work ${work}/probe_fuzz_params --seed 11 --mutations 150)
set_tests_properties(e2e:probe_fuzz_params PROPERTIES LABELS "e2e" TIMEOUT 600)
