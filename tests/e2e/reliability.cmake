# Reliability findings of the hostile-user probe (issue 27). Included at the
# end of tests/e2e/CMakeLists.txt (uses granular_e2e, check, granular,
# params, e2e, work from there). Each case failed before its fix.
set(rt_newtonian ${params}/rayleigh-taylor-newtonian.prm)
set(df_ci ${CMAKE_CURRENT_SOURCE_DIR}/dem_fingering/ci.prm)

# A number of 100,000 characters, with --set or in a file, was a segfault
# (exit 139, nothing printed: std::regex recursed once per character); a
# non-number of that length was refused with the whole value printed
# back. Now exit 2 naming the entry, the value cut to 40 characters.
granular_e2e(reliability_long_number_override
  --exit 2 --stderr "Rayleigh-Taylor/Width = '0.22222" --stderr "(100002 characters)" --stderr "too long"
  --stderr-below 2000 --absent ${work}/reliability_long_number_override
  -- sh -c "exec '${granular}' '${rt_newtonian}' --set \"Rayleigh-Taylor/Width=0.$(printf '%0100000d' 0 | tr 0 2)\" --output '${work}/reliability_long_number_override'")
granular_e2e(reliability_long_number_file
  --exit 2 --stderr "reliability_long_number_file.prm: DEM fingering/Width = '0.22222" --stderr "too long"
  --stderr-below 2000 --absent ${work}/reliability_long_number_file
  -- sh -c "printf 'set Scene = dem_fingering\\ninclude %s\\nsubsection DEM fingering\\n  set Width = 0.%s\\nend\\n' '${df_ci}' $(printf '%0100000d' 0 | tr 0 2) > '${work}/reliability_long_number_file.prm' && exec '${granular}' '${work}/reliability_long_number_file.prm' --output '${work}/reliability_long_number_file'")
granular_e2e(reliability_long_non_number
  --exit 2 --stderr "--set 'Rayleigh-Taylor/Width=xxxxx" --stderr "(100000 characters)" --stderr "Double"
  --stderr-below 2000 --absent ${work}/reliability_long_non_number
  -- sh -c "exec '${granular}' '${rt_newtonian}' --set \"Rayleigh-Taylor/Width=$(printf '%0100000d' 0 | tr 0 x)\" --output '${work}/reliability_long_non_number'")

# dem_fingering's Yield criterion/Static friction and Critical value = 0
# were inside the declared ranges [0, ...]; the run settled the bed, then
# exited 2 with "yield criterion needs mu_s, Y_c, lambda_c and phi > 0",
# naming no entry. The ranges now exclude 0: refused while parsing, the
# entry named, nothing written.
# (Static friction is 'law' or a number > 0 since both fingering scenes
# share the entry, analysis/fingering_parameters.h.)
foreach(case "Static friction|must be 'law' or a number > 0" "Critical value|Double 1e-06")
  string(REPLACE "|" ";" fields "${case}")
  list(POP_FRONT fields entry expected)
  string(REPLACE " " "_" id "${entry}")
  granular_e2e(reliability_dem_fingering_yield_${id}_zero
    --exit 2 --stderr "Yield criterion/${entry}" --stderr "${expected}" --absent ${work}/reliability_dem_fingering_yield_${id}_zero
    -- ${granular} ${df_ci} --set "Yield criterion/${entry}=0" --output ${work}/reliability_dem_fingering_yield_${id}_zero)
endforeach()

# A dem_fingering container narrower than a grain (Width = 0.001 m; the
# grains of ci.prm reach 1.87 mm) or far narrower (0.0001 m) exited 3 as a
# numerical failure (a grain overlapping both side walls); layers that hold
# no grain (Fill solid fraction = 1e-6) exited 2 with "DEM: automatic time
# step needs at least one particle". Bad input: exit 2 before anything is
# written, naming the entry and what would be valid.
foreach(width 0.0001 0.001)
  granular_e2e(reliability_dem_fingering_width_${width}
    --exit 2 --stderr "DEM fingering/Width = ${width} m" --stderr "at least two grain diameters"
    --stderr "0.00374 m" --absent ${work}/reliability_dem_fingering_width_${width}
    -- ${granular} ${df_ci} --set "DEM fingering/Width=${width}" --output ${work}/reliability_dem_fingering_width_${width})
endforeach()
granular_e2e(reliability_dem_fingering_no_grain
  --exit 2 --stderr "DEM fingering/Light layer height = 0.015 m holds no grain" --stderr "Fill solid fraction 1e-06"
  --absent ${work}/reliability_dem_fingering_no_grain
  -- ${granular} ${df_ci} --set "DEM fingering/Fill solid fraction=1e-6" --output ${work}/reliability_dem_fingering_no_grain)

# DEM/Threads = 256 (inside Integer(1, 256)) on the CI dem_fingering box
# crawled: settling a 4 s run had not ended after 53 s, and a SIGTERM was
# answered 45 s (on a loaded machine more than 90 s) later, the settling
# polling only between its 0.02 s checks. Now the threads are capped at the
# cores with a warning, and settling polls every 10 steps: the short run
# ends well within the time limit, a signal is answered within seconds.
granular_e2e(reliability_dem_threads_256
  --exit 0 --stderr "DEM/Threads = 256 is more than the"
  -- ${granular} ${df_ci} --set "DEM/Threads=256" --set "DEM fingering/End time=0.2"
     --output ${work}/reliability_dem_threads_256)
set_tests_properties(e2e:reliability_dem_threads_256 PROPERTIES TIMEOUT 150)
granular_e2e(reliability_dem_threads_256_sigterm
  --exit 143 --status ${work}/reliability_dem_threads_256_sigterm interrupted --stderr "stopped by SIGTERM"
  -- ${GRANULAR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/probe/interrupt.py --signal TERM --after 1 --within 10
     --dir ${work}/reliability_dem_threads_256_sigterm
     -- ${granular} ${df_ci} --set "DEM/Threads=256" --set "DEM fingering/Settling time=100"
        --output ${work}/reliability_dem_threads_256_sigterm)

# A DEM checkpoint whose dem-fingering-state-parameters.txt was edited (a
# Seed or Vibration amplitude changed there and passed the same on the
# command line) resumed the old state as if made with the new value. The
# state now carries the checksum of the parameters file: refused, exit 2.
foreach(edit "DEM fingering/Seed=2" "Fluidization/Vibration amplitude=2e-3")
  string(REGEX REPLACE "=.*" "" entry "${edit}")
  string(REGEX REPLACE ".*=" "" value "${edit}")
  string(REGEX REPLACE ".*/" "" id "${entry}")
  string(REPLACE " " "_" id "${id}")
  set(dir ${work}/reliability_dem_fingering_forged_${id})
  granular_e2e(reliability_dem_fingering_forged_${id}
    --exit 2 --stderr "dem-fingering-state-parameters.txt is not the parameters file the checkpoint"
    --stderr "edited or replaced?"
    -- sh -c "'${granular}' '${df_ci}' --set 'DEM fingering/End time=0.2' --output '${dir}' > /dev/null && sed -i 's|^${entry} = .*|${entry} = ${value}|' '${dir}/dem-fingering-state-parameters.txt' && grep -q '^${entry} = ${value}$' '${dir}/dem-fingering-state-parameters.txt' && exec '${granular}' '${df_ci}' --set 'DEM fingering/Resume from checkpoint=true' --set 'DEM fingering/End time=0.4' --set '${edit}' --output '${dir}'")
endforeach()
# The same resume without the edit runs on.
set(dir ${work}/reliability_dem_fingering_unforged)
granular_e2e(reliability_dem_fingering_unforged
  --exit 0 --stdout "dem_fingering: resumed from dem-fingering-state.ckp at t = 0.2"
  -- sh -c "'${granular}' '${df_ci}' --set 'DEM fingering/End time=0.2' --output '${dir}' > /dev/null && exec '${granular}' '${df_ci}' --set 'DEM fingering/Resume from checkpoint=true' --set 'DEM fingering/End time=0.4' --output '${dir}'")
