# Module libraries. Each folder src/<module> is one library; a module that is
# not there yet is skipped, so modules can be added one at a time.
# DEALII marks modules that include deal.II headers (ParameterHandler, FE);
# the others build from plain C++ and Eigen.
macro(granular_module name)
  file(GLOB_RECURSE _module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cc)
  if(_module_sources)
    granular_add_module(${name} ${ARGN})
    list(APPEND GRANULAR_MODULES granular_${name})
  endif()
endmacro()

set(GRANULAR_MODULES)
granular_module(io)
granular_module(core        DEALII DEPENDS io LIBS Threads::Threads)
target_sources(granular_core PRIVATE ${GRANULAR_VERSION_CC})
add_dependencies(granular_core granular_version_file)
granular_module(stability   DEPENDS core LIBS Eigen3::Eigen)
granular_module(segregation DEPENDS core analysis LIBS VoroPlusPlus::voro++)
granular_module(rheology    DEALII DEPENDS core)
granular_module(analysis    DEALII DEPENDS core LIBS FFTW::fftw3 Eigen3::Eigen)
granular_module(fluidization DEALII DEPENDS core)
granular_module(dem         DEALII DEPENDS core io fluidization LIBS Eigen3::Eigen Threads::Threads)
# The DEM force loop is the hot path of every DEM scene: the DEM library gets
# -O3 on top of deal.II's -O2, and sqrt without errno and no FP traps, so
# that the batched contact law vectorises (src/dem/system_forces.cc); no
# fused multiply-add (-ffp-contract=off), so that the same code gives the
# same bits whatever vector width it is compiled for. The hot loops are
# compiled for AVX-512, AVX2 and the baseline and the widest the CPU has is
# taken at start-up (src/dem/hot_path.h), so the portable build runs the
# wide vectors too. Opt-in: the whole library for the build machine's CPU
# only (not portable).
option(GRANULAR_DEM_NATIVE "Compile the DEM library with -march=native (not portable)" OFF)
if(TARGET granular_dem)
  target_compile_options(granular_dem PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>
                         -fno-math-errno -fno-trapping-math -ffp-contract=off)
  if(GRANULAR_DEM_NATIVE)
    target_compile_options(granular_dem PRIVATE -march=native)
    target_compile_definitions(granular_dem PRIVATE GRANULAR_DEM_NATIVE_BUILD)
  endif()
endif()
granular_module(cg          DEPENDS core io LIBS Eigen3::Eigen)
granular_module(continuum   DEALII DEPENDS core io rheology
                            LIBS SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared)
granular_module(calibration DEALII DEPENDS core io dem cg rheology analysis)
# The intruder scenes' measurements (segregation/chute_lift_measurement.h,
# vibrated_box_voronoi.h, bed_mobility.h, bed_pressure_gradient.h) read DEM
# systems, coarse-grain their frames and take batch means: segregation uses
# calibration, and through it dem and cg.
if(TARGET granular_segregation AND TARGET granular_calibration)
  target_link_libraries(granular_segregation PUBLIC granular_calibration)
endif()
granular_module(scenes      DEALII DEPENDS core io)
# Scenes use whichever modules exist.
foreach(mod ${GRANULAR_MODULES})
  if(NOT mod STREQUAL granular_scenes AND NOT mod STREQUAL granular_core)
    target_link_libraries(granular_scenes PUBLIC ${mod})
  endif()
endforeach()

add_executable(granular app/main.cc app/driver.cc)
target_link_libraries(granular PRIVATE granular_scenes)
granular_use_dealii(granular PRIVATE)
set_target_properties(granular PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
