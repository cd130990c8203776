# Catch2 v2 unit tests, one executable per module (tests/<module>/*.cc),
# plus end-to-end tests that run the `granular` executable (tests/e2e).
add_library(granular_catch_main OBJECT catch_main.cc)
target_link_libraries(granular_catch_main PUBLIC Catch2::Catch2)
include(Catch)

macro(granular_tests module)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module} AND TARGET granular_${module})
    granular_add_tests(${module} ${ARGN})
  endif()
endmacro()

granular_tests(core      DEALII)
granular_tests(io)
granular_tests(stability)
granular_tests(segregation)
granular_tests(rheology  DEALII)
granular_tests(analysis)
granular_tests(fluidization DEALII)
granular_tests(dem       DEALII)
granular_tests(cg        DEPENDS dem calibration)
granular_tests(continuum DEALII LABELS fe)
add_test(NAME continuum:mpi_two_ranks COMMAND mpirun --allow-run-as-root --oversubscribe -np 2 $<TARGET_FILE:test_continuum>)
# The [.mpi] tests are hidden from the serial runs (one rank would compare a
# solution with itself) and run here only.
add_test(NAME continuum:mpi_two_ranks_chute
  COMMAND mpirun --allow-run-as-root --oversubscribe -np 2 $<TARGET_FILE:test_continuum> "[mpi]")
granular_tests(calibration DEALII LABELS slow)
granular_tests(scenes DEALII)

add_subdirectory(e2e)
