#ifndef granular_dem_gas_mean_field_h
#define granular_dem_gas_mean_field_h

/**
 * @file
 * A mean-field gas for a fluidized DEM bed: not a CFD solver. Gas enters
 * the container's floor with the superficial velocity U (volume flux per
 * area, relative to the floor) and flows straight up. On a coarse grid of
 * cells over the container (the thesis' CFD–DEM uses 5 mm cells) every
 * update() shares each particle's volume among the cells around its centre
 * (cloud in cell: linear weights between the nearest cell centres; binning
 * by centre alone scatters φ strongly in cells of 10–20 grains, and the
 * drag per volume, ∝ φ/ε² at low Re, turns that scatter into excess drag:
 * a settled disk bed at 0.5 U_mf had 0.76 of its weight carried by binned
 * cells, 0.34 with these weights) into a solid fraction φ per cell and a mean vertical velocity
 * ū_p. Per cell:
 *
 *   gas velocity   u_f = (U + V_box − φ ū_p) / ε  along up, 0 across
 *                  (mixture volume flux U + V_box through every horizontal
 *                  section of the rigidly moving container, V_box its
 *                  velocity; no lateral gas flow),
 *   drag           f_d,i = V_i (a + b |w|) w,  w = u_f − v_i, with φ and u_f
 *                  interpolated to the particle with the same weights (Koch–Hill,
 *                  fluidization/koch_hill.h, via dem::koch_hill_drag),
 *   pressure       the gas momentum balance without gas inertia and viscous
 *                  stress, ε ∂p/∂z = −Σ_cell f_d,up / V_cell − ε ρ_f g, solved
 *                  up each column from p = 0 above the top cell,
 *   force          F_i = f_d,i − V_i ∇p, ∇p interpolated (the thesis' Eq. 6.6 without the
 *                  viscous term; drag and pressure-gradient force). For
 *                  disks V_i ∇p is scaled by φ₃/φ₂ of the cell (below), so
 *                  Σ F_i = pressure drop × area − the gas' weight exactly.
 *
 * In a uniform packed bed this gives F_i = f_d,i / ε + V_i ρ_f g and a
 * pressure drop over a bed of height H of φ H f_d/(V ε) + ρ_f g H, the
 * Carman–Kozeny law 180 μ φ² U H / (ε³ d²) at low Re; the bed is carried
 * from U_mf = minimum_fluidization_velocity() on.
 *
 * Disks (Dimension 2) have area fractions φ₂ of up to 0.91: the drag
 * uses the three-dimensional equivalent of Hoomans et al. (1996),
 * φ₃ = 2/√(π√3) φ₂^{3/2} (hexagonal 0.907 → fcc 0.740), and each disk's
 * volume π r² t (so drag and weight scale alike).
 *
 * Flow `darcy` lifts the straight-up assumption: the gas may cross
 * between columns and channel through looser regions (light fingers).
 * Per cell the gas momentum balance without inertia, ε ∇p = −f_d + ε ρ_f g
 * with the drag per volume f_d = β (u_f − ū_p), is written as the gas flux
 * relative to the solids
 *
 *   q = ε (u_f − ū_p) = −k (∇p − ρ_f g),   k = ε² / β,
 *
 * with β the drag per volume per slip of the cell's particles (their
 * Koch–Hill coefficients, summed with the cloud-in-cell weights), and the
 * mixture's volume balance ∇·(q + ū_p) = 0 on the cells (finite volumes,
 * harmonic face means of k): the flux U + V_box enters through the floor,
 * p = 0 at the top of the grid, no flux through the side walls. A sparse
 * Cholesky solve (Eigen) gives p; β depends on the slip, so the solve is
 * repeated with the new gas velocities (Picard) until they change by less
 * than 10⁻⁶ of U. The particle force is the same drag plus −V_i ∇p, now
 * with all components. In a laterally uniform bed it is the column model.
 *
 * What this leaves out next to CFD–DEM (docs/theory/dem_fingering.md):
 * with `columns`, lateral gas flow and pressure redistribution (no
 * channelling through light fingers; U is the same in every column); with
 * either, gas inertia and viscous stress, compressibility.
 */

#include <granular/dem/contact_geometry.h>
#include <granular/dem/koch_hill_drag.h>
#include <granular/fluidization/gas_parameters.h>

#include <cstddef>
#include <functional>
#include <vector>

namespace granular::dem
{
  class DemSystem;
  struct ParticleSet;

  /// How the gas crosses the bed: straight up each column, or by a Darcy pressure solve.
  using fluidization::GasFlow;

  struct GasMeanFieldOptions
  {
    GasProperties gas;
    double        superficial_velocity = 0.0;  ///< U [m/s] upward, relative to the floor
    double        cell_size            = 5e-3; ///< [m] target edge (cells are fitted to the container)
    Vector3       lo = Vector3::Zero();        ///< [m] container corner at rest (the grid moves with it)
    Vector3       hi = Vector3::Ones();        ///< [m]; hi[up] is the top of the grid
    /// Solid fraction used for the drag is capped here (a transient overlap
    /// of bins must not make ε → 0).
    double        maximum_solid_fraction = 0.74;
    /// false: drag only (no −V ∇p term), as UniformGasFlow.
    bool          pressure_gradient_force = true;
    GasFlow       flow = GasFlow::columns;
  };

  /// Hoomans et al. (1996): 3D-equivalent solid fraction of a disk area fraction.
  double disk_equivalent_solid_fraction(double area_fraction);

  class GasMeanField
  {
  public:
    /// Reads the system's dimension, up axis, disk thickness, gravity and
    /// species densities. InputError for U < 0 or non-finite, a cell size
    /// ≤ 0, or a container with hi ≤ lo.
    GasMeanField(const DemSystem &system, const GasMeanFieldOptions &settings);

    /// Bins the current particles of `system` (container offset included)
    /// and solves the column pressures.
    void update(const DemSystem &system);

    /// The force on particle i from the last update (drag with the particle's
    /// current velocity, plus the pressure-gradient force of its cell).
    Vector3 force(const ParticleSet &particles, std::size_t i) const;

    /// The gas force as a DemSystem external force. It reads the fields of
    /// the last update(): call update() every few steps (the cells are
    /// several diameters large, the bed moves slowly through them).
    std::function<Vector3(const ParticleSet &, std::size_t, double)> external_force() const;

    /// [Pa] pressure at the floor minus above the bed, mean over columns:
    /// the pressure drop of the bed (per unit of the thickness-independent
    /// area: in 2D the cell volumes carry the disk thickness).
    double pressure_drop() const;
    /// [Pa] bed weight per floor area (Σ m g / A) of the particles binned in the last update.
    double weight_per_area() const { return weight_area; }

    std::size_t nx() const { return n_h; }         ///< columns along the first horizontal axis
    std::size_t ny() const { return n_depth; }     ///< along the second (1 in 2D)
    std::size_t nz() const { return n_up; }        ///< cells along up
    /// φ (3D-equivalent for disks) of cell (i, j, k): i, j horizontal, k up.
    double solid_fraction(std::size_t i, std::size_t j, std::size_t k) const { return phi[index(i, j, k)]; }
    /// [m/s] gas velocity along up in cell (i, j, k).
    double gas_velocity(std::size_t i, std::size_t j, std::size_t k) const { return u_gas[index(i, j, k)][up]; }
    /// [m/s] gas velocity vector in cell (i, j, k) (lateral components 0 with flow `columns`).
    Vector3 gas_velocity_vector(std::size_t i, std::size_t j, std::size_t k) const { return u_gas[index(i, j, k)]; }
    /// Picard iterations of the last update's Darcy solve (0 with flow `columns`).
    unsigned darcy_iterations() const { return picard; }
    /// [Pa] pressure at the centre of cell (i, j, k).
    double pressure(std::size_t i, std::size_t j, std::size_t k) const { return p[index(i, j, k)]; }
    const GasMeanFieldOptions &settings() const { return s; }

  private:
    std::size_t index(std::size_t i, std::size_t j, std::size_t k) const { return (k * n_depth + j) * n_h + i; }
    /// The cells a particle at x (container offset included) shares its
    /// volume with, and their weights (cloud in cell; they sum to 1).
    struct Stencil
    {
      std::size_t cell[8]   = {};
      double      weight[8] = {};
      int         n         = 0;
    };
    Stencil     stencil(const Vector3 &x) const;
    /// Koch–Hill drag of particle i with φ and u_f interpolated with its stencil.
    Vector3     drag(const ParticleSet &particles, std::size_t i, const Stencil &st) const;
    double      particle_volume(const ParticleSet &particles, std::size_t i) const;
    /// Flow `darcy`: p, ∇p and u_f of every cell (gas_darcy.cc).
    void        solve_darcy(const ParticleSet &particles, const std::vector<Stencil> &stencils, double v_box);

    GasMeanFieldOptions s;
    int                  dimension = 3, up = 2, axis_h = 0, axis_d = 1;
    double               thickness = 0; ///< disk thickness in 2D
    std::vector<double>  density;       ///< per species
    double               gravity = 9.81;
    std::size_t          n_h = 1, n_depth = 1, n_up = 1;
    double               dh = 0, dd = 0, du = 0, cell_volume = 0;
    Vector3              offset = Vector3::Zero(); ///< container offset at the last update
    std::vector<double>  phi, p;           ///< per cell
    std::vector<Vector3> u_gas, grad_p, mean_v; ///< per cell: gas velocity, ∇p, mean particle velocity
    std::vector<double>  volume_scale; ///< per cell: φ over the particles' volume fraction
    double               weight_area = 0;
    unsigned             picard = 0;
  };
} // namespace granular::dem

#endif
