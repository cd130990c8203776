# End-to-end tests of the rayleigh_taylor scene (docs/theory/two_phase.md).
# Included from CMakeLists.txt, which defines granular_e2e() and the paths.
set(rt ${CMAKE_CURRENT_SOURCE_DIR}/rayleigh_taylor)

# Single-mode Newtonian growth, Stokes limit, against the stability module's
# creeping-flow growth rate for the same box (finite layers, no-slip base,
# free-slip lid, free-slip side walls: exact for cosine modes), 3.5504 1/s.
# Level 3 (1.25 mm at the interface), w = 1 mm, dt <= 20 ms: measured
# -1.73 %; the refinement study (docs/theory/two_phase.md §8) goes -3.65 %
# (level 2, w 2 mm) -> -1.73 % -> -1.29 % (level 4, w 0.5 mm) -> -0.77 %
# (level 4, dt 5 ms). The test guards 2.5 %, above the measured error of
# this resolution and below that of the next coarser one. Each phase's
# volume is conserved to the solver tolerance (measured 1.6e-10).
# The theory figure 3.5504 is the stability module's own output (its
# 8x8 layered solver is checked in tests/stability against the closed form
# and the thin- and thick-layer limits): a regression guard, to 1e-9, that
# the scene hands the theory the right box, walls and driving gravity.
granular_e2e(rayleigh_taylor_stokes_single_mode
  --exit 0
  --figure ${work}/rayleigh_taylor_stokes_single_mode seeded_mode_n_theory_per_s 3.550371716745188 1e-9
  --above ${work}/rayleigh_taylor_stokes_single_mode seeded_mode_relative_error -0.025
  --below ${work}/rayleigh_taylor_stokes_single_mode seeded_mode_relative_error 0.025
  --below ${work}/rayleigh_taylor_stokes_single_mode volume_error_heavy 1e-8
  --below ${work}/rayleigh_taylor_stokes_single_mode volume_error_light 1e-8
  # Y with the whole contrast (the DEM's and the thesis' definition) against
  # the scene's own Y from the net weight difference: g / g_eff.
  --ratio ${work}/rayleigh_taylor_stokes_single_mode Y_linear_regime_median_full_contrast Y_linear_regime_median
    53.0892 53.0893
  --ratio ${work}/rayleigh_taylor_stokes_single_mode Y_at_onset_full_contrast Y_at_onset 53.0892 53.0893
  --file ${work}/rayleigh_taylor_stokes_single_mode statistics.csv
  --file ${work}/rayleigh_taylor_stokes_single_mode interface.csv
  --file ${work}/rayleigh_taylor_stokes_single_mode spectrum.csv
  --file ${work}/rayleigh_taylor_stokes_single_mode growth-rates.csv
  --file ${work}/rayleigh_taylor_stokes_single_mode rayleigh-taylor.pvd
  -- ${granular} ${rt}/single-mode.prm --set "Adaptive refinement/Maximum level=3"
     --set "Initial interface/Width=0.001" --output ${work}/rayleigh_taylor_stokes_single_mode)

# The same mode with inertia (Navier-Stokes, BDF2 TimeStepper, Cahouet-Chabard
# Schur preconditioner): the theory with inertia gives 1.6700 1/s. From rest
# the growing eigenmode dominates after ~0.8 s; the fit uses 0.8 s on and
# A < 0.05 lambda (linear). Level 2 (2.5 mm), w 2 mm: measured -4.35 %
# (docs/theory/two_phase.md §8); the band [-6 %, +2 %] holds that figure
# with the run-to-run margin of a different BLAS and catches a sign error
# or a lost inertia term (the Stokes rate of this mode is 3.55 1/s). The
# theory figure is a regression guard as above.
granular_e2e(rayleigh_taylor_inertia_single_mode
  --exit 0
  --figure ${work}/rayleigh_taylor_inertia_single_mode seeded_mode_n_theory_per_s 1.6699998542492605 1e-9
  --above ${work}/rayleigh_taylor_inertia_single_mode seeded_mode_relative_error -0.06
  --below ${work}/rayleigh_taylor_inertia_single_mode seeded_mode_relative_error 0.02
  --below ${work}/rayleigh_taylor_inertia_single_mode volume_error_heavy 1e-5
  -- ${granular} ${rt}/single-mode.prm --set "Time stepping/Inertia=true" --set "Time stepping/End time=1.5"
     --set "Rayleigh-Taylor/Fit start time=0.8" --set "Rayleigh-Taylor/Fit amplitude limit=0.05"
     --set "Rayleigh-Taylor/Output interval=0.1" --output ${work}/rayleigh_taylor_inertia_single_mode)

# Two ranks give the one-rank growth rate (to the solver tolerances).
if(MPIEXEC_PROGRAM)
  granular_e2e(rayleigh_taylor_mpi_two_ranks
    --exit 0 --once "scene rayleigh_taylor"
    --same ${work}/rayleigh_taylor_mpi_one_rank ${work}/rayleigh_taylor_mpi_two_ranks seeded_mode_n_per_s 1e-6
    --same ${work}/rayleigh_taylor_mpi_one_rank ${work}/rayleigh_taylor_mpi_two_ranks volume_heavy_final_m 1e-9
    -- sh -c "'${granular}' '${rt}/single-mode.prm' --set 'Time stepping/End time=0.3' --output '${work}/rayleigh_taylor_mpi_one_rank' > /dev/null && '${MPIEXEC_PROGRAM}' --allow-run-as-root --oversubscribe -np 2 '${granular}' '${rt}/single-mode.prm' --set 'Time stepping/End time=0.3' --output '${work}/rayleigh_taylor_mpi_two_ranks'")
endif()

# The same code in 3D: a slab between front and back walls, one step level.
granular_e2e(rayleigh_taylor_3d
  --exit 0 --below ${work}/rayleigh_taylor_3d volume_error_heavy 1e-8
  -- ${granular} ${rt}/single-mode.prm --set "Rayleigh-Taylor/Dimension=3" --set "Rayleigh-Taylor/Coarse cells=8, 1, 8"
     --set "Rayleigh-Taylor/Depth=0.025" --set "Adaptive refinement/Maximum level=1" --set "Time stepping/End time=0.1"
     --output ${work}/rayleigh_taylor_3d)

# The same mode seeded from a profile file (time_s, x_m, z_m at 118 points,
# as a dem_fingering run's interface.csv; a second, larger time's rows must
# be ignored) instead of the Function, both run here: measured n = 3.420796
# against the Function run's 3.420748 (1.4e-5 apart; relative error against
# the theory -3.6496 % and -3.6510 %, level 2, w 2 mm). Bounds: the two rates
# within 1e-4, the interpolation error of the 118 points; and the error
# against the theory within the Function run's -3.651 % +-0.05 points.
granular_e2e(rayleigh_taylor_profile_file_single_mode
  --exit 0
  --same ${work}/rayleigh_taylor_profile_function_single_mode ${work}/rayleigh_taylor_profile_file_single_mode
    seeded_mode_n_per_s 1e-4
  --above ${work}/rayleigh_taylor_profile_file_single_mode seeded_mode_relative_error -0.0370
  --below ${work}/rayleigh_taylor_profile_file_single_mode seeded_mode_relative_error -0.0360
  --parameter ${work}/rayleigh_taylor_profile_file_single_mode "Initial interface/Profile file"
    ${rt}/single-mode-profile.csv
  -- sh -c "'${granular}' '${rt}/single-mode.prm' --output '${work}/rayleigh_taylor_profile_function_single_mode' > /dev/null && '${granular}' '${rt}/single-mode.prm' --set 'Initial interface/Function=0.1' --set 'Initial interface/Profile file=${rt}/single-mode-profile.csv' --output '${work}/rayleigh_taylor_profile_file_single_mode'")
granular_e2e(rayleigh_taylor_bad_profile_file
  --exit 2 --stderr "Initial interface/Profile file" --absent ${work}/rayleigh_taylor_bad_profile_file
  -- ${granular} ${rt}/single-mode.prm --set "Rayleigh-Taylor/Width=0.1"
     --set "Initial interface/Profile file=${rt}/single-mode-profile.csv"
     --output ${work}/rayleigh_taylor_bad_profile_file)

# Bad input: exit 2, the entry named, nothing written.
granular_e2e(rayleigh_taylor_bad_cells
  --exit 2 --stderr "Coarse cells" --absent ${work}/rayleigh_taylor_bad_cells
  -- ${granular} ${rt}/single-mode.prm --set "Rayleigh-Taylor/Coarse cells=10, 10, 10"
     --output ${work}/rayleigh_taylor_bad_cells)
granular_e2e(rayleigh_taylor_bad_side
  --exit 2 --stderr "unknown side 'lefty'" --absent ${work}/rayleigh_taylor_bad_side
  -- ${granular} ${rt}/single-mode.prm --set "Rayleigh-Taylor/Boundary conditions=lefty: no slip"
     --output ${work}/rayleigh_taylor_bad_side)
granular_e2e(rayleigh_taylor_bad_function
  --exit 2 --stderr "Initial interface/Function" --absent ${work}/rayleigh_taylor_bad_function
  -- ${granular} ${rt}/single-mode.prm --set "Initial interface/Function=0.1 + sin(" 
     --output ${work}/rayleigh_taylor_bad_function)
granular_e2e(rayleigh_taylor_bad_cfl
  --exit 2 --stderr "CFL number" --absent ${work}/rayleigh_taylor_bad_cfl
  -- ${granular} ${rt}/single-mode.prm --set "Time stepping/CFL number=0" --output ${work}/rayleigh_taylor_bad_cfl)

# Stiff and extreme cases, each the single-mode Stokes run (level 2, w 2 mm)
# with one property pushed to an end of its range. The base case's error
# against the theory at this resolution is -3.65 %; a change that leaves the
# physics scale-free (Stokes flow is linear in the driving weight and in
# 1/eta) must leave that error where it is. Measured: density ratio 1.001
# -3.54 %, 100 -3.56 %; viscosity ratio 1e4 and 1e-4 -3.04 %; a 1e-6 lambda
# perturbation -3.08 %. The band [-4.5 %, -2.5 %] is that error with +-1 %
# for the interface's smearing, which does not scale away (it matters most
# for the viscosity contrast, where it mixes 0.003 with 29 Pa s).
set(rt_same_error --above @DIR@ seeded_mode_relative_error -0.045 --below @DIR@ seeded_mode_relative_error -0.025)
function(rt_extreme name)
  string(REPLACE "@DIR@" "${work}/${name}" checks "${rt_same_error}")
  granular_e2e(${name} --exit 0 ${checks} --below ${work}/${name} volume_error_heavy 1e-4
    -- ${granular} ${rt}/single-mode.prm ${ARGN} --output ${work}/${name})
endfunction()
# Density ratio 1.001 (light 5994 against 6000 kg/m^3): n = 0.0061 1/s, the
# steps 500 times longer.
rt_extreme(rayleigh_taylor_density_ratio_1001
  --set "Light medium/Particle density=5994" --set "Time stepping/End time=350"
  --set "Time stepping/Initial time step=3" --set "Time stepping/Maximum time step=12"
  --set "Rayleigh-Taylor/Output interval=12")
# Density ratio 100 (light 60 kg/m^3): n = 6.0 1/s.
rt_extreme(rayleigh_taylor_density_ratio_100
  --set "Light medium/Particle density=60" --set "Time stepping/End time=0.36"
  --set "Time stepping/Initial time step=0.003" --set "Time stepping/Maximum time step=0.012"
  --set "Rayleigh-Taylor/Output interval=0.012")
# Viscosity ratio 1e4 across the interface, both ways (29 and 0.0029 Pa s):
# n = 0.071 1/s.
set(rt_slow --set "Time stepping/End time=30" --set "Time stepping/Initial time step=0.25"
  --set "Time stepping/Maximum time step=1" --set "Rayleigh-Taylor/Output interval=1")
rt_extreme(rayleigh_taylor_viscosity_ratio_1e4 ${rt_slow}
  --set "Heavy medium/Rheology/Newtonian/Viscosity=28.99186"
  --set "Light medium/Rheology/Newtonian/Viscosity=0.002899186")
rt_extreme(rayleigh_taylor_viscosity_ratio_1em4 ${rt_slow}
  --set "Heavy medium/Rheology/Newtonian/Viscosity=0.002899186"
  --set "Light medium/Rheology/Newtonian/Viscosity=28.99186")
# A perturbation of 1e-6 lambda (67 nm): the growth is still measured.
rt_extreme(rayleigh_taylor_tiny_perturbation
  --set "Initial interface/Function=0.1 + 6.66667e-8*cos(6*pi*x/0.2)")

# A yield stress far above the driving stress (1000 Pa against ~30 Pa):
# nothing moves. Measured v_rms 1.4e-9 m/s (the creep of the viscosity cap,
# 1e5 Pa s) where the same run without yield stress reaches ~1e-4 m/s; the
# interface keeps its initial amplitude to 6e-6 and no mode counts as
# growing.
set(rt_bingham)
foreach(medium "Heavy medium" "Light medium")
  list(APPEND rt_bingham --set "${medium}/Rheology/Law=bingham" --set "${medium}/Rheology/Regularization=viscosity cap"
    --set "${medium}/Rheology/Bingham/Yield stress=1000" --set "${medium}/Rheology/Bingham/Plastic viscosity=0.2899186")
endforeach()
granular_e2e(rayleigh_taylor_locked_by_yield_stress
  --exit 0 --figure ${work}/rayleigh_taylor_locked_by_yield_stress fingering 0 0
  --below ${work}/rayleigh_taylor_locked_by_yield_stress v_rms_max 1e-7
  --ratio ${work}/rayleigh_taylor_locked_by_yield_stress interface_amplitude_final_m interface_amplitude_initial_m
    0.9999 1.0001
  -- ${granular} ${rt}/single-mode.prm ${rt_bingham} --output ${work}/rayleigh_taylor_locked_by_yield_stress)

# A numerical failure is detected, reported and keeps what was written: one
# Newton iteration per step cannot meet the tolerance, the step is halved
# three times and then falls below the Minimum time step: exit 3, status
# numerical_failure, the statistics and fields of the last good state kept.
granular_e2e(rayleigh_taylor_time_step_collapse
  --exit 3 --stderr "time step collapsed" --status ${work}/rayleigh_taylor_time_step_collapse numerical_failure
  --file ${work}/rayleigh_taylor_time_step_collapse statistics.csv
  --file ${work}/rayleigh_taylor_time_step_collapse rayleigh-taylor.pvd
  -- ${granular} ${rt}/single-mode.prm --set "Time stepping/Inertia=true" --set "Time stepping/End time=1.5"
     --set "Stokes solver/Maximum nonlinear iterations=1" --set "Time stepping/Minimum time step=1e-3"
     --output ${work}/rayleigh_taylor_time_step_collapse)

# A phase field that leaves its bounds is a numerical failure, not bad
# input: a nearly inviscid bed (0.001 Pa s) held by a strong drag (the Darcy
# regime) on 5 mm cells grows a tangential velocity jump at the interface that
# the Q2 velocity cannot resolve, and the phase field's over- and undershoot
# grow by ~0.03 a step until, at t = 11 s, they reach 0.53. Before the
# check the analysis then met "empty" samples and the run ended with exit 2
# (bad input), deleting every file; now exit 3 names the bounds and keeps the
# series and fields written so far.
granular_e2e(rayleigh_taylor_phase_field_out_of_bounds
  --exit 3 --stderr "the phase field left [-0.5, 1.5]"
  --status ${work}/rayleigh_taylor_phase_field_out_of_bounds numerical_failure
  --file ${work}/rayleigh_taylor_phase_field_out_of_bounds statistics.csv
  --file ${work}/rayleigh_taylor_phase_field_out_of_bounds rayleigh-taylor.pvd
  -- ${granular} ${rt}/single-mode.prm --set "Fluidization/Drag on grain motion=prescribed"
     --set "Fluidization/Heavy drag coefficient=1e5" --set "Fluidization/Light drag coefficient=1e5"
     --set "Heavy medium/Rheology/Newtonian/Viscosity=0.001" --set "Light medium/Rheology/Newtonian/Viscosity=0.001"
     --set "Time stepping/End time=11" --set "Time stepping/Maximum time step=0.39"
     --set "Rayleigh-Taylor/Output interval=0.5" --set "Adaptive refinement/Maximum level=1"
     --output ${work}/rayleigh_taylor_phase_field_out_of_bounds)

# SIGTERM mid-run (a batch system's time limit): exit 143, summary.json
# "interrupted", and the statistics, spectra and fields recorded so far
# written, not lost.
granular_e2e(rayleigh_taylor_sigterm
  --exit 143 --status ${work}/rayleigh_taylor_sigterm interrupted --stderr "stopped by SIGTERM"
  --file ${work}/rayleigh_taylor_sigterm statistics.csv --file ${work}/rayleigh_taylor_sigterm spectrum.csv
  --file ${work}/rayleigh_taylor_sigterm rayleigh-taylor.pvd --file ${work}/rayleigh_taylor_sigterm checkpoint/manifest
  -- ${GRANULAR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/probe/interrupt.py --signal TERM --after 3
     --dir ${work}/rayleigh_taylor_sigterm
     -- ${granular} ${rt}/single-mode.prm --set "Time stepping/End time=60"
        --set "Time stepping/Checkpoint interval=1000000" --output ${work}/rayleigh_taylor_sigterm)

# Restart = uninterrupted (inertia: the BDF2 stepper's history, the phase's
# two levels, the adapted mesh and the series all travel in the checkpoint):
# 0.6 s in one go against 0.3 s, then a resume to 0.6 s. Measured: the same
# steps and FGMRES iterations, growth rate and amplitude to 1e-14. A
# temporary file that a killed writer (a dead pid) left is removed on the
# resume.
set(rt_restart_cmd "'${granular}' '${rt}/single-mode.prm' --set 'Time stepping/Inertia=true' --set 'Time stepping/Checkpoint interval=4'")
granular_e2e(rayleigh_taylor_restart
  --exit 0 --stdout "resumed from the checkpoint at t = 0.3 s"
  --same ${work}/rayleigh_taylor_uninterrupted ${work}/rayleigh_taylor_restart steps 0
  --same ${work}/rayleigh_taylor_uninterrupted ${work}/rayleigh_taylor_restart linear_iterations 0
  --same ${work}/rayleigh_taylor_uninterrupted ${work}/rayleigh_taylor_restart seeded_mode_n_per_s 1e-9
  --same ${work}/rayleigh_taylor_uninterrupted ${work}/rayleigh_taylor_restart interface_amplitude_final_m 1e-9
  --same ${work}/rayleigh_taylor_uninterrupted ${work}/rayleigh_taylor_restart volume_heavy_final_m 1e-12
  --stdout "removed 1 temporary file(s) of the interrupted run"
  -- sh -c "${rt_restart_cmd} --output '${work}/rayleigh_taylor_uninterrupted' > /dev/null && ${rt_restart_cmd} --set 'Time stepping/End time=0.3' --output '${work}/rayleigh_taylor_restart' > /dev/null && dead=$(sh -c 'echo $$') && touch '${work}/rayleigh_taylor_restart/.interface.csv.tmp.'$dead && ${rt_restart_cmd} --set 'Time stepping/Resume from checkpoint=true' --output '${work}/rayleigh_taylor_restart' && test ! -e '${work}/rayleigh_taylor_restart/.interface.csv.tmp.'$dead")

# Resume after kill -9 = uninterrupted, bit for bit, on an adapted mesh of
# the main job (mu(I) media, a mesh coarsened and refined every 5 steps): the
# statistics (but the wall times), the interface, the spectrum and the last
# fields (but the writer's date line) are the same characters. Before the
# adapted meshes were rebuilt in the order a load rebuilds them, the first
# step after the resume differed at 1e-8 in v_rms (the AMG's aggregates
# follow the DoF numbering, which followed the cells' history).
set(rt_main_short "'${granular}' '${params}/rayleigh-taylor.prm' --set 'Time stepping/End time=0.6' --set 'Time stepping/Checkpoint interval=5' --set 'Rayleigh-Taylor/Field output interval=0.6'")
set(rt_killed ${work}/rayleigh_taylor_resume_after_kill)
set(rt_whole ${work}/rayleigh_taylor_resume_after_kill_uninterrupted)
granular_e2e(rayleigh_taylor_resume_after_kill_bit_exact
  --exit 0 --stdout "resumed from the checkpoint at t = "
  --same-csv ${rt_whole} ${rt_killed} statistics.csv wall_time_s
  --same-csv ${rt_whole} ${rt_killed} interface.csv none
  --same-csv ${rt_whole} ${rt_killed} spectrum.csv none
  -- sh -c "rm -rf '${rt_whole}' '${rt_killed}' && ${rt_main_short} --output '${rt_whole}' > /dev/null && '${GRANULAR_PYTHON}' '${CMAKE_CURRENT_SOURCE_DIR}/probe/interrupt.py' --signal KILL --after 0 --dir '${rt_killed}' --file statistics.csv --lines 13 -- ${rt_main_short} --output '${rt_killed}' > /dev/null && test -f '${rt_killed}/checkpoint/manifest' && ${rt_main_short} --set 'Time stepping/Resume from checkpoint=true' --output '${rt_killed}' && last=$(ls '${rt_whole}' | grep '_[0-9]*[.]0[.]vtu$' | tail -1) && sed 4d '${rt_whole}/'$last > '${rt_killed}/whole.vtu' && sed 4d '${rt_killed}/'$last | cmp - '${rt_killed}/whole.vtu' && echo \"fields $last the same\" && ! ls -a '${rt_killed}' | grep -q mesh-order")

# A resume that would change the result is bad input: exit 2, the entry named.
granular_e2e(rayleigh_taylor_resume_changed_entry
  --exit 2 --stderr "Heavy medium/Particle density = 6500 (checkpoint: 6000"
  -- sh -c "${rt_restart_cmd} --set 'Time stepping/End time=0.05' --output '${work}/rayleigh_taylor_resume_changed_entry' > /dev/null && ${rt_restart_cmd} --set 'Time stepping/Resume from checkpoint=true' --set 'Heavy medium/Particle density=6500' --output '${work}/rayleigh_taylor_resume_changed_entry'")

# Rejected steps, retried, and the run goes on: a yielding Bingham bed
# (0.02 Pa, Bercovier-Engelman) with inertia and only 4 Newton iterations
# per attempt. Its first step from rest is rejected (measured: 6 times,
# 5 ms halved to 78 us, where the mass term makes Newton converge in 4);
# then the step grows back to the output interval, never rejected again.
# Against the same run with 50 iterations (no rejection): growth rate and
# final amplitude measured 0.24 % and 0.06 % apart.
set(rt_yielding --set "Time stepping/Inertia=true" --set "Time stepping/End time=0.8"
  --set "Time stepping/Maximum time step=0.1" --set "Time stepping/CFL number=1")
foreach(medium "Heavy medium" "Light medium")
  list(APPEND rt_yielding --set "${medium}/Rheology/Law=bingham" --set "${medium}/Rheology/Regularization=bercovier-engelman"
    --set "${medium}/Rheology/Bingham/Yield stress=0.02" --set "${medium}/Rheology/Bingham/Plastic viscosity=0.2899186")
endforeach()
string(REPLACE ";" "' '" rt_yielding_args "${rt_yielding}")
granular_e2e(rayleigh_taylor_rejected_steps_continue
  --exit 0 --above ${work}/rayleigh_taylor_rejected_steps_continue rejected_attempts 1
  --figure ${work}/rayleigh_taylor_no_rejection rejected_attempts 0 0
  --same ${work}/rayleigh_taylor_no_rejection ${work}/rayleigh_taylor_rejected_steps_continue seeded_mode_n_per_s 1e-2
  --same ${work}/rayleigh_taylor_no_rejection ${work}/rayleigh_taylor_rejected_steps_continue interface_amplitude_final_m 5e-3
  -- sh -c "'${granular}' '${rt}/single-mode.prm' '${rt_yielding_args}' --output '${work}/rayleigh_taylor_no_rejection' > /dev/null && '${granular}' '${rt}/single-mode.prm' '${rt_yielding_args}' --set 'Stokes solver/Maximum nonlinear iterations=4' --output '${work}/rayleigh_taylor_rejected_steps_continue'")

# Interphase drag (Fluidization/Drag on grain motion): the single mode with
# an isotropic drag beta = 5000 kg/(m^3 s) in both media, against the
# stability module's layered theory with the same drag (tests/stability/drag.cc
# checks that theory against its Darcy and inviscid limits). The drag more
# than halves the creeping-flow rate (3.5504 -> 1.5249 1/s), so a solver that
# dropped it, or applied it twice, misses by far more than the band.
# Measured at level 3, w 1 mm: -1.56 % (no drag: -1.73 %); with inertia at
# level 2: -4.71 % (no drag: -4.35 %). Bands as for the drag-free tests.
granular_e2e(rayleigh_taylor_stokes_drag_single_mode
  --exit 0
  --figure ${work}/rayleigh_taylor_stokes_drag_single_mode seeded_mode_n_theory_per_s 1.5248588021671132 1e-9
  --above ${work}/rayleigh_taylor_stokes_drag_single_mode seeded_mode_relative_error -0.025
  --below ${work}/rayleigh_taylor_stokes_drag_single_mode seeded_mode_relative_error 0.025
  --figure ${work}/rayleigh_taylor_stokes_drag_single_mode drag_heavy_vertical_kg_per_m3_s 5000 1e-12
  -- ${granular} ${rt}/single-mode.prm --set "Adaptive refinement/Maximum level=3"
     --set "Initial interface/Width=0.001" --set "Fluidization/Drag on grain motion=prescribed"
     --set "Fluidization/Heavy drag coefficient=5000" --set "Fluidization/Light drag coefficient=5000"
     --output ${work}/rayleigh_taylor_stokes_drag_single_mode)
granular_e2e(rayleigh_taylor_inertia_drag_single_mode
  --exit 0
  --figure ${work}/rayleigh_taylor_inertia_drag_single_mode seeded_mode_n_theory_per_s 1.1625676042392405 1e-9
  --above ${work}/rayleigh_taylor_inertia_drag_single_mode seeded_mode_relative_error -0.06
  --below ${work}/rayleigh_taylor_inertia_drag_single_mode seeded_mode_relative_error 0.02
  -- ${granular} ${rt}/single-mode.prm --set "Time stepping/Inertia=true" --set "Time stepping/End time=1.5"
     --set "Rayleigh-Taylor/Fit start time=0.8" --set "Rayleigh-Taylor/Fit amplitude limit=0.05"
     --set "Rayleigh-Taylor/Output interval=0.1" --set "Fluidization/Drag on grain motion=prescribed"
     --set "Fluidization/Heavy drag coefficient=5000" --set "Fluidization/Light drag coefficient=5000"
     --output ${work}/rayleigh_taylor_inertia_drag_single_mode)

# The vibrated container (Fluidization/Vibration amplitude, 1 mm at 10 Hz,
# Gamma = 0.40): in creeping flow the interface responds at once to the
# driving weight, which the container-frame force modulates by -Delta rho
# A omega^2 sin(omega t) (21 times the mean net-weight contrast here), so
# the amplitude is exp(n0 t) times a periodic factor and its Floquet
# exponent is the unvibrated rate n0 exactly. Sampled at whole periods
# (Output interval 0.1 s), the fit measures it. Measured error against n0
# (level 2): 20 steps per period -18.3 %, 40 -7.1 %, 80 -4.5 %, against
# -3.65 % without vibration: the vibration's share falls 14.6 -> 3.5 -> 0.9
# points, second order in the step (Richardson from 20 and 40: -3.39 %).
# The band at 40 steps holds the measured -7.1 % and excludes the 20-step
# result and a lost or doubled force (which would not average out).
granular_e2e(rayleigh_taylor_stokes_vibrated_single_mode
  --exit 0
  --figure ${work}/rayleigh_taylor_stokes_vibrated_single_mode seeded_mode_n_theory_per_s 3.550371716745188 1e-9
  --above ${work}/rayleigh_taylor_stokes_vibrated_single_mode seeded_mode_relative_error -0.09
  --below ${work}/rayleigh_taylor_stokes_vibrated_single_mode seeded_mode_relative_error -0.05
  -- ${granular} ${rt}/single-mode.prm --set "Fluidization/Vibration amplitude=0.001"
     --set "Fluidization/Vibration steps per period=40" --set "Rayleigh-Taylor/Output interval=0.1"
     --output ${work}/rayleigh_taylor_stokes_vibrated_single_mode)

# The vibrated mu(I) bed with the Darcy gas (the main job's bed at 5 mm,
# 1 mm at 10 Hz, 0.07 s: through the first unloaded half-period). With
# the gas carrying the weight the contact pressure vanishes near t = 0.05 s;
# the laws' pressure is floored at the agitation pressure phi rho_p (A
# omega)^2 / 2 = 0.5 * 0.6 * 6000 * (0.02 pi)^2 = 7.1061 Pa
# (Fluidization/Agitation pressure = vibration) and the run takes 35.8
# FGMRES per step (16 steps, none rejected). With the floor at the
# file's Minimum pressure 0.01 Pa (Agitation pressure = none): 95 per
# step, up to 575, 3 rejected attempts, 23 steps. Bound: 60.
granular_e2e(rayleigh_taylor_vibrated_mu_i_bed
  --exit 0
  --figure ${work}/rayleigh_taylor_vibrated_mu_i_bed law_pressure_floor_Pa 7.106115168784339 1e-12
  --below ${work}/rayleigh_taylor_vibrated_mu_i_bed linear_iterations_per_step 60
  -- ${granular} ${params}/rayleigh-taylor-darcy.prm --set "Fluidization/Vibration amplitude=0.001"
     --set "Fluidization/Vibration frequency=10" --set "Adaptive refinement/Maximum level=1"
     --set "Time stepping/End time=0.07" --set "Rayleigh-Taylor/Output interval=0.01"
     --output ${work}/rayleigh_taylor_vibrated_mu_i_bed)
set_tests_properties(e2e:rayleigh_taylor_vibrated_mu_i_bed PROPERTIES COST 400)

# The layers' old names (Heavy/Light layer thickness, before they agreed
# with dem_fingering's Heavy/Light layer height) are read for one release
# with a warning; summary.json records the new names.
granular_e2e(rayleigh_taylor_old_layer_names
  --exit 0
  --stderr "'Heavy layer thickness' is the old name of 'Heavy layer height'"
  --parameter ${work}/rayleigh_taylor_old_layer_names "Rayleigh-Taylor/Heavy layer height" 0.1
  --parameter ${work}/rayleigh_taylor_old_layer_names "Rayleigh-Taylor/Heavy layer thickness" None
  -- ${granular} ${rt}/single-mode.prm --set "Rayleigh-Taylor/Heavy layer thickness=0.1"
     --set "Time stepping/End time=0.02" --set "Rayleigh-Taylor/Output interval=0.02"
     --output ${work}/rayleigh_taylor_old_layer_names)

# Bad gas and vibration input: exit 2, nothing written.
granular_e2e(rayleigh_taylor_vibration_zero_frequency
  --exit 2 --stderr "Vibration frequency" --absent ${work}/rayleigh_taylor_vibration_zero_frequency
  -- ${granular} ${rt}/single-mode.prm --set "Fluidization/Vibration amplitude=0.001"
     --set "Fluidization/Vibration frequency=0" --output ${work}/rayleigh_taylor_vibration_zero_frequency)
granular_e2e(rayleigh_taylor_vibration_unresolved
  --exit 2 --stderr "cannot resolve the vibration" --absent ${work}/rayleigh_taylor_vibration_unresolved
  -- ${granular} ${rt}/single-mode.prm --set "Fluidization/Vibration amplitude=0.001"
     --set "Fluidization/Vibration steps per period=100" --set "Time stepping/Minimum time step=0.004"
     --output ${work}/rayleigh_taylor_vibration_unresolved)
granular_e2e(rayleigh_taylor_negative_drag
  --exit 2 --stderr "Heavy drag coefficient" --absent ${work}/rayleigh_taylor_negative_drag
  -- ${granular} ${rt}/single-mode.prm --set "Fluidization/Drag on grain motion=prescribed"
     --set "Fluidization/Heavy drag coefficient=-1" --output ${work}/rayleigh_taylor_negative_drag)
granular_e2e(rayleigh_taylor_koch_hill_drag_without_gas
  --exit 2 --stderr "Superficial velocity" --absent ${work}/rayleigh_taylor_koch_hill_drag_without_gas
  -- ${granular} ${rt}/single-mode.prm --set "Fluidization/Drag on grain motion=koch-hill"
     --set "Fluidization/Superficial velocity=0" --output ${work}/rayleigh_taylor_koch_hill_drag_without_gas)

# The vibrated mode with inertia and drag against its Floquet exponent
# (stability/floquet.h, Hill's method; checked there against the damped
# Mathieu monodromy): the vibration slows this mode by a third in the
# theory, 1.1626 -> 0.7858 1/s, and the continuum must follow. Measured at
# level 2, 40 steps per period, fit 0.9-1.5 s at whole periods: -2.37 %
# (unvibrated, same mesh: -4.71 %); at 20 steps per period (1 s run)
# -13.3 %. The band excludes the unvibrated rate (+48 %) and the 20-step
# error. ~4-8 minutes (600 steps).
granular_e2e(rayleigh_taylor_inertia_vibrated_floquet
  --exit 0
  --figure ${work}/rayleigh_taylor_inertia_vibrated_floquet seeded_mode_n_theory_per_s 0.7858435279610354 1e-8
  --above ${work}/rayleigh_taylor_inertia_vibrated_floquet seeded_mode_relative_error -0.06
  --below ${work}/rayleigh_taylor_inertia_vibrated_floquet seeded_mode_relative_error 0.02
  -- ${granular} ${rt}/single-mode.prm --set "Time stepping/Inertia=true" --set "Time stepping/End time=1.5"
     --set "Rayleigh-Taylor/Fit start time=0.8" --set "Rayleigh-Taylor/Fit amplitude limit=0.05"
     --set "Rayleigh-Taylor/Output interval=0.1" --set "Fluidization/Drag on grain motion=prescribed"
     --set "Fluidization/Heavy drag coefficient=5000" --set "Fluidization/Light drag coefficient=5000"
     --set "Fluidization/Vibration amplitude=0.001" --set "Fluidization/Vibration steps per period=40"
     --output ${work}/rayleigh_taylor_inertia_vibrated_floquet)
# The longest e2e test: start it first (ctest -j has no timings on a fresh clone).
set_tests_properties(e2e:rayleigh_taylor_inertia_vibrated_floquet PROPERTIES TIMEOUT 1500 COST 10000)

# Inconsistent input that was accepted without a word (exit 0, status ok) or
# refused naming no entry: each is refused while parsing, exit 2, naming the
# entry, nothing written. NAME|entry named in the message|--set ...
set(rt_bad_inputs
  "interface_above_box|Initial interface/Function|Initial interface/Function=0.5"
  "interface_below_box|Initial interface/Function|Initial interface/Function=-0.1"
  "interface_infinite|Initial interface/Function|Initial interface/Function=1/0"
  "interface_nan|Initial interface/Function|Initial interface/Function=sqrt(-1)"
  "interface_list|Initial interface/Function|Initial interface/Function=0.1,0.2"
  "interface_y_in_2d|Initial interface/Function|Initial interface/Function=0.1+0.001*y"
  "noise_too_large|Random amplitude|Initial interface/Random amplitude=1e9"
  "noise_unresolved|Initial interface/Random modes|Initial interface/Random amplitude=0.0001|Initial interface/Random modes=1000"
  "layer_thinner_than_cells|Rayleigh-Taylor/Heavy layer height|Rayleigh-Taylor/Heavy layer height=1e-9"
  "periodic_bottom_top|Rayleigh-Taylor/Boundary conditions|Rayleigh-Taylor/Boundary conditions=left: free slip, right: free slip, bottom: periodic, top: periodic"
  "dilatancy_min_above_max|Minimum solid fraction|Heavy medium/Rheology/Dilatancy/Minimum solid fraction=0.7"
  "darcy_without_drag_model|Fluidization/Model must be drag|Fluidization/Gas flow=darcy"
  "darcy_with_column_drag|Drag on grain motion = koch-hill|Fluidization/Gas flow=darcy|Fluidization/Model=drag|Fluidization/Drag on grain motion=koch-hill"
  "darcy_without_gas|Superficial velocity > 0|Fluidization/Gas flow=darcy|Fluidization/Model=drag|Fluidization/Superficial velocity=0"
  "vibration_without_frequency|Fluidization/Vibration frequency|Fluidization/Vibration amplitude=0.001|Fluidization/Vibration frequency=0")
foreach(case ${rt_bad_inputs})
  string(REPLACE "|" ";" fields "${case}")
  list(POP_FRONT fields name named)
  set(sets)
  foreach(s ${fields})
    list(APPEND sets --set "${s}")
  endforeach()
  granular_e2e(rayleigh_taylor_bad_${name}
    --exit 2 --stderr "${named}" --absent ${work}/rayleigh_taylor_bad_${name}
    -- ${granular} ${rt}/single-mode.prm ${sets} --output ${work}/rayleigh_taylor_bad_${name})
endforeach()

# The Darcy gas (Fluidization/Gas flow = darcy, continuum/darcy_gas.h) on a
# laterally uniform bed is the column gas: a flat interface, U = 0.5 m/s
# (both media below U_mf, so the column model's support is not capped),
# one step. The gas pressure on the floor equals the column integral
# sum h_i (U r_i + rho_f g) (measured 1572.8776345726 Pa against
# 1572.8776347130: 9e-11, the Picard tolerance 1e-9), and the first
# step's flow (spurious currents of the smeared interface, 5.4e-5 m/s) is
# the column run's to 4e-14. Bounds: 1e-8 on both.
set(rt_uniform --set "Initial interface/Function=0.1" --set "Fluidization/Model=drag"
    --set "Fluidization/Superficial velocity=0.5" --set "Time stepping/End time=0.005"
    --set "Rayleigh-Taylor/Output interval=0.005")
granular_e2e(rayleigh_taylor_uniform_bed_columns
  --exit 0 -- ${granular} ${rt}/single-mode.prm ${rt_uniform} --output ${work}/rayleigh_taylor_uniform_bed_columns)
set_tests_properties(e2e:rayleigh_taylor_uniform_bed_columns PROPERTIES FIXTURES_SETUP rt_uniform_columns)
granular_e2e(rayleigh_taylor_uniform_bed_darcy
  --exit 0
  --ratio ${work}/rayleigh_taylor_uniform_bed_darcy gas_floor_pressure_final_Pa gas_floor_pressure_columns_Pa
          0.99999999 1.00000001
  --same ${work}/rayleigh_taylor_uniform_bed_columns ${work}/rayleigh_taylor_uniform_bed_darcy v_rms_max 1e-8
  -- ${granular} ${rt}/single-mode.prm ${rt_uniform} --set "Fluidization/Gas flow=darcy"
     --output ${work}/rayleigh_taylor_uniform_bed_darcy)
set_tests_properties(e2e:rayleigh_taylor_uniform_bed_darcy PROPERTIES FIXTURES_REQUIRED rt_uniform_columns)

# The Darcy gas' force is the gradient of a continuous pressure: in an
# incompressible bed it cannot drive or resist the motion, only shift the
# contact pressure, so a Newtonian bed overturns under its whole density
# contrast however much of the weight the gas carries
# (docs/theory/two_phase.md §2c), and the scene's theory drives with the
# full g. The single mode at U = 1.13 m/s (the column gas would carry
# 93 % / 100 % of the weights and leave g_drive = 1.17 m/s^2): measured
# 180.37 1/s against the full-contrast theory 188.49 1/s, -4.3 % (this
# mesh's error without gas: -3.65 %, §8). Bounds -7 %, +2 %.
granular_e2e(rayleigh_taylor_darcy_full_contrast
  --exit 0
  --figure ${work}/rayleigh_taylor_darcy_full_contrast seeded_mode_n_theory_per_s 188.486604033628 1e-8
  --figure ${work}/rayleigh_taylor_darcy_full_contrast theory_driving_gravity_m_per_s2 9.81 1e-12
  --above ${work}/rayleigh_taylor_darcy_full_contrast seeded_mode_relative_error -0.07
  --below ${work}/rayleigh_taylor_darcy_full_contrast seeded_mode_relative_error 0.02
  -- ${granular} ${rt}/single-mode.prm --set "Fluidization/Model=drag" --set "Fluidization/Gas flow=darcy"
     --set "Time stepping/End time=0.02" --set "Rayleigh-Taylor/Output interval=0.001"
     --set "Time stepping/Initial time step=0.0002" --set "Time stepping/Maximum time step=0.0005"
     --output ${work}/rayleigh_taylor_darcy_full_contrast)
set_tests_properties(e2e:rayleigh_taylor_darcy_full_contrast PROPERTIES COST 500)

# Fields written right after an adaptation, with the Darcy gas: the gas
# pressure lives on the flow's mesh and was set up on the new mesh only at
# the next step's solve, so output (or a checkpoint on a signal) between the
# two read a DoF layout of the old mesh. Adapting every step with a field
# output every step: exit 139 (segfault) before the fix. The gas is now solved
# again at the end of each adaptation; the flow is unchanged (the next step
# solves the gas afresh from its phase): the run gives the same statistics,
# interface and spectrum as one without field output.
set(rt_gas_fields ${work}/rayleigh_taylor_darcy_fields_after_adaptation)
set(rt_gas_plain ${work}/rayleigh_taylor_darcy_fields_after_adaptation_plain)
set(rt_gas_case "'${granular}' '${rt}/single-mode.prm' --set 'Fluidization/Model=drag' --set 'Fluidization/Gas flow=darcy' --set 'Time stepping/End time=0.01' --set 'Rayleigh-Taylor/Output interval=0.001' --set 'Time stepping/Initial time step=0.0002' --set 'Time stepping/Maximum time step=0.0005' --set 'Adaptive refinement/Interval=1'")
granular_e2e(rayleigh_taylor_darcy_fields_after_adaptation
  --exit 0
  --file ${rt_gas_fields} rayleigh-taylor_0020.pvtu
  --same-csv ${rt_gas_plain} ${rt_gas_fields} statistics.csv wall_time_s
  --same-csv ${rt_gas_plain} ${rt_gas_fields} interface.csv none
  -- sh -c "rm -rf '${rt_gas_plain}' && ${rt_gas_case} --output '${rt_gas_plain}' > /dev/null && ${rt_gas_case} --set 'Rayleigh-Taylor/Field output interval=0.0005' --output '${rt_gas_fields}'")
set_tests_properties(e2e:rayleigh_taylor_darcy_fields_after_adaptation PROPERTIES COST 300)

# A Darcy gas solve that fails mid-run is a numerical failure: the single
# mode's Picard iteration takes 11 iterations at the start and one more
# every ~10 steps as the mode grows (16 at t = 0.02 s); with at most 13 it
# fails near step 30: exit 3, the diagnostics (the last relative change
# against the tolerance) on stderr, status numerical_failure, and the
# statistics and fields of the steps before kept.
granular_e2e(rayleigh_taylor_darcy_failure
  --exit 3 --stderr "Picard iteration on the slip did not converge in 13 iterations (last relative change"
  --status ${work}/rayleigh_taylor_darcy_failure numerical_failure
  --file ${work}/rayleigh_taylor_darcy_failure statistics.csv
  --file ${work}/rayleigh_taylor_darcy_failure rayleigh-taylor.pvd
  -- ${granular} ${rt}/single-mode.prm --set "Fluidization/Model=drag" --set "Fluidization/Gas flow=darcy"
     --set "Time stepping/End time=0.02" --set "Rayleigh-Taylor/Output interval=0.001"
     --set "Time stepping/Initial time step=0.0002" --set "Time stepping/Maximum time step=0.0005"
     --set "Gas solver/Maximum iterations=13" --output ${work}/rayleigh_taylor_darcy_failure)
