# End-to-end tests of the dem_fingering scene (docs/theory/dem_fingering.md).
# Included from CMakeLists.txt, which defines granular_e2e() and the paths.
set(df ${CMAKE_CURRENT_SOURCE_DIR}/dem_fingering)

# Heavy over light in the CI box (tests/e2e/dem_fingering/ci.prm): within
# 1 s the light layer rises through the heavy one. Measured: the mean
# height of the upper (heavy) medium minus that of the lower goes from
# 15.1 mm to 2.7 mm (ratio 0.18), the interface's peak-to-peak height from
# 2.0 mm (grain noise) to 62 mm (a finger through the whole bed). Bounds:
# ratio below 0.5, final peak-to-peak above 20 mm (10 times the start).
# Light over heavy, the same box: measured ratio 1.00 (15.2 -> 15.3 mm),
# peak-to-peak 1.4 -> 4.5 mm (the fluidized light layer roughens the
# interface by a few grains). Bounds: ratio in [0.85, 1.15], final
# peak-to-peak below 15 mm. Each bound sits between the two cases.
# The grains' agitation: the heavy bulk's CG kinetic pressure over the
# samples is 0.33 Pa against the continuum closure's phi rho_p (A w)^2/2 =
# 9.1 Pa (ratio 0.036; 0.44 Pa at five phases per period): bound below 0.5,
# i.e. the DEM's grains are not shaken at the floor's velocity, and above
# 1e-3, i.e. the measure sees the agitation at all.
granular_e2e(dem_fingering_heavy_over_light
  --exit 0
  --ratio ${work}/dem_fingering_heavy_over_light mean_height_difference_final_m mean_height_difference_initial_m -1 0.5
  --above ${work}/dem_fingering_heavy_over_light interface_amplitude_final_m 0.02
  --ratio ${work}/dem_fingering_heavy_over_light kinetic_pressure_upper_mean_Pa agitation_pressure_closure_Pa 0.001 0.5
  --above ${work}/dem_fingering_heavy_over_light U_over_U_mf_light 1
  --below ${work}/dem_fingering_heavy_over_light U_over_U_mf_heavy 1
  --file ${work}/dem_fingering_heavy_over_light statistics.csv
  --file ${work}/dem_fingering_heavy_over_light interface.csv
  --file ${work}/dem_fingering_heavy_over_light spectrum.csv
  --file ${work}/dem_fingering_heavy_over_light growth-rates.csv
  --file ${work}/dem_fingering_heavy_over_light dem-fingering.pvd
  -- ${granular} ${df}/ci.prm --output ${work}/dem_fingering_heavy_over_light)
# Gas flow = darcy (the pressure solve that lets the gas cross between
# columns): the same box still fingers. Measured: the height difference
# 15.1 -> 7.2 mm (ratio 0.48: slower than the columns' 0.18, the gas
# bypassing the dense regions), the peak-to-peak height 2.0 -> 28 mm.
# Bounds: ratio below 0.75 (the stable control stays at 0.85-1.15),
# final peak-to-peak above 15 mm. It sets the gas flow by its old place,
# DEM fingering/Gas flow, which is forwarded to Fluidization/Gas flow with
# a warning (core/moved_entries.h).
granular_e2e(dem_fingering_darcy
  --exit 0 --stderr "'DEM fingering/Gas flow' has moved to 'Fluidization/Gas flow'"
  --ratio ${work}/dem_fingering_darcy mean_height_difference_final_m mean_height_difference_initial_m -1 0.75
  --above ${work}/dem_fingering_darcy interface_amplitude_final_m 0.015
  -- ${granular} ${df}/ci.prm --set "DEM fingering/Gas flow=darcy" --output ${work}/dem_fingering_darcy)

# Its output directory is the reference of the restart tests below.
set_tests_properties(e2e:dem_fingering_heavy_over_light PROPERTIES FIXTURES_SETUP dem_fingering_reference)

# Restart = uninterrupted: the CI run stopped at 0.5 s and resumed from
# its checkpoint to 1 s ends in the same bits (steps, final interface,
# heights: tolerance 0), its series files too.
set(df_cmd "'${granular}' '${df}/ci.prm'")
granular_e2e(dem_fingering_restart
  --exit 0 --stdout "dem_fingering: resumed from dem-fingering-state.ckp at t = 0.5"
  --same ${work}/dem_fingering_heavy_over_light ${work}/dem_fingering_restart steps 0
  --same ${work}/dem_fingering_heavy_over_light ${work}/dem_fingering_restart interface_amplitude_final_m 0
  --same ${work}/dem_fingering_heavy_over_light ${work}/dem_fingering_restart mean_height_difference_final_m 0
  --same ${work}/dem_fingering_heavy_over_light ${work}/dem_fingering_restart interface_amplitude_smoothed_final_m 0
  -- sh -c "${df_cmd} --set 'DEM fingering/End time=0.5' --output '${work}/dem_fingering_restart' > /dev/null && ${df_cmd} --set 'DEM fingering/Resume from checkpoint=true' --output '${work}/dem_fingering_restart' && cmp '${work}/dem_fingering_heavy_over_light/interface.csv' '${work}/dem_fingering_restart/interface.csv' && cmp '${work}/dem_fingering_heavy_over_light/spectrum.csv' '${work}/dem_fingering_restart/spectrum.csv'")
set_tests_properties(e2e:dem_fingering_restart PROPERTIES FIXTURES_REQUIRED dem_fingering_reference)

# A resume that would change the result, or has nothing left to run, or
# finds no checkpoint, is bad input: exit 2, the entry named, nothing
# written (the reference run's directory is left as it was).
granular_e2e(dem_fingering_resume_changed_entry
  --exit 2 --stderr "Fluidization/Superficial velocity over U_mf = 0.9 (checkpoint: 0.95"
  -- ${granular} ${df}/ci.prm --set "DEM fingering/Resume from checkpoint=true" --set "DEM fingering/End time=2"
     --set "Fluidization/Superficial velocity over U_mf=0.9" --output ${work}/dem_fingering_heavy_over_light)
granular_e2e(dem_fingering_resume_nothing_left
  --exit 2 --stderr "is not after the time of the checkpoint"
  -- ${granular} ${df}/ci.prm --set "DEM fingering/Resume from checkpoint=true"
     --output ${work}/dem_fingering_heavy_over_light)
set_tests_properties(e2e:dem_fingering_resume_changed_entry e2e:dem_fingering_resume_nothing_left
  PROPERTIES FIXTURES_REQUIRED dem_fingering_reference)
granular_e2e(dem_fingering_resume_without_checkpoint
  --exit 2 --stderr "dem-fingering-state-parameters.txt" --absent ${work}/dem_fingering_resume_without_checkpoint
  -- ${granular} ${df}/ci.prm --set "DEM fingering/Resume from checkpoint=true"
     --output ${work}/dem_fingering_resume_without_checkpoint)

granular_e2e(dem_fingering_light_over_heavy
  --exit 0
  --ratio ${work}/dem_fingering_light_over_heavy mean_height_difference_final_m mean_height_difference_initial_m 0.85 1.15
  --below ${work}/dem_fingering_light_over_heavy interface_amplitude_final_m 0.015
  -- ${granular} ${df}/ci.prm --set "DEM fingering/Layering=light over heavy"
     --output ${work}/dem_fingering_light_over_heavy)

# Dump mode: a manufactured LAMMPS dump series (make_dump.py: modes of
# k = 5, 7.5, 12.5 1/m growing at 1.2, 1.8, 1.0 1/s from onsets 0.3, 0.4,
# 0.2 s, disks of 2 mm) through the same analysis. Measured: k_c = 7.5
# 1/m exactly, n = 1.778 +- 0.036 1/s, onset 0.359 s. Bounds: n within
# 6 % (3 of its standard errors), the onset within two sample intervals
# (0.1 s) of 0.4 s.
granular_e2e(dem_fingering_dump
  --exit 0
  --figure ${work}/dem_fingering_dump k_c_per_mm 0.0075 1e-9
  --figure ${work}/dem_fingering_dump n_c_per_s 1.8 0.06
  --above ${work}/dem_fingering_dump onset_time_s 0.3
  --below ${work}/dem_fingering_dump onset_time_s 0.5
  --file ${work}/dem_fingering_dump dem-fingering-particles-last.png
  -- sh -c "mkdir -p '${work}/dem_fingering_dump_input' && '${GRANULAR_PYTHON}' '${df}/make_dump.py' '${work}/dem_fingering_dump_input/fingering.dump' && '${granular}' '${df}/dump.prm' --set 'DEM fingering/Dump files=${work}/dem_fingering_dump_input/fingering.dump' --set 'DEM fingering/Dump timestep=1e-5' --output '${work}/dem_fingering_dump'")

# Bad input: exit 2 naming the entry, nothing written.
granular_e2e(dem_fingering_one_species
  --exit 2 --stderr "Number of species" --absent ${work}/dem_fingering_one_species
  -- ${granular} ${df}/ci.prm --set "DEM/Number of species=1" --output ${work}/dem_fingering_one_species)
granular_e2e(dem_fingering_missing_dump
  --exit 2 --stderr "Dump files" --absent ${work}/dem_fingering_missing_dump
  -- ${granular} ${df}/dump.prm --set "DEM fingering/Dump files=no-such.dump"
     --output ${work}/dem_fingering_missing_dump)

# SIGTERM mid-run (1 s into the agitated phase, whose first snapshot
# series dem-fingering.pvd marks, so that a loaded machine still stops it
# there and not in the settling): exit 143, summary.json "interrupted",
# the series, particle snapshots and the restart checkpoint written.
granular_e2e(dem_fingering_sigterm
  --exit 143 --status ${work}/dem_fingering_sigterm interrupted --stderr "stopped by SIGTERM"
  --file ${work}/dem_fingering_sigterm statistics.csv --file ${work}/dem_fingering_sigterm interface.csv
  --file ${work}/dem_fingering_sigterm dem-fingering.pvd
  --file ${work}/dem_fingering_sigterm dem-fingering-state.ckp
  -- ${GRANULAR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/probe/interrupt.py --signal TERM --after 1
     --dir ${work}/dem_fingering_sigterm --file dem-fingering.pvd
     -- ${granular} ${df}/ci.prm --set "DEM fingering/End time=60" --output ${work}/dem_fingering_sigterm)
set_tests_properties(e2e:dem_fingering_sigterm PROPERTIES FIXTURES_SETUP dem_fingering_interrupted)

# Resumed from that checkpoint, written in the middle of a sample, to the
# CI run's End time: the reference run's bits (End time may change on a
# resume; the agitated phase takes ~10 s of CPU, so the signal came well
# before 1 s of simulated time).
granular_e2e(dem_fingering_resume_after_sigterm
  --exit 0 --stdout "dem_fingering: resumed from dem-fingering-state.ckp at t = 0."
  --same ${work}/dem_fingering_heavy_over_light ${work}/dem_fingering_sigterm steps 0
  --same ${work}/dem_fingering_heavy_over_light ${work}/dem_fingering_sigterm interface_amplitude_final_m 0
  --same ${work}/dem_fingering_heavy_over_light ${work}/dem_fingering_sigterm mean_height_difference_final_m 0
  -- sh -c "${df_cmd} --set 'DEM fingering/Resume from checkpoint=true' --output '${work}/dem_fingering_sigterm' && cmp '${work}/dem_fingering_heavy_over_light/interface.csv' '${work}/dem_fingering_sigterm/interface.csv'")
set_tests_properties(e2e:dem_fingering_resume_after_sigterm
  PROPERTIES FIXTURES_REQUIRED "dem_fingering_reference;dem_fingering_interrupted")

# With a Checkpoint interval, the settled bed is the first checkpoint
# (written before any agitation). Kept aside while the run goes on, copied
# back after it and resumed to the CI End time: the reference run's bits,
# i.e. a run stopped before its first periodic checkpoint does not settle
# again.
set(df_settled ${work}/dem_fingering_settled_checkpoint)
granular_e2e(dem_fingering_settled_checkpoint
  --exit 0 --stdout "dem_fingering: resumed from dem-fingering-state.ckp at t = 0 s"
  --same ${work}/dem_fingering_heavy_over_light ${df_settled} steps 0
  --same ${work}/dem_fingering_heavy_over_light ${df_settled} interface_amplitude_final_m 0
  --same ${work}/dem_fingering_heavy_over_light ${df_settled} mean_height_difference_final_m 0
  -- sh -c "'${GRANULAR_PYTHON}' '${CMAKE_CURRENT_SOURCE_DIR}/probe/keep_first_file.py' --file '${df_settled}/dem-fingering-state.ckp' -- ${df_cmd} --set 'DEM fingering/Checkpoint interval=5' --output '${df_settled}' && ${df_cmd} --set 'DEM fingering/Resume from checkpoint=true' --output '${df_settled}' && cmp '${work}/dem_fingering_heavy_over_light/interface.csv' '${df_settled}/interface.csv'")
set_tests_properties(e2e:dem_fingering_settled_checkpoint PROPERTIES FIXTURES_REQUIRED dem_fingering_reference)
