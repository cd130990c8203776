// Force evaluation of a DemSystem: per-pair contact forces in parallel into
// per-pair slots, then per-particle sums (body forces, pair slots in
// ascending order, walls) in parallel. No slot is written by two threads and
// every sum runs in the same order for any thread count.
#include <granular/dem/system.h>
#include <granular/core/errors.h>

#include <sstream>

namespace granular::dem
{
  void DemSystem::compute_forces(double dt_springs)
  {
    spring_dt     = dt_springs;
    // Once per evaluation, not per particle and wall. The walls' offset is that
    // of the positions (t); their velocity that of the half-step velocities
    // the dashpot sees (t - dt/2, t when re-evaluating an unchanged state), as
    // in a pair, so a particle riding the container sees no spurious
    // relative velocity A ω² dt/2.
    container_now = {container.offset(t), container.velocity(t - 0.5 * dt_springs)};
    if (neighbors.needs_rebuild(p, box, pool.get()))
      neighbors.build(p, box);
    const std::size_t n_pairs = neighbors.pairs.size();
    pair_results.resize(n_pairs);

    std::vector<std::vector<std::string>> failures(pool->size());
    pool->parallel_for(n_pairs, [&](std::size_t b, std::size_t e, unsigned thread) {
      for (std::size_t k = b; k < e; ++k)
        compute_pair(k, failures[thread]);
    });
    throw_if_failed(failures, "overlap explosion");
    pool->parallel_for(p.size(), [&](std::size_t b, std::size_t e, unsigned thread) {
      for (std::size_t i = b; i < e; ++i)
        sum_particle(i, failures[thread]);
    });
    throw_if_failed(failures, "contact failure");
    forces_valid = true;
  }

  void DemSystem::compute_pair(std::size_t k, std::vector<std::string> &failures)
  {
    NeighborPair &np = neighbors.pairs[k];
    const auto    i = np.i, j = np.j;
    PairResult   &out = pair_results[k];
    int           image = 0; // Lees–Edwards image of j: its velocity is v_j + image U e_s
    const Vector3 d   = box.minimum_image(p.x[i] - p.x[j], image);
    const double  sum = p.radius[i] + p.radius[j];
    const double  d2  = d.squaredNorm();
    out.touching      = d2 < sum * sum && d2 > 0.0;
    if (!out.touching)
      {
        // Contact over (or coincident centres, caught below): history starts afresh next time.
        np.history.setZero();
        if (d2 > 0.0)
          return;
      }
    const double dist    = std::sqrt(d2);
    const double overlap = sum - dist;
    const double r_small = std::min(p.radius[i], p.radius[j]);
    if (!(overlap <= config.max_overlap_fraction * r_small))
      {
        std::ostringstream m;
        m << describe(i) << " and " << describe(j) << " overlap by " << overlap << " m = "
          << overlap / r_small << " of the smaller radius (limit " << config.max_overlap_fraction
          << ")";
        failures.push_back(m.str());
        return;
      }
    const Vector3 n   = d / dist;
    Vector3       v_j = p.v[j];
    if (image != 0)
      v_j[box.shear.flow] += image * box.shear.velocity;
    const ContactGeometry g =
      make_geometry(n, overlap, {p.radius[i], p.contact_mass(i), p.v[i], p.omega[i]},
                    {p.radius[j], p.contact_mass(j), v_j, p.omega[j]});
    const ContactForce cf =
      model.compute(g, pair(p.species[i], p.species[j]), np.history, spring_dt);
    out.force     = cf.force;
    out.n_cross_f = n.cross(cf.force);
  }

  void DemSystem::wall_contact(std::size_t w, std::size_t i, Vector3 &f, Vector3 &tq,
                               std::vector<std::string> &failures)
  {
    const PlaneWall &wall    = wall_list[w];
    Vector3         &history = wall_history[w][i];
    const double     overlap = p.radius[i] - wall_distance(wall, container_now, p.x[i]);
    if (overlap <= 0.0)
      {
        history.setZero();
        return;
      }
    if (!(overlap <= config.max_overlap_fraction * p.radius[i]))
      {
        std::ostringstream m;
        m << describe(i) << " overlaps wall " << w << " by " << overlap << " m = "
          << overlap / p.radius[i] << " of its radius (limit " << config.max_overlap_fraction << ")";
        failures.push_back(m.str());
        return;
      }
    const ContactGeometry g =
      make_geometry(wall.normal, overlap, {p.radius[i], p.mass[i], p.v[i], p.omega[i]},
                    {infinite, infinite, wall_velocity(wall, container_now), Vector3::Zero()});
    const ContactForce cf = model.compute(g, pair(p.species[i], wall.species), history, spring_dt);
    f += cf.force;
    tq -= p.radius[i] * wall.normal.cross(cf.force);
  }

  void DemSystem::sum_particle(std::size_t i, std::vector<std::string> &failures)
  {
    if (!p.active[i]) // lost: no force needed
      {
        p.force[i].setZero();
        p.torque[i].setZero();
        return;
      }
    if (p.fixed[i]) // glued: only the contact force, for group_force(); never integrated
      {
        Vector3 f = Vector3::Zero();
        for (std::uint32_t s = neighbors.offsets[i]; s < neighbors.offsets[i + 1]; ++s)
          {
            const std::uint32_t code = neighbors.incidence[s];
            const PairResult   &r    = pair_results[code >> 1];
            if (r.touching)
              f += (code & 1u) ? Vector3(-r.force) : r.force;
          }
        p.force[i] = f;
        p.torque[i].setZero();
        return;
      }
    Vector3 f = p.mass[i] * config.gravity;
    if (external)
      f += external(p, i, t);
    Vector3 tq = Vector3::Zero();
    Vector3 n_cross_f = Vector3::Zero();
    for (std::uint32_t s = neighbors.offsets[i]; s < neighbors.offsets[i + 1]; ++s)
      {
        const std::uint32_t code = neighbors.incidence[s];
        const PairResult   &r    = pair_results[code >> 1];
        if (!r.touching)
          continue;
        if (code & 1u) // i is the pair's j: reaction force
          f -= r.force;
        else
          f += r.force;
        n_cross_f += r.n_cross_f; // torque -r_i n × F on both sides of the pair
      }
    tq -= p.radius[i] * n_cross_f;
    for (std::size_t w = 0; w < wall_list.size(); ++w)
      wall_contact(w, i, f, tq, failures);
    if (!f.allFinite() || !tq.allFinite())
      {
        std::ostringstream m;
        m << describe(i) << " has a non-finite force (" << f.transpose() << ") N or torque ("
          << tq.transpose() << ") N m";
        failures.push_back(m.str());
      }
    if (config.dimension == 2)
      {
        f.z() = 0.0;
        tq.x() = tq.y() = 0.0;
      }
    p.force[i]  = f;
    p.torque[i] = tq;
  }

  void DemSystem::throw_if_failed(const std::vector<std::vector<std::string>> &per_thread,
                                  const char *what) const
  {
    std::size_t n = 0;
    for (const auto &v : per_thread)
      n += v.size();
    if (n == 0)
      return;
    std::ostringstream m;
    m << "DEM " << what << " at step " << steps << " (t = " << t << " s, dt = " << dt_cached
      << " s), " << n << " problem(s):";
    std::size_t shown = 0;
    for (const auto &v : per_thread)
      for (const auto &s : v)
        if (shown++ < 5)
          m << "\n  " << s;
    if (n > 5)
      m << "\n  ... and " << n - 5 << " more";
    throw NumericalFailure(m.str());
  }
} // namespace granular::dem
