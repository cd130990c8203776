#ifndef granular_dem_hot_path_h
#define granular_dem_hot_path_h

// Private to src/dem: how the DEM's hot loops (the force pass, the kick and
// drift) get code for wide vectors without giving up a portable binary.
//
// GRANULAR_DEM_HOT marks a loop's entry point. With GCC on x86-64 the
// compiler emits it three times (x86-64-v4: AVX-512; x86-64-v3: AVX2;
// baseline: SSE2) and the dynamic loader picks the widest one the CPU has
// (an ifunc, resolved once at start-up). The library is compiled with
// -ffp-contract=off, so no clone fuses a multiply-add and all three give
// the same bits. A native build (-march=native) needs no clones.
//
// GRANULAR_DEM_INLINE marks what a hot loop calls: it must be inlined into
// each clone, since a call that stays a call would run the baseline code.

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
  !defined(GRANULAR_DEM_NATIVE_BUILD)
#  define GRANULAR_DEM_HOT __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#  define GRANULAR_DEM_HOT
#endif

#if defined(__GNUC__)
#  define GRANULAR_DEM_INLINE        [[gnu::always_inline]] inline
#  define GRANULAR_DEM_LAMBDA_INLINE __attribute__((always_inline))
#else
#  define GRANULAR_DEM_INLINE inline
#  define GRANULAR_DEM_LAMBDA_INLINE
#endif

#endif
