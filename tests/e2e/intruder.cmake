# End-to-end tests of the dem_intruder_chute scene (docs/theory/segregation.md,
# "The chute scene"). Included from CMakeLists.txt, which defines
# granular_e2e() and the paths.
set(intr ${work}/intruder_chute)

# (a) The sign of the lift in the thesis' Fig. 5.7 regime: an intruder of
# d_I/d_p = 2 and rho_I = rho_p (between the maximum at 1.5 and the sign
# change at 4) rises. CI box 6 d x 6 d, depth ~10 d, theta = 24 deg, window
# 100 sqrt(d/g). Measured (seeds 1, 2): F_lift/(m_I g_y) = 2.16 +- 0.25 and
# 1.86 +- 0.22 (batch-means SE, 6 sub-windows): above 1 by more than 3 SE.
# Bounds: above 1 (rises), and F_lift/(rho_p g_y V_I) above 1.2 (the same
# here, rho_I = rho_p): a spring force of the wrong sign would give
# 2 - 2.16 < 0.
granular_e2e(intruder_chute_tiny
  --exit 0 --above ${intr}_tiny lift_normalised 1 --above ${intr}_tiny intruder_rises 0.5
  --above ${intr}_tiny lift_over_rho_p_g_V 1.2
  --file ${intr}_tiny dem-intruder-chute-spring.csv --file ${intr}_tiny dem-intruder-chute-cg.csv
  --file ${intr}_tiny dem-intruder-chute-series.csv --file ${intr}_tiny dem-intruder-chute.pvd
  -- ${granular} ${params}/dem-intruder-chute-tiny.prm --output ${intr}_tiny)

# (b) The spring's mean force does not depend on its stiffness: the same
# case at 20 and 200 N/m beside the 80 N/m run above, every pair within
# 2 combined standard errors (stiffness_agreement.py prints the distances).
# Measured F_s = -0.0089 +- 0.0033, -0.0136 +- 0.0030, -0.0110 +- 0.0039 N
# (20, 80, 200 N/m): 1.07, 0.43, 0.53 combined SE apart. Not 5 N/m: over
# four seeds of 400 sqrt(d/g) its lift is 13 % below 200 N/m's, 2.8
# combined errors (params/dem-intruder-chute-stiffness-sweep.prm,
# docs/validation/segregation.md section 5.1).
foreach(k 20 200)
  granular_e2e(intruder_chute_stiffness_${k}
    --exit 0 --file ${intr}_stiffness_${k} summary.json
    -- ${granular} ${params}/dem-intruder-chute-tiny.prm --set "DEM intruder chute/Spring stiffness=${k}"
       --output ${intr}_stiffness_${k})
  set_tests_properties(e2e:intruder_chute_stiffness_${k} PROPERTIES FIXTURES_SETUP intruder_stiffness)
endforeach()
set_tests_properties(e2e:intruder_chute_tiny PROPERTIES FIXTURES_SETUP intruder_stiffness)
granular_e2e(intruder_chute_stiffness_independent
  --exit 0 --stdout "combined standard errors"
  -- ${GRANULAR_PYTHON} ${e2e}/intruder/stiffness_agreement.py 2
     ${intr}_stiffness_20 ${intr}_tiny ${intr}_stiffness_200)
set_tests_properties(e2e:intruder_chute_stiffness_independent PROPERTIES FIXTURES_REQUIRED intruder_stiffness)

# (c) Bad input: exit 2 naming the entry, nothing written.
granular_e2e(bad_intruder_larger_than_box
  --exit 2 --stderr "DEM intruder chute/Intruder diameter ratio" --absent ${intr}_bad_size
  -- ${granular} ${params}/dem-intruder-chute-tiny.prm --set "DEM intruder chute/Intruder diameter ratio=5"
     --output ${intr}_bad_size)
granular_e2e(bad_intruder_spring_stiffness
  --exit 2 --stderr "DEM intruder chute/Spring stiffness" --absent ${intr}_bad_spring
  -- ${granular} ${params}/dem-intruder-chute-tiny.prm --set "DEM intruder chute/Spring stiffness=0"
     --output ${intr}_bad_spring)
granular_e2e(bad_intruder_density_ratio
  --exit 2 --stderr "DEM intruder chute/Intruder density ratio" --absent ${intr}_bad_density
  -- ${granular} ${params}/dem-intruder-chute-tiny.prm --set "DEM intruder chute/Intruder density ratio=-1"
     --output ${intr}_bad_density)
