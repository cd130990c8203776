#ifndef granular_calibration_fingering_sample_h
#define granular_calibration_fingering_sample_h

/**
 * @file
 * One sample of a particle fingering run: a species-tagged frame (our DEM
 * or a LIGGGHTS/LAMMPS dump) coarse grained on a grid in the container's
 * frame, the fraction of the upper medium per cell, the interface z(x),
 * its spectrum and the granular pressure on it. Shared by the simulating
 * and the dump-reading modes of the dem_fingering scene and by the test of
 * the two routes into the fingering analysis (tests/scenes/fingering_pipeline.cc).
 */

#include <granular/analysis/interface.h>
#include <granular/analysis/spectrum.h>
#include <granular/cg/snapshot.h>

#include <vector>

namespace granular::calibration
{
  struct FingeringGrid
  {
    int    dimension = 2;      ///< 2: disks in x-y (up = y); 3: spheres (up = z)
    double x_lo = 0, x_hi = 0; ///< [m] between the side walls (container frame)
    double z_lo = 0, z_hi = 0; ///< [m] floor to above the bed (container frame)
    double y_lo = 0, y_hi = 0; ///< [m] 3D: the slab's depth (averaged over)
    double spacing = 0;        ///< [m] grid cell edge
    double width   = 0;        ///< [m] CG Gaussian standard deviation
    int    upper_type = 2;     ///< particle type of the medium that starts on top
    /// Cells with a solid fraction below this are empty (above the bed,
    /// voids): they take the value of the nearest cell below them.
    double empty_solid_fraction = 0.05;
    double disk_thickness = 0; ///< [m] 2D: CG pressures per length are divided by it
    bool   spectrum_from_contour = false;
    double wall_margin = 0;    ///< [m]
  };

  struct FingeringSampleResult
  {
    analysis::InterfaceProfile profile; ///< z in the container frame
    analysis::Spectrum         spectrum;
    double pressure = 0;       ///< [Pa] mean CG pressure on the interface
    double solid_fraction = 0; ///< mean over the non-empty cells
    double mean_height_upper = 0, mean_height_lower = 0; ///< [m] volume-weighted, container frame
    /// [Pa] CG kinetic pressure (velocity fluctuations about the local mean)
    /// averaged over the cells inside each medium's bulk (upper-medium
    /// fraction above 0.9, below 0.1); 0 where a medium has no such cell.
    double kinetic_pressure_upper = 0, kinetic_pressure_lower = 0;
  };

  /// `offset` [m]: the container's displacement along up at the frame's time.
  FingeringSampleResult sample_fingering(const cg::Snapshot &frame, const FingeringGrid &grid, double offset);

  /// [J] Kinetic energy of translation, sum of m |v|^2 / 2 over the frame's particles.
  double kinetic_energy(const cg::Snapshot &frame);
} // namespace granular::calibration

#endif
