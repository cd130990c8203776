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
