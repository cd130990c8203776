#include "bins.h"

#include <granular/cg/coarse_grainer.h>
#include <granular/cg/quadrature.h>
#include <granular/core/errors.h>

#include <algorithm>
#include <cmath>

namespace granular::cg
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;

    int kernel_dimension(const CoarseGrainingOptions &o, const EvaluationSet &s)
    {
      if (o.dimension != 2 && o.dimension != 3)
        throw InputError("coarse-graining dimension must be 2 (disks) or 3 (spheres), got " +
                         std::to_string(o.dimension));
      return s.resolution == Resolution::profile ? 1 : o.dimension;
    }

    /// The box mode uses no kernel, so it needs no width; a placeholder of
    /// 1 m keeps the (unused) kernel valid.
    double kernel_width(const CoarseGrainingOptions &o, const EvaluationSet &s)
    {
      return s.resolution == Resolution::box && o.width == 0.0 ? 1.0 : o.width;
    }

    /// Keeps the first dim components: disks live in the x-y plane.
    Eigen::Vector3d in_plane(Eigen::Vector3d v, int dim)
    {
      for (int a = dim; a < 3; ++a)
        v[a] = 0.0;
      return v;
    }
  } // namespace

  struct CoarseGrainer::Geometry
  {
    Box    box;
    double inverse_measure = 1.0; ///< 1/A (profile) or 1/V (box)
  };

  CoarseGrainer::CoarseGrainer(const CoarseGrainingOptions &options, EvaluationSet points)
    : opts(options)
    , set(std::move(points))
    , g(options.kernel, kernel_width(options, set), kernel_dimension(options, set))
  {
    if (opts.quadrature_points < 1 || opts.quadrature_points > 64)
      throw InputError("coarse-graining quadrature points must be in 1..64, got " +
                       std::to_string(opts.quadrature_points));
    if (set.resolution == Resolution::profile && set.axis >= opts.dimension)
      throw InputError("coarse-graining profile axis " + std::to_string(set.axis) +
                       " does not exist for disks (dimension 2): use 0 (x) or 1 (y)");
    if (set.resolution == Resolution::box)
      for (int a = 0; a < opts.dimension; ++a)
        if (!(set.box_hi[a] > set.box_lo[a]))
          throw InputError("coarse-graining averaging box must have hi > lo in every direction");
    if (opts.velocity_gradient)
      {
        if (set.resolution == Resolution::box)
          throw InputError("velocity gradients need resolved points or a profile, not the "
                           "fully averaged box");
        g.gradient_normalisation(); // throws for the heaviside kernel
      }
    for (std::size_t a = 0; a < opts.species_types.size(); ++a)
      for (std::size_t b = 0; b < a; ++b)
        if (opts.species_types[a] == opts.species_types[b])
          throw InputError("coarse-graining species types: type " +
                           std::to_string(opts.species_types[a]) + " is listed twice");
    gauss_legendre_unit(opts.quadrature_points, gl_nodes, gl_weights);
  }

  std::string CoarseGrainer::kernel_name() const
  {
    return set.resolution == Resolution::box ? "box" : to_string(g.type());
  }

  CoarseGrainer::Geometry CoarseGrainer::geometry(const Snapshot &snapshot) const
  {
    Geometry              geo{snapshot.box, 1.0};
    const Eigen::Vector3d L   = snapshot.box.length();
    const int             dim = opts.dimension;
    if (set.resolution == Resolution::profile)
      {
        // Averaged over the box extent of the other in-plane directions.
        double area = 1.0;
        for (int a = 0; a < dim; ++a)
          if (a != set.axis)
            area *= L[a];
        if (!(area > 0.0))
          throw InputError("coarse-graining profile: the snapshot box has no extent across the "
                           "profile axis (set the box bounds)");
        geo.inverse_measure = 1.0 / area;
      }
    else if (set.resolution == Resolution::box)
      {
        double volume = 1.0;
        for (int a = 0; a < dim; ++a)
          volume *= set.box_hi[a] - set.box_lo[a];
        geo.inverse_measure = 1.0 / volume;
      }
    // The nearest image is the only one inside the support if c <= L/2.
    for (int a = 0; a < dim; ++a)
      {
        const bool resolved = set.resolution == Resolution::resolved ||
                              (set.resolution == Resolution::profile && a == set.axis);
        if (resolved && snapshot.box.periodic[a] && g.cutoff() > 0.5 * L[a])
          throw InputError("coarse-graining kernel cut-off " + std::to_string(g.cutoff()) +
                           " m exceeds half the periodic box length " +
                           std::to_string(0.5 * L[a]) + " m along " + "xyz"[a] +
                           "; choose a smaller width");
      }
    return geo;
  }

  void CoarseGrainer::check_finite(const Snapshot &snapshot) const
  {
    // A NaN in would be a NaN field out; name the culprit instead.
    for (const Particle &p : snapshot.particles)
      if (!p.position.allFinite() || !p.velocity.allFinite() || !std::isfinite(p.mass) ||
          !std::isfinite(p.radius))
        throw NumericalFailure("coarse graining: particle " + std::to_string(p.id) + " at step " +
                               std::to_string(snapshot.step) + " has a non-finite value");
    for (const Contact &c : snapshot.contacts)
      if (!c.position_i.allFinite() || !c.branch.allFinite() || !c.force_on_i.allFinite())
        throw NumericalFailure("coarse graining: contact " + std::to_string(c.id_i) + "-" +
                               std::to_string(c.id_j) + " at step " +
                               std::to_string(snapshot.step) + " has a non-finite value");
  }

  void CoarseGrainer::check_contacts(const Geometry &geo, const Snapshot &snapshot) const
  {
    const Eigen::Vector3d L = geo.box.length();
    for (const Contact &c : snapshot.contacts)
      for (int a = 0; a < opts.dimension; ++a)
        {
          // A profile resolves one axis; the others are averaged over.
          if (!geo.box.periodic[a] || (set.resolution == Resolution::profile && a != set.axis))
            continue;
          const double reach = set.resolution == Resolution::box ? std::abs(c.branch[a])
                                                                  : g.cutoff() + 0.5 * std::abs(c.branch[a]);
          const double limit = set.resolution == Resolution::box ? L[a] : 0.5 * L[a];
          if (reach > limit)
            throw InputError("contact " + std::to_string(c.id_i) + "-" + std::to_string(c.id_j) +
                             ": branch of " + std::to_string(c.branch.norm()) +
                             " m is too long for the periodic box along " + "xyz"[a] +
                             " (is it the nearest image?)");
        }
  }

  std::array<bool, 3> CoarseGrainer::image_axes() const
  {
    // A profile takes images along its axis only: the others are averaged.
    std::array<bool, 3> axes{{false, false, false}};
    for (int a = 0; a < opts.dimension; ++a)
      axes[a] = set.resolution != Resolution::profile || a == set.axis;
    return axes;
  }

  double CoarseGrainer::particle_weight(const Geometry &geo, const Eigen::Vector3d &point,
                                        const Eigen::Vector3d &x, Image &image) const
  {
    const int dim = opts.dimension;
    if (set.resolution == Resolution::box)
      {
        // Half-open box, so boxes that tile space count a particle once.
        const Eigen::Vector3d y = wrap_into_box(geo.box, x);
        for (int a = 0; a < dim; ++a)
          if (y[a] < set.box_lo[a] || y[a] >= set.box_hi[a])
            return 0.0;
        return geo.inverse_measure;
      }
    image                   = nearest_image(geo.box, point, x, image_axes());
    image.displacement      = in_plane(image.displacement, dim);
    const Eigen::Vector3d &d = image.displacement;
    return set.resolution == Resolution::profile ? g.value(d[set.axis]) * geo.inverse_measure
                                                 : g.value(d.norm());
  }

  Eigen::Vector3d CoarseGrainer::weight_gradient(const Geometry &geo, const Eigen::Vector3d &d) const
  {
    Eigen::Vector3d grad = Eigen::Vector3d::Zero();
    if (set.resolution == Resolution::profile)
      {
        const double t = d[set.axis];
        grad[set.axis] = (t < 0 ? -1.0 : 1.0) * g.radial_derivative(t) * geo.inverse_measure;
      }
    else if (const double r = d.norm(); r > 0.0)
      grad = g.radial_derivative(r) / r * d;
    return grad;
  }

  double CoarseGrainer::branch_weight_resolved(const Eigen::Vector3d &d,
                                               const Eigen::Vector3d &b) const
  {
    // The branch point d - s b lies in the support where
    // |b|^2 s^2 - 2 (d.b) s + |d|^2 - c^2 <= 0.
    const double bb = b.squaredNorm(), db = d.dot(b), c = g.cutoff();
    if (bb == 0.0)
      return g.value(d.norm());
    const double disc = db * db - bb * (d.squaredNorm() - c * c);
    if (disc <= 0.0)
      return 0.0;
    const double root = std::sqrt(disc);
    const double s0 = std::max(0.0, (db - root) / bb), s1 = std::min(1.0, (db + root) / bb);
    if (s1 <= s0)
      return 0.0;
    double sum = 0.0;
    for (std::size_t q = 0; q < gl_nodes.size(); ++q)
      {
        const double s = s0 + (s1 - s0) * gl_nodes[q];
        // Clamped so round-off at the support edge never drops a node.
        sum += gl_weights[q] * g.value(std::min((d - s * b).norm(), c));
      }
    return sum * (s1 - s0);
  }

  double CoarseGrainer::branch_weight_box(const Geometry &geo, const Contact &c) const
  {
    const int             dim = opts.dimension;
    const Eigen::Vector3d L   = geo.box.length();
    const Eigen::Vector3d x0  = wrap_into_box(geo.box, c.position_i);
    // A branch shorter than the period can reach the box through the
    // images shifted by -L, 0, +L only.
    std::array<int, 3> n_lo{{0, 0, 0}}, n_hi{{0, 0, 0}};
    for (int a = 0; a < dim; ++a)
      if (geo.box.periodic[a])
        n_lo[a] = -1, n_hi[a] = 1;
    double fraction = 0.0;
    for (int i = n_lo[0]; i <= n_hi[0]; ++i)
      for (int j = n_lo[1]; j <= n_hi[1]; ++j)
        for (int k = n_lo[2]; k <= n_hi[2]; ++k)
          {
            const Eigen::Vector3d x = x0 + Eigen::Vector3d(i, j, k).cwiseProduct(L);
            double                s0 = 0.0, s1 = 1.0;
            for (int a = 0; a < dim && s0 < s1; ++a)
              {
                const double lo = set.box_lo[a], hi = set.box_hi[a], b = c.branch[a];
                if (b == 0.0)
                  {
                    if (x[a] < lo || x[a] >= hi)
                      s1 = s0;
                    continue;
                  }
                const double ta = (lo - x[a]) / b, tb = (hi - x[a]) / b;
                s0 = std::max(s0, std::min(ta, tb));
                s1 = std::min(s1, std::max(ta, tb));
              }
            fraction += std::max(0.0, s1 - s0);
          }
    return fraction * geo.inverse_measure;
  }

  double CoarseGrainer::branch_weight(const Geometry &geo, const Eigen::Vector3d &point,
                                      const Contact &c) const
  {
    if (set.resolution == Resolution::box)
      return branch_weight_box(geo, c);
    // Nearest image taken about the branch midpoint; d = point - r_i then.
    const Eigen::Vector3d mid = c.position_i + 0.5 * c.branch;
    const Eigen::Vector3d d =
      nearest_image(geo.box, point, mid, image_axes()).displacement + 0.5 * c.branch;
    if (set.resolution == Resolution::profile)
      {
        const int a = set.axis;
        return g.interval_mean_1d(d[a], d[a] - c.branch[a]) * geo.inverse_measure;
      }
    return branch_weight_resolved(in_plane(d, opts.dimension), in_plane(c.branch, opts.dimension));
  }

  void CoarseGrainer::add_particles(const Geometry &geo, const Snapshot &s,
                                    const Eigen::Vector3d          &point,
                                    const std::vector<std::size_t> &candidates,
                                    const std::vector<int> &slot, Fields &f) const
  {
    const int dim = opts.dimension;
    // Kept per particle so the fluctuation pass needs no second kernel sweep;
    // v is the velocity of the image used (Lees-Edwards images move).
    struct Near
    {
      std::size_t     i;
      double          w;
      Eigen::Vector3d v, d;
    };
    std::vector<Near> near;
    for (const std::size_t i : candidates)
      {
        Image        image;
        const double w = particle_weight(geo, point, s.particles[i].position, image);
        if (w > 0.0)
          near.push_back({i, w,
                          in_plane(image_velocity(geo.box, s.particles[i].velocity, image.crossings), dim),
                          image.displacement});
      }
    for (const Near &n : near)
      {
        const Particle &p      = s.particles[n.i];
        const double    volume = dim == 3 ? 4.0 / 3.0 * pi * std::pow(p.radius, 3)
                                          : pi * p.radius * p.radius;
        f.number_density += n.w;
        f.density += n.w * p.mass;
        f.solid_fraction += n.w * volume;
        if (slot[n.i] >= 0)
          f.species_solid_fraction[std::size_t(slot[n.i])] += n.w * volume;
        f.momentum += n.w * p.mass * n.v;
      }
    f.velocity = f.density > 0.0 ? Eigen::Vector3d(f.momentum / f.density)
                                 : Eigen::Vector3d::Zero();
    double energy2 = 0.0; // sum G m |u'|^2
    for (const Near &n : near)
      {
        const double          m  = s.particles[n.i].mass;
        const Eigen::Vector3d du = n.v - f.velocity;
        f.kinetic_stress += n.w * m * du * du.transpose();
        energy2 += n.w * m * du.squaredNorm();
        if (opts.velocity_gradient)
          f.velocity_gradient += m * du * weight_gradient(geo, n.d).transpose();
      }
    if (opts.velocity_gradient && f.density > 0.0)
      f.velocity_gradient *= g.gradient_normalisation() / f.density;
    f.temperature          = f.number_density > 0.0 ? energy2 / (dim * f.number_density) : 0.0;
    f.specific_temperature = f.density > 0.0 ? energy2 / (dim * f.density) : 0.0;
  }

  std::vector<Fields> CoarseGrainer::evaluate(const Snapshot &snapshot) const
  {
    const Geometry geo = geometry(snapshot);
    check_finite(snapshot);
    check_contacts(geo, snapshot);
    // Bins along the resolved axes find what is within reach of a point;
    // the box mode has one point and visits everything once anyway.
    std::vector<int> axes;
    if (set.resolution == Resolution::profile)
      axes.push_back(set.axis);
    else if (set.resolution == Resolution::resolved)
      for (int a = 0; a < opts.dimension; ++a)
        {
          // Lees-Edwards images are shifted along the flow axis, so bins
          // along it would miss them: search that axis whole.
          const LeesEdwards &le = snapshot.box.lees_edwards;
          if (!(le.active && a == le.flow_axis))
            axes.push_back(a);
        }
    std::vector<Eigen::Vector3d> centres, midpoints;
    double                       half_branch = 0.0;
    for (const Particle &p : snapshot.particles)
      centres.push_back(p.position);
    for (const Contact &c : snapshot.contacts)
      {
        midpoints.push_back(c.position_i + 0.5 * c.branch);
        half_branch = std::max(half_branch, 0.5 * c.branch.norm());
      }
    const detail::Bins particle_bins(snapshot.box, axes, g.cutoff(), centres);
    const detail::Bins contact_bins(snapshot.box, axes, g.cutoff() + half_branch, midpoints);

    // Which entry of species_types each particle's solid fraction also goes to.
    std::vector<int> slot(snapshot.particles.size(), -1);
    if (!opts.species_types.empty())
      for (std::size_t i = 0; i < slot.size(); ++i)
        {
          const auto &types = opts.species_types;
          const auto  it    = std::find(types.begin(), types.end(), snapshot.particles[i].type);
          if (it != types.end())
            slot[i] = int(it - types.begin());
        }
    Fields empty;
    empty.species_solid_fraction.assign(opts.species_types.size(), 0.0);
    std::vector<Fields>      out(set.size(), empty);
    std::vector<std::size_t> near_particles, near_contacts;
    for (std::size_t k = 0; k < set.size(); ++k)
      {
        const Eigen::Vector3d &point = set.points[k];
        Fields                &f     = out[k];
        particle_bins.candidates(point, near_particles);
        add_particles(geo, snapshot, point, near_particles, slot, f);
        contact_bins.candidates(point, near_contacts);
        for (const std::size_t i : near_contacts)
          {
            const Contact &c = snapshot.contacts[i];
            const double   w = branch_weight(geo, point, c);
            if (w != 0.0)
              f.contact_stress -= w * in_plane(c.force_on_i, opts.dimension) *
                                  in_plane(c.branch, opts.dimension).transpose();
          }
      }
    return out;
  }
} // namespace granular::cg
