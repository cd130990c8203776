# End-to-end tests: run the `granular` executable on params/ files and on
# deliberately bad inputs; check summary.json figures and exit codes.
find_program(GRANULAR_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GRANULAR_PYTHON)
  find_program(GRANULAR_PYTHON NAMES python3 REQUIRED)
endif()
set(check ${GRANULAR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_run.py)
set(granular $<TARGET_FILE:granular>)
set(params ${CMAKE_SOURCE_DIR}/params)
set(e2e ${CMAKE_CURRENT_SOURCE_DIR})
set(work ${CMAKE_CURRENT_BINARY_DIR}/runs)

# granular_e2e(NAME CHECKS... -- COMMAND...): one ctest, run in a clean dir.
function(granular_e2e name)
  add_test(NAME e2e:${name}
    COMMAND ${CMAKE_COMMAND} -E env --unset=GRANULAR_NONE
            sh -c "rm -rf '${work}/${name}' && mkdir -p '${work}' && \"$@\"" sh ${check} ${ARGN})
  set_tests_properties(e2e:${name} PROPERTIES LABELS "e2e")
endfunction()

# The thesis' numbers (docs/theory/stability.md): lambda_c ~ 66 mm (Eq.
# 6.12), n(k_c) = 12.49 1/s, the root of Eq. 6.8 (tests/stability/
# thesis_values.cc evaluates the equation itself and finds it there).
granular_e2e(dispersion_thesis
  --exit 0 --file ${work}/dispersion_thesis dispersion.csv
  --file ${work}/dispersion_thesis dispersion.png
  --figure ${work}/dispersion_thesis lambda_c_mm 66.0 0.01
  --figure ${work}/dispersion_thesis n_c_per_s 12.49 0.005
  --figure ${work}/dispersion_thesis eta_Pa_s 1.95 1e-12
  -- ${granular} ${params}/dispersion-thesis.prm --output ${work}/dispersion_thesis)

# The (eta, g_eff) calibration reproduces the measured pair exactly.
granular_e2e(dispersion_calibrated
  --exit 0
  --figure ${work}/dispersion_calibrated k_c_per_mm 0.015 1e-5
  --figure ${work}/dispersion_calibrated n_c_per_s 1.67 1e-9
  -- ${granular} ${params}/dispersion-calibrated.prm --output ${work}/dispersion_calibrated)

# The same calibration for the box with the gas the DEM bed has: the
# Koch-Hill drag of the thesis' grains (anisotropic) and the vibration
# (Floquet exponents). The fitted box reproduces (66.7 mm, 1.67 1/s) by its
# own fastest mode (found by a separate maximisation); the (eta, g_eff) are
# regression figures of tests/stability/calibration_box.cc's fit: with drag
# alone 0.9937 Pa s and 0.6636 m/s^2 (the gas carries 93.2 % of the
# net-weight contrast), with the vibration 0.7906 and 0.6581.
granular_e2e(dispersion_gas
  --exit 0
  --figure ${work}/dispersion_gas box_lambda_c_mm 66.6667 1e-5
  --figure ${work}/dispersion_gas box_n_c_per_s 1.67 1e-8
  --figure ${work}/dispersion_gas eta_Pa_s 0.7906254 1e-5
  --figure ${work}/dispersion_gas g_eff_m_per_s2 0.6581127 1e-5
  --figure ${work}/dispersion_gas eta_drag_free_Pa_s 0.2899186 1e-5
  --file ${work}/dispersion_gas dispersion.png
  -- ${granular} ${params}/dispersion-gas.prm --output ${work}/dispersion_gas)
granular_e2e(dispersion_gas_drag_only
  --exit 0
  --figure ${work}/dispersion_gas_drag_only box_n_c_per_s 1.67 1e-8
  --figure ${work}/dispersion_gas_drag_only eta_Pa_s 0.9936600 1e-5
  --figure ${work}/dispersion_gas_drag_only g_eff_m_per_s2 0.6636193 1e-5
  -- ${granular} ${params}/dispersion-gas.prm --set "Finite box/Vibration amplitude=0"
     --output ${work}/dispersion_gas_drag_only)
granular_e2e(dispersion_gas_needs_box
  --exit 2 --stderr "set Enabled = true" --absent ${work}/dispersion_gas_needs_box
  -- ${granular} ${params}/dispersion-gas.prm --set "Finite box/Enabled=false"
     --output ${work}/dispersion_gas_needs_box)

# Viscosity from lambda_c (Eq. 6.12 inverted) via a command-line override.
granular_e2e(dispersion_from_wavelength
  --exit 0 --figure ${work}/dispersion_from_wavelength eta_Pa_s 1.95 0.02
  -- ${granular} ${params}/dispersion-thesis.prm --set "Viscosity/Source=from wavelength"
     --output ${work}/dispersion_from_wavelength)

# Under MPI the serial scene runs once and prints once.
find_program(MPIEXEC_PROGRAM NAMES mpirun mpiexec)
if(MPIEXEC_PROGRAM)
  granular_e2e(dispersion_mpi_two_ranks
    --exit 0 --once "scene dispersion"
    --figure ${work}/dispersion_mpi_two_ranks n_c_per_s 12.49 0.005
    -- ${MPIEXEC_PROGRAM} --allow-run-as-root --oversubscribe -np 2
       ${granular} ${params}/dispersion-thesis.prm --output ${work}/dispersion_mpi_two_ranks)
endif()

# Bad input: exit 2, a message naming the problem, nothing written.
granular_e2e(bad_unknown_entry
  --exit 2 --stderr "Heavy viscositty" --stderr "bad_entry.prm" --absent ${work}/bad_unknown_entry
  -- ${granular} ${e2e}/bad_entry.prm --output ${work}/bad_unknown_entry)
granular_e2e(bad_out_of_range
  --exit 2 --stderr "Solid fraction" --stderr "1.7" --absent ${work}/bad_out_of_range
  -- ${granular} ${e2e}/out_of_range.prm --output ${work}/bad_out_of_range)
granular_e2e(bad_unknown_scene
  --exit 2 --stderr "rayleigh_tailor" --stderr "dispersion" --absent ${work}/bad_unknown_scene
  -- ${granular} ${e2e}/unknown_scene.prm --output ${work}/bad_unknown_scene)
granular_e2e(bad_missing_file
  --exit 2 --stderr "does not exist" --absent ${work}/bad_missing_file
  -- ${granular} ${e2e}/no_such_file.prm --output ${work}/bad_missing_file)
granular_e2e(bad_override_range
  --exit 2 --stderr "Gravity" --absent ${work}/bad_override_range
  -- ${granular} ${params}/dispersion-thesis.prm --set "Media/Gravity=-3"
     --output ${work}/bad_override_range)
granular_e2e(bad_override_entry
  --exit 2 --stderr "Gravvity" --absent ${work}/bad_override_entry
  -- ${granular} ${params}/dispersion-thesis.prm --set "Media/Gravvity=3"
     --output ${work}/bad_override_entry)
granular_e2e(bad_unwritable_output
  --exit 2 --stderr "not writable"
  -- ${granular} ${params}/dispersion-thesis.prm --output /proc/granular-cannot-write-here)
granular_e2e(bad_inconsistent
  --exit 2 --stderr "Heavy particle density must exceed" --absent ${work}/bad_inconsistent
  -- ${granular} ${params}/dispersion-thesis.prm --set "Media/Light particle density=7000"
     --output ${work}/bad_inconsistent)
granular_e2e(bad_option
  --exit 2 --stderr "unknown option"
  -- ${granular} --frobnicate)

# Every parameter file in params/ that runs a scene is read and checked as a
# run would read it (entries, ranges, the output directory), and nothing is
# written: a typo in a long study's file shows here, not an hour into it.
# Files without `set Scene` are fragments included by others (the media's
# calibrations) or a study script's input, checked through those.
granular_e2e(check_only_bad_entry
  --exit 2 --stderr "Heavy viscositty" --absent ${work}/check_only_bad_entry
  -- ${granular} ${e2e}/bad_entry.prm --check --output ${work}/check_only_bad_entry)
file(GLOB granular_param_files CONFIGURE_DEPENDS ${params}/*.prm)
foreach(prm_file ${granular_param_files})
  file(STRINGS ${prm_file} scene_line REGEX "^ *set Scene *=")
  if(scene_line)
    get_filename_component(stem ${prm_file} NAME_WE)
    granular_e2e(check_params_${stem}
      --exit 0 --stdout "parameters valid" --absent ${work}/check_params_${stem}
      -- ${granular} ${prm_file} --check --output ${work}/check_params_${stem})
  endif()
endforeach()

# Informational commands.
granular_e2e(list_scenes --exit 0 --stdout "dispersion" -- ${granular} --list-scenes)
granular_e2e(version --exit 0 --stdout "granular 0." --stdout "git" -- ${granular} --version)
granular_e2e(print_parameters
  --exit 0 --stdout "Heavy particle density" --stdout "kg/m^3" --stdout "Double 1e-06...1 (inclusive)"
  -- ${granular} --print-parameters dispersion)
granular_e2e(print_parameters_markdown
  --exit 0 --stdout "| `Solid fraction` |"
  -- ${granular} --print-parameters dispersion --format markdown)

# The generated parameter reference in docs/ matches the code.
add_test(NAME e2e:parameter_docs_current
  COMMAND sh -c "d=$(mktemp -d) && cp -r '${CMAKE_SOURCE_DIR}/docs' \"$d/docs\" && mkdir -p \"$d/scripts\" && cp '${CMAKE_SOURCE_DIR}/scripts/generate-parameter-docs.sh' \"$d/scripts/\" && bash \"$d/scripts/generate-parameter-docs.sh\" '$<TARGET_FILE:granular>' && diff -r '${CMAKE_SOURCE_DIR}/docs/parameters' \"$d/docs/parameters\" && echo 'parameter docs are current'")
set_tests_properties(e2e:parameter_docs_current PROPERTIES LABELS "e2e")

# DEM shear cell, CI size (params/dem-shear-cell-tiny.prm, ~100 spheres, 5
# inertial numbers, ~20 s on one core): exits 0, writes calibration.prm, and
# its mu_s lies in [0.2, 0.45]. Published large-cell values at mu_p = 0.4-0.5
# are 0.35-0.40; this cell has only ~4 d of bulk between the walls, where
# wall layering lowers mu (0.29 here, 0.33 in the thicker default cell, see
# docs/theory/calibration.md §10), and its fit extrapolates from I = 0.01.
# The band still fails for frictionless spheres (mu_s ~ 0.1) and for an
# unphysical fit (mu_s at or above mu_p).
granular_e2e(dem_shear_cell_tiny
  --exit 0 --file ${work}/dem_shear_cell_tiny calibration.prm
  --file ${work}/dem_shear_cell_tiny calibration_samples.csv
  --figure ${work}/dem_shear_cell_tiny mu_s 0.325 0.3847
  -- ${granular} ${params}/dem-shear-cell-tiny.prm --output ${work}/dem_shear_cell_tiny)

# The continuum chute scene consumes that calibration.prm: a scene file that
# `include`s it by absolute path (made from chute_calibrated.prm.in) runs.
granular_e2e(chute_consumes_calibration
  --exit 0 --file ${work}/chute_consumes_calibration chute-profile.csv
  -- sh -c "sed 's|@FRAGMENT@|${work}/dem_shear_cell_tiny/calibration.prm|' '${e2e}/chute_calibrated.prm.in' > '${work}/chute_consumes_calibration.prm' && exec '${granular}' '${work}/chute_consumes_calibration.prm' --output '${work}/chute_consumes_calibration'")
set_tests_properties(e2e:chute_consumes_calibration PROPERTIES DEPENDS e2e:dem_shear_cell_tiny)

# dem_shear_cell failures: too few inertial numbers for the fit is bad input
# (exit 2, nothing written); no steady state within Maximum strain is a
# numerical failure (exit 3) that names the rate and keeps its series.
granular_e2e(bad_dem_shear_cell_rates
  --exit 2 --stderr "at least 4 distinct" --absent ${work}/bad_dem_shear_cell_rates
  -- ${granular} ${params}/dem-shear-cell-tiny.prm --set "Shear cell/Inertial numbers=0.1, 0.01, 0.1, 0.001"
     --output ${work}/bad_dem_shear_cell_rates)
granular_e2e(dem_shear_cell_time_limit
  --exit 3 --stderr "no steady state within the time limit" --stderr "I = 0.3"
  --file ${work}/dem_shear_cell_time_limit shear_cell_series_0.csv
  -- ${granular} ${params}/dem-shear-cell-tiny.prm --set "Shear cell/Minimum strain=0"
     --set "Shear cell/Maximum strain=1" --set "Shear cell/Check interval=1000"
     --output ${work}/dem_shear_cell_time_limit)

# Steady mu(I) chute flow against the Bagnold profile.
granular_e2e(chute_flow
  --exit 0 --below ${work}/chute_flow velocity_error_max_relative 1e-3
  --figure ${work}/chute_flow inertial_number_exact 0.1843 1e-3
  --file ${work}/chute_flow chute-profile.csv --file ${work}/chute_flow chute.pvd
  -- ${granular} ${params}/chute-flow.prm --output ${work}/chute_flow)
# tan(theta) >= mu_2: no steady solution -> exit 3, a clear message, summary kept.
granular_e2e(chute_flow_no_steady_state
  --exit 3 --stderr "no steady flow exists" --status ${work}/chute_flow_no_steady_state numerical_failure
  -- ${granular} ${params}/chute-flow.prm --set "Chute flow/Inclination=35"
     --output ${work}/chute_flow_no_steady_state)

# The chute on a mesh read from meshes/ (path relative to the .prm file),
# graded towards the free surface: with the 381 DoFs of the uniform 2 x 16
# chute_flow mesh (max error 2.30e-4 of u(h)) it measured 7.2e-5; demand
# half the uniform value, which a wrong grading or a mesh read upside
# down (coarse cells at the surface) cannot meet.
granular_e2e(chute_graded_mesh
  --exit 0 --below ${work}/chute_graded_mesh velocity_error_max_relative 1.15e-4
  --figure ${work}/chute_graded_mesh n_dofs 381 0
  -- ${granular} ${params}/chute-graded.prm --set "Chute flow/Number of meshes=1"
     --output ${work}/chute_graded_mesh)

granular_e2e(bad_mesh_file
  --exit 2 --stderr "Chute flow/Mesh file: file 'no-such.msh' not found" --absent ${work}/bad_mesh_file
  -- ${granular} ${params}/chute-flow.prm --set "Chute flow/Mesh file=no-such.msh"
     --output ${work}/bad_mesh_file)

# Plane shear of a mu(I) layer at imposed normal stress:
# I = 40 1/s * 0.5 mm / sqrt(100 Pa / 2450 kg/m^3) = 0.098995 and
# mu(I) = 0.38 + 0.26/(0.279/I + 1) = 0.448093 by hand. The FE tau/P must
# equal it to the regularisation error (eps/rate)^2/2 = 3e-10 (bound 1e-8);
# without the imposed P the law would see the pressure floor and fail both.
granular_e2e(plane_shear
  --exit 0 --below ${work}/plane_shear friction_error_max_relative 1e-8
  --below ${work}/plane_shear velocity_error_max_relative 1e-8
  --figure ${work}/plane_shear friction_fe 0.448093 1e-5
  --figure ${work}/plane_shear inertial_number_fe 0.098995 1e-5
  --figure ${work}/plane_shear solid_fraction_exact 0.580201 1e-5
  --file ${work}/plane_shear plane-shear-profile.csv --file ${work}/plane_shear plane-shear.pvd
  -- ${granular} ${params}/plane-shear.prm --output ${work}/plane_shear)

# Regularised Bingham channel against the plug solution:
# eps = 1e-3 1/s, 32 cells: measured 4.1e-4 max relative error, bound 1e-3
# (the eps error alone is ~0.4 eps/(1/s); a wrong plug or drive gives O(1)).
granular_e2e(bingham_poiseuille
  --exit 0 --below ${work}/bingham_poiseuille velocity_error_max_relative 1e-3
  --figure ${work}/bingham_poiseuille plug_half_width_m 0.125 1e-12
  --figure ${work}/bingham_poiseuille bingham_number 0.75 1e-12
  --file ${work}/bingham_poiseuille bingham-profile.csv
  -- ${granular} ${params}/bingham-poiseuille.prm --output ${work}/bingham_poiseuille)

# The eps study (eps = 1e-1 ... 1e-4, 16/32/64 cells, ~5 s): the error falls
# like eps; the observed rate on the finest mesh must lie in [0.85, 1.15]
# (measured 1.03), and the smallest-eps error must be below 1e-4 (measured 4.1e-5).
granular_e2e(bingham_epsilon_study
  --exit 0 --figure ${work}/bingham_epsilon_study observed_epsilon_rate_max 1.0 0.15
  --below ${work}/bingham_epsilon_study velocity_error_max_relative 1e-4
  --file ${work}/bingham_epsilon_study bingham-epsilon-study.csv
  -- ${granular} ${params}/bingham-epsilon-study.prm --output ${work}/bingham_epsilon_study)

# A yield stress at or above G H (Bingham number >= 3) leaves no flow: bad
# input, exit 2, nothing written.
granular_e2e(bad_bingham_plug_fills_channel
  --exit 2 --stderr "the plug fills the channel" --absent ${work}/bad_bingham_plug_fills_channel
  -- ${granular} ${params}/bingham-poiseuille.prm --set "Rheology/Bingham/Yield stress=2.5"
     --output ${work}/bad_bingham_plug_fills_channel)

# DEM chute (thesis ch. 2, Silbert et al. 2001 set-up), CI size: 392 spheres,
# 6 d x 6 d, depth 9.8 d, theta = 24 deg, ~20 s CPU. Two runs measured bulk
# phi 0.571 and 0.573 (thesis 0.55, Silbert et al. 0.56-0.58): 3 %. The
# momentum balance tau/sigma_zz = tan(theta) holds only in steady flow; this
# thin layer still accelerates slowly (0.411, i.e. -7.6 %), hence 10 %: the
# kinetic stress alone or a wrong stress index misses by far more. Bagnold
# shape: rms residual 1.5 % of u_s (bound 5 %; a linear or plug profile gives
# > 10 %). DEM/continuum surface velocity with calibration-glass-beads.prm:
# 0.90, band +-25 % (the continuum has no finite-depth h_stop effect).
granular_e2e(dem_chute_tiny
  --exit 0 --file ${work}/dem_chute_tiny dem-chute-profile.csv
  --file ${work}/dem_chute_tiny dem-chute-cg.csv --file ${work}/dem_chute_tiny dem-chute.pvd
  --figure ${work}/dem_chute_tiny solid_fraction_bulk 0.572 0.03
  --figure ${work}/dem_chute_tiny friction_tau_over_szz 0.4452 0.1
  --below ${work}/dem_chute_tiny bagnold_residual_rms_relative 0.05
  --figure ${work}/dem_chute_tiny velocity_ratio_dem_to_continuum 0.9 0.25
  --figure ${work}/dem_chute_tiny flow_depth_d 9.82 0.05
  -- ${granular} ${params}/dem-chute-tiny.prm --output ${work}/dem_chute_tiny)

# A calibration for other grains than the DEM's is bad input (exit 2).
# SIGTERM / SIGINT in a long DEM run (a batch system's time limit, Ctrl-C):
# exit 143 / 130, summary.json "interrupted" with the figures reached, and
# the series, a last snapshot and the DEM state (DemSystem checkpoint) kept.
granular_e2e(dem_chute_sigterm
  --exit 143 --status ${work}/dem_chute_sigterm interrupted --stderr "stopped by SIGTERM"
  --file ${work}/dem_chute_sigterm dem-chute-series.csv --file ${work}/dem_chute_sigterm dem-chute-state.ckp
  --file ${work}/dem_chute_sigterm dem-chute.pvd
  --above ${work}/dem_chute_sigterm time_reached_tau 0 --above ${work}/dem_chute_sigterm layering_order_bulk 0
  -- ${GRANULAR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/probe/interrupt.py --signal TERM --after 3
     --dir ${work}/dem_chute_sigterm
     -- ${granular} ${params}/dem-chute-tiny.prm --set "DEM chute/Maximum time=100000"
        --output ${work}/dem_chute_sigterm)
granular_e2e(dem_shear_cell_sigint
  --exit 130 --status ${work}/dem_shear_cell_sigint interrupted --stderr "stopped by SIGINT"
  --file ${work}/dem_shear_cell_sigint dem-shear-cell-state.ckp
  --above ${work}/dem_shear_cell_sigint time_reached_s 0
  -- ${GRANULAR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/probe/interrupt.py --signal INT --after 3
     --dir ${work}/dem_shear_cell_sigint
     -- ${granular} ${params}/dem-shear-cell-tiny.prm --set "Shear cell/Maximum strain=10000"
        --output ${work}/dem_shear_cell_sigint)
granular_e2e(bad_dem_chute_calibration
  --exit 2 --stderr "Grain diameter" --absent ${work}/bad_dem_chute_calibration
  -- ${granular} ${params}/dem-chute-tiny.prm --set "Rheology/mu(I)/Grain diameter=0.5e-3"
     --output ${work}/bad_dem_chute_calibration)

# Start-up from rest of the mu(I) chute, adaptive BDF2,
# against the 1D ARKode reference (200 cells, rtol 1e-10). Errors relative to
# the Bagnold surface velocity 0.56 m/s, max over the 20 output times:
# measured surface 3.5e-4, profile L2 3.8e-4 (the 16-cell FE spatial error;
# steady chute_flow: 2e-4 max). Bound 1e-3: BDF1 with the same step control
# gives 5.8e-3 / 3.9e-3, a wrong mass or history term more.
granular_e2e(chute_startup
  --exit 0 --below ${work}/chute_startup surface_error_max_relative 1e-3
  --below ${work}/chute_startup profile_error_l2_max_relative 1e-3
  # Regression guard, no independent value: the 1D reference's u(h) at
  # t = 1 s as measured (tests/continuum/test_chute_startup_reference.cc
  # validates that solver against exact solutions); 1e-4 lets through only
  # a change of its grid, tolerance or of the parameters it receives.
  --figure ${work}/chute_startup final_surface_velocity_reference_m_per_s 0.445091 1e-4
  --file ${work}/chute_startup chute-startup-errors.csv --file ${work}/chute_startup chute-startup-series.csv
  --file ${work}/chute_startup chute-startup-surface.png --file ${work}/chute_startup chute-startup.pvd
  --file ${work}/chute_startup checkpoint/state
  -- ${granular} ${params}/chute-startup.prm --output ${work}/chute_startup)
# Checkpoint and restart (tests/e2e/probe/checkpoint_probe.py): a run to
# 0.5 s (checkpoint at step 50) resumed to 1 s, also after a kill right
# after the checkpoint renames, gives the uninterrupted run's key figures,
# errors and series; damaged checkpoints (truncated, emptied, overwritten or
# missing files, 'time abc', 'time_step nan', 'step_number -5'), End time
# not after the checkpoint and changed result-relevant entries are refused
# with exit 2 naming the file or entry, the directory left as it was.
add_test(NAME e2e:chute_startup_resume
  COMMAND ${GRANULAR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/probe/checkpoint_probe.py --granular ${granular}
          --params ${params} --work ${work}/chute_startup_resume)
set_tests_properties(e2e:chute_startup_resume PROPERTIES LABELS "e2e" TIMEOUT 900)
# Collapse: one Newton iteration never meets 1e-9, every attempt is rejected;
# 1e-3 -> 5e-4 -> 2.5e-4 -> 1.25e-4 < 2e-4: exit 3 with t, dt and residuals.
granular_e2e(chute_startup_collapse
  --exit 3 --stderr "time step collapsed at t = 0 s" --stderr "Minimum time step"
  --stderr "residual" --status ${work}/chute_startup_collapse numerical_failure
  --file ${work}/chute_startup_collapse chute-startup.pvd
  -- ${granular} ${params}/chute-startup.prm --set "Stokes solver/Maximum nonlinear iterations=1"
     --set "Time stepping/Minimum time step=2e-4" --output ${work}/chute_startup_collapse)
# Time-accuracy study, dt = 8, 4, 2, 1 ms. mu(I): measured self-convergence
# orders 1.99 then 1.64 (last pair, the figure): order reduction by the
# regularised yield front (docs/theory/continuum.md, Time stepping); BDF1
# gives 0.97, so [1.40, 1.89] separates the schemes. Newtonian layer (smooth
# in time): measured 2.13 then 2.05 for dt = 4 ... 0.5 ms; bound 2 +- 0.2.
# 1.645 is a regression guard (the measured order; no theory predicts it
# for the regularised front): its 15 % defends the BDF2 scheme against
# BDF1-like behaviour, not the digits.
granular_e2e(chute_startup_convergence
  --exit 0 --figure ${work}/chute_startup_convergence observed_order_time 1.645 0.15
  --file ${work}/chute_startup_convergence chute-startup-convergence.csv
  --file ${work}/chute_startup_convergence chute-startup-convergence.png
  -- ${granular} ${params}/chute-startup-convergence.prm --output ${work}/chute_startup_convergence)
granular_e2e(chute_startup_convergence_newtonian
  --exit 0 --figure ${work}/chute_startup_convergence_newtonian observed_order_time 2.0 0.1
  -- ${granular} ${params}/chute-startup-convergence.prm --set "Rheology/Law=newtonian"
     --set "Chute startup/Time step study=4e-3, 2e-3, 1e-3, 5e-4"
     --output ${work}/chute_startup_convergence_newtonian)
# A study step that does not divide the output interval is bad input.
granular_e2e(bad_chute_startup_study_step
  --exit 2 --stderr "Time step study" --absent ${work}/bad_chute_startup_study_step
  -- ${granular} ${params}/chute-startup-convergence.prm --set "Chute startup/Time step study=3e-3"
     --output ${work}/bad_chute_startup_study_step)

# Ill-posedness refinement test (Barker et al. 2015) on 4 and 8 cells (the
# 16-cell level of params/chute-ill-posedness.prm takes minutes, see
# docs/validation): at I = 0.0101 < I_1^N the plain law's perturbation
# decays on 4 cells (growth rate 0.18 1/s) but blows up on 8 (A > 0.05 at
# t = 0.04 s, growth rate ~107 1/s); the Barker-Gray law stays bounded and
# its end state converges to its Bagnold profile (A 1.8e-3 -> 6.5e-4, the
# O(h^1.5) spatial error).
granular_e2e(chute_ill_posedness
  --exit 0
  --figure ${work}/chute_ill_posedness well_posedness_indicator_plain 0.05994 1e-3
  --above ${work}/chute_ill_posedness bercovier_engelman_blown_up_runs 0.5
  --above ${work}/chute_ill_posedness bercovier_engelman_amplitude_ratio_finest_to_coarsest 10
  --above ${work}/chute_ill_posedness bercovier_engelman_growth_rate_finest_per_s 20
  --below ${work}/chute_ill_posedness bercovier_engelman_growth_rate_coarsest_per_s 1
  --below ${work}/chute_ill_posedness barker_gray_blown_up_runs 0.5
  --below ${work}/chute_ill_posedness barker_gray_amplitude_ratio_finest_to_coarsest 0.5
  --below ${work}/chute_ill_posedness barker_gray_growth_rate_finest_per_s 1
  --file ${work}/chute_ill_posedness chute-ill-posedness.csv
  --file ${work}/chute_ill_posedness chute-ill-posedness-series.csv
  --file ${work}/chute_ill_posedness chute-ill-posedness-amplitude.png
  --file ${work}/chute_ill_posedness chute-ill-posedness-barker-gray-8.pvd
  -- ${granular} ${params}/chute-ill-posedness.prm --set "Chute ill-posedness/Mesh sequence=4, 8"
     --output ${work}/chute_ill_posedness)
# A scene that needs mu(I) refuses another law before writing anything.
granular_e2e(bad_chute_ill_posedness_law
  --exit 2 --stderr "chute_ill_posedness needs mu(I)" --absent ${work}/bad_chute_ill_posedness_law
  -- ${granular} ${params}/chute-ill-posedness.prm --set "Rheology/Law=newtonian"
     --output ${work}/bad_chute_ill_posedness_law)

# dem_shear_cell with Hertz material data (the fingering heavy medium): the
# contact law is wired and the Hertz tangent stiffness at F = P d^2,
# 2 Y* sqrt(R* delta)/(P d) with Y* = E/(2(1 - nu^2)), R* = d/4, is the hand
# value 216.675 (E = 5 MPa, nu = 0.2, P = 1 kPa); the run then stops at the
# time limit (exit 3), so this costs only the compaction (~5 s CPU).
granular_e2e(dem_shear_cell_hertz
  --exit 3 --stdout "hertz, dt = " --stdout "k_n/(P d) = 216.675"
  --stderr "no steady state within the time limit"
  -- ${granular} ${params}/dem-shear-cell-heavy.prm --set "Shear cell/Minimum strain=0"
     --set "Shear cell/Maximum strain=1" --set "Shear cell/Check interval=1000"
     --output ${work}/dem_shear_cell_hertz)

# The continuum chute_flow scene at the default DEM chute's measured depth and
# phi with calibration-glass-beads.prm (docs/theory/dem.md §11): the FE surface
# velocity 0.48075 m/s against the DEM's 0.4758 (ratio 0.99). Checked: the
# exact I(theta) = 0.14347 by hand from the fragment's mu_s, mu_2, I_0, and
# the FE within its measured 2.3e-4 of the Bagnold profile (bound 1e-3).
granular_e2e(chute_dem_comparison
  --exit 0 --figure ${work}/chute_dem_comparison inertial_number_exact 0.14347 1e-4
  --figure ${work}/chute_dem_comparison surface_velocity_m_per_s 0.48075 1e-3
  --below ${work}/chute_dem_comparison velocity_error_max_relative 1e-3
  -- ${granular} ${params}/chute-dem-comparison.prm --output ${work}/chute_dem_comparison)

# Output format = both: the PVTU series and the collective HDF5 file with
# its XDMF description next to it (the .h5 contents are checked in
# tests/continuum/test_hdf5_output.cc); the figures stay those of the default run.
granular_e2e(bingham_poiseuille_hdf5
  --exit 0 --below ${work}/bingham_poiseuille_hdf5 velocity_error_max_relative 1e-3
  --file ${work}/bingham_poiseuille_hdf5 bingham_0000.h5 --file ${work}/bingham_poiseuille_hdf5 bingham_0000.xdmf
  --file ${work}/bingham_poiseuille_hdf5 bingham.pvd
  -- ${granular} ${params}/bingham-poiseuille.prm --set "Bingham Poiseuille/Output format=both"
     --output ${work}/bingham_poiseuille_hdf5)

# Probe cases (hostile input, corrupt files, signals, the fuzzer).
include(probe_cases.cmake)
# The two-phase Rayleigh-Taylor scene.
include(rayleigh_taylor.cmake)
include(dem_fingering.cmake)

# The harness itself: a command whose MPI start-up fails is run again (twice
# at most), a command that fails on its own is not.
granular_e2e(harness_mpi_start_retried
  --exit 0 --stdout started
  -- ${GRANULAR_PYTHON} ${e2e}/probe/fail_mpi_start.py ${work}/harness_mpi_start_retried 2)
granular_e2e(harness_mpi_start_gives_up
  --exit 1 -- ${GRANULAR_PYTHON} ${e2e}/probe/fail_mpi_start.py ${work}/harness_mpi_start_gives_up 3)
granular_e2e(harness_own_failure_not_retried
  --exit 1 -- ${GRANULAR_PYTHON} ${e2e}/probe/fail_mpi_start.py ${work}/harness_own_failure_not_retried 1 --plain)
include(reliability.cmake)
include(intruder.cmake)
include(intruder_vibrated.cmake)
include(house.cmake)
