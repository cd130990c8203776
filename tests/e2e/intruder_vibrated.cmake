# End-to-end tests of the dem_intruder_vibrated scene (docs/theory/segregation.md,
# "The vibrated-box scene"). Included from CMakeLists.txt, which defines
# granular_e2e() and the paths.
set(vib ${work}/intruder_vibrated)

# (a) The intruder's own solid fraction from the radical Voronoi
# tessellation against the thesis' fit phi_I = (phi - 1)(d_I/d_p)^c + 1
# with c = -1.2 (Eq. 4.4, Fig. 4.8), phi the bulk's from the same
# tessellations: d_I = 2 d_p in the CI box (params/dem-intruder-vibrated-tiny.prm).
# Bounds: the ratio measured/fit in [0.95, 1.05]. It fails for phi_I = phi
# (ratio ~0.75, what a bed-sized cell would give), for the plain
# tessellation (its faces cut a large intruder: phi_I > 1) and for a
# packing that the walls have not made (the loose lattice: phi ~0.45).
# The bulk phi itself in [0.5, 0.66] (thesis 0.62; 0.617 measured in this
# small box, 0.636 in the default 10 d box). Measured (seed 1, A = 0.2 mm):
# phi_I = 0.839 against the fit's 0.833 (ratio 1.006), phi = 0.617; 12 s.
# The bed's centre moves over the 2 s window (horizontal MSD 0.52 d^2,
# the cage alone ~0.01): in [0.05, 3] d^2; a tracker never started, reset
# at every sample or in metres fails.
# Eq. 4.12's hydrostatic buoyancy, −(∂P/∂z) Ṽ_I over m_I g, the CG
# gradient from the filling's second half (the bed without its intruder):
# with P = tr σ / 3 it is (1 + 2K)/3 times Eq. 4.4's φ/φ_I for a stress
# ratio K = σ_xx/σ_zz, so between 0.5 (K = 1/4) and 1 (isotropic) of it,
# widened by its standard error (0.16 here): [0.4, 1.25]. Measured 0.603
# ± 0.155 against Eq. 4.4's 0.736 (ratio 0.82), −(∂P/∂z)/(ρ_p g) = 0.505
# against φ = 0.617 (K ≈ 0.73). It fails for the domain's cross-section
# instead of the walls' (the gradient 2.8 × too small), for P = tr σ
# (3 × too large), for a gradient of the wrong sign and for a missing key;
# the normalised gradient in [0.2, 0.7] (φ/3 to past φ) for the same.
granular_e2e(intruder_vibrated_tiny
  --exit 0 --ratio ${vib}_tiny intruder_solid_fraction_voronoi intruder_solid_fraction_fit 0.95 1.05
  --ratio ${vib}_tiny buoyancy_hydrostatic_over_weight lift_normalised_generalised_voronoi 0.4 1.25
  --above ${vib}_tiny pressure_gradient_over_rho_p_g 0.2 --below ${vib}_tiny pressure_gradient_over_rho_p_g 0.7
  --above ${vib}_tiny buoyancy_hydrostatic_over_weight_standard_error 0
  --above ${vib}_tiny bulk_solid_fraction 0.5 --below ${vib}_tiny bulk_solid_fraction 0.66
  --above ${vib}_tiny bed_msd_horizontal_centre_dp2 0.05 --below ${vib}_tiny bed_msd_horizontal_centre_dp2 3
  --file ${vib}_tiny dem-intruder-vibrated-series.csv --file ${vib}_tiny dem-intruder-vibrated-voronoi.csv
  --file ${vib}_tiny dem-intruder-vibrated.pvd --file ${vib}_tiny dem-intruder-vibrated-spring.png
  -- ${granular} ${params}/dem-intruder-vibrated-tiny.prm --output ${vib}_tiny)

# (b) The limit d_I = d_p: a bed sphere's own Voronoi solid fraction is the
# bulk's (phi_I = phi at D = 1, where the fit is exact), within 7 %
# (measured 0.955-1.01 over five short runs of 330 spheres with A = 1 mm,
# 1.026 with A = 0.2 mm); d_I = 2 gives
# 1.44, a cell of the wrong sphere or radius fails.
granular_e2e(intruder_vibrated_bed_sized
  --exit 0 --ratio ${vib}_bed_sized intruder_solid_fraction_voronoi bulk_solid_fraction 0.93 1.07
  -- ${granular} ${params}/dem-intruder-vibrated-tiny.prm --set "DEM intruder vibrated/Intruder diameter ratio=1"
     --output ${vib}_bed_sized)

# (c) Bad input: exit 2 naming the entry, nothing written.
foreach(bad "Intruder diameter ratio=6;Intruder diameter ratio" "Spring stiffness=0;Spring stiffness"
            "Intruder density ratio=-1;Intruder density ratio" "Vibration amplitude=0;Vibration amplitude"
            "Vibration frequency=-10;Vibration frequency")
  list(GET bad 0 setting)
  list(GET bad 1 name)
  string(REGEX REPLACE "[^A-Za-z]" "_" tag "${name}")
  granular_e2e(bad_intruder_vibrated_${tag}
    --exit 2 --stderr "DEM intruder vibrated/${name}" --absent ${work}/bad_intruder_vibrated_${tag}
    -- ${granular} ${params}/dem-intruder-vibrated-tiny.prm --set "DEM intruder vibrated/${setting}"
       --output ${work}/bad_intruder_vibrated_${tag})
endforeach()
