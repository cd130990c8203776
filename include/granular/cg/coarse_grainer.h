#ifndef granular_cg_coarse_grainer_h
#define granular_cg_coarse_grainer_h

/**
 * @file
 * Coarse graining of one snapshot: kernel x evaluation set -> Fields
 * (fields.h states the formulas and the compressive-positive sign).
 *
 * Contacts enter through the branch line integral int_0^1 G(r - r_i - s b) ds
 * (thesis Eq. 3.16 / 6B5). It is evaluated
 *  - exactly for profiles (difference of the 1D kernel's cumulative),
 *  - exactly for the fully averaged box (length of branch inside the box),
 *  - for resolved points by Gauss-Legendre quadrature on the part of the
 *    branch inside the kernel's support (exact for the Heaviside; the
 *    integrand is smooth there for Gaussian and Lucy).
 * Periodic directions of the snapshot box are honoured by the nearest image
 * (with Lees-Edwards shifts of position and velocity when the box has them),
 * which needs the kernel cut-off plus half a branch below half the period
 * (checked; InputError otherwise).
 */

#include <granular/cg/evaluation_set.h>
#include <granular/cg/fields.h>
#include <granular/cg/kernel.h>
#include <granular/cg/snapshot.h>

#include <vector>

namespace granular::cg
{
  struct CoarseGrainingOptions
  {
    KernelType kernel = KernelType::gaussian;
    /// w in m: Heaviside radius, Gaussian standard deviation, Lucy support.
    /// Must be > 0, except for the fully averaged box, which uses no kernel.
    double width = 0.0;
    /// 3: spheres; 2: disks moving in the x-y plane (z ignored).
    int dimension = 3;
    /// Gauss-Legendre points along a branch (resolved points only, 1..64).
    int quadrature_points = 12;
    /// Also compute Fields::velocity_gradient (gaussian or lucy kernels,
    /// resolved points or profiles; InputError otherwise).
    bool velocity_gradient = false;
    /// Particle types (Particle::type; our DEM writes species + 1) whose solid
    /// fractions are also resolved one by one, in this order, into
    /// Fields::species_solid_fraction (and the columns phi_type<t>,
    /// fraction_type<t>). Each particle adds the same term V_i G to its type's
    /// entry as to the total, so the entries sum to the total when every type
    /// present is listed; particles of other types count in the total only.
    /// Distinct types; empty: no per-species fields.
    std::vector<int> species_types{};
  };

  class CoarseGrainer
  {
  public:
    /// Throws InputError for a bad width, dimension, quadrature or axis.
    CoarseGrainer(const CoarseGrainingOptions &options, EvaluationSet points);

    /// Fields at every evaluation point, in the order of the set. Throws
    /// NumericalFailure for non-finite particle or contact data, InputError
    /// for a kernel or branch too long for a periodic direction.
    std::vector<Fields> evaluate(const Snapshot &snapshot) const;

    const CoarseGrainingOptions &options() const { return opts; }
    const EvaluationSet         &evaluation_set() const { return set; }
    const Kernel                &kernel() const { return g; }
    /// "gaussian", "lucy", "heaviside", or "box" for the fully averaged mode.
    std::string                  kernel_name() const;

  private:
    struct Geometry; // per-snapshot constants (periods, area or volume)

    Geometry geometry(const Snapshot &snapshot) const;
    /// Which directions take periodic images in this mode.
    std::array<bool, 3> image_axes() const;
    /// Kernel weight of a particle at x; `image` receives the image used.
    double   particle_weight(const Geometry &geo, const Eigen::Vector3d &point,
                             const Eigen::Vector3d &x, Image &image) const;
    /// Gradient of the weight with respect to the point, at displacement d.
    Eigen::Vector3d weight_gradient(const Geometry &geo, const Eigen::Vector3d &d) const;
    double   branch_weight(const Geometry &geo, const Eigen::Vector3d &point,
                           const Contact &c) const;
    double   branch_weight_resolved(const Eigen::Vector3d &d, const Eigen::Vector3d &b) const;
    double   branch_weight_box(const Geometry &geo, const Contact &c) const;
    void     check_contacts(const Geometry &geo, const Snapshot &snapshot) const;
    void     check_finite(const Snapshot &snapshot) const;
    /// `slot[i]`: index into species_types of particle i's type, or -1.
    void     add_particles(const Geometry &geo, const Snapshot &s, const Eigen::Vector3d &point,
                           const std::vector<std::size_t> &candidates, const std::vector<int> &slot,
                           Fields &f) const;

    CoarseGrainingOptions opts;
    EvaluationSet         set;
    Kernel                g;
    std::vector<double>   gl_nodes, gl_weights; ///< on [0, 1]
  };
} // namespace granular::cg

#endif
