// Energy, stress and contact lists of a DemSystem, from the last force evaluation.
#include <granular/dem/system.h>

namespace granular::dem
{
  Energy DemSystem::energy() const
  {
    Energy e;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.moving(i))
        {
          e.kinetic += 0.5 * p.mass[i] * p.v[i].squaredNorm();
          e.rotational += 0.5 * p.inertia(i) * p.omega[i].squaredNorm();
          e.gravitational -= p.mass[i] * config.gravity.dot(p.x[i]);
        }
    // Spring energies from the geometry (only δ and R* matter), not stored per step.
    ContactGeometry g;
    for (std::size_t k = 0; k < pair_results.size(); ++k)
      if (pair_results[k].touching)
        {
          const auto i = neighbors.pairs[k].i, j = neighbors.pairs[k].j;
          g.overlap = p.radius[i] + p.radius[j] - box.minimum_image(p.x[i] - p.x[j]).norm();
          g.r_eff   = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
          e.elastic += model.elastic_energy(g, pair(p.species[i], p.species[j]));
        }
    const ContainerState c = container_state();
    for (const auto &wall : wall_list)
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.moving(i) && (g.overlap = p.radius[i] - wall_distance(wall, c, p.x[i])) > 0.0)
          {
            g.r_eff = p.radius[i];
            e.elastic += model.elastic_energy(g, pair(p.species[i], wall.species));
          }
    return e;
  }

  std::vector<ContactRecord> DemSystem::contacts() const
  {
    std::vector<ContactRecord> out;
    for (std::size_t k = 0; k < pair_results.size(); ++k)
      if (pair_results[k].touching)
        {
          const auto   i = neighbors.pairs[k].i, j = neighbors.pairs[k].j;
          const Vector3 d = box.minimum_image(p.x[i] - p.x[j]);
          const double overlap = p.radius[i] + p.radius[j] - d.norm();
          // Middle of the overlap lens, measured from i towards j.
          Vector3 c = p.x[i] - (p.radius[i] - 0.5 * overlap) * d.normalized();
          box.wrap(c);
          out.push_back({p.id[i], p.id[j], pair_results[k].force, c, d});
        }
    const ContainerState container_then = container_state();
    for (std::size_t w = 0; w < wall_list.size(); ++w)
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          const double overlap = p.radius[i] - wall_distance(wall_list[w], container_then, p.x[i]);
          if (!p.moving(i) || overlap <= 0.0)
            continue;
          // The wall force is not stored per wall: recompute it from the history
          // without advancing it (dt = 0 leaves ξ unchanged).
          Vector3               h = wall_history[w][i];
          const ContactGeometry g = make_geometry(
            wall_list[w].normal, overlap, {p.radius[i], p.mass[i], p.v[i], p.omega[i]},
            {infinite, infinite, wall_velocity(wall_list[w], container_then), Vector3::Zero()});
          const ContactForce cf = model.compute(g, pair(p.species[i], wall_list[w].species), h, 0.0);
          const Vector3 b = (p.radius[i] - 0.5 * overlap) * wall_list[w].normal;
          out.push_back({p.id[i], -std::int64_t(w + 1), cf.force, p.x[i] - b, b});
        }
    return out;
  }

  Eigen::Matrix3d DemSystem::stress() const
  {
    Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
    for (const auto &c : contacts())
      s += c.force * c.branch.transpose();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.moving(i)) // glued particles carry no kinetic stress, even when moved
        {
          // Lees–Edwards: velocity fluctuation about the imposed mean flow
          // (as LAMMPS compute temp/deform); without shear this is v itself.
          const Vector3 c = p.v[i] - box.streaming_velocity(p.x[i]);
          s += p.mass[i] * c * c.transpose();
        }
    return s / box.volume();
  }
} // namespace granular::dem
