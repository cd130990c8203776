#ifndef granular_dem_particles_h
#define granular_dem_particles_h

/**
 * @file
 * Particle state as a structure of arrays (cache-friendly loops, one array
 * per output field). I = inertia_factor m r²: 2/5 for spheres, 1/2 for
 * disks (Dimension = 2 with disks). Indices are stable for the life
 * of a system (no reordering), which the contact history relies on.
 */

#include <granular/core/fnv1a.h>
#include <granular/dem/contact_geometry.h>

#include <cstdint>
#include <vector>

namespace granular::dem
{
  struct ParticleSet
  {
    std::vector<std::int64_t> id;      ///< user id (LIGGGHTS atom id)
    std::vector<int>          species; ///< index into the system's species list
    std::vector<double>       radius;  ///< [m]
    std::vector<double>       mass;    ///< [kg]
    std::vector<Vector3>      x;       ///< [m] position (wrapped into periodic box)
    std::vector<Vector3>      v;       ///< [m/s]
    std::vector<Vector3>      omega;   ///< [rad/s]
    std::vector<Vector3>      force;   ///< [N] total force of the last evaluation
    std::vector<Vector3>      torque;  ///< [N m]
    /// 0 once a particle has left a non-periodic box: it is frozen and ignored.
    std::vector<char> active;
    /// 1 for glued particles (rough base): never move, infinite mass in contacts.
    std::vector<char> fixed;

    /// I / (m r²): 0.4 for solid spheres, 0.5 for solid disks.
    double inertia_factor = 0.4;

    std::size_t size() const { return x.size(); }

    std::size_t add(std::int64_t id_, int species_, double radius_, double mass_,
                    const Vector3 &x_, const Vector3 &v_ = Vector3::Zero(),
                    const Vector3 &omega_ = Vector3::Zero())
    {
      id.push_back(id_);
      species.push_back(species_);
      radius.push_back(radius_);
      mass.push_back(mass_);
      x.push_back(x_);
      v.push_back(v_);
      omega.push_back(omega_);
      force.push_back(Vector3::Zero());
      torque.push_back(Vector3::Zero());
      active.push_back(1);
      fixed.push_back(0);
      return x.size() - 1;
    }

    /// Always inlined: the kick of the DEM's hot loops calls it per particle.
    [[gnu::always_inline]] double inertia(std::size_t i) const
    {
      return inertia_factor * mass[i] * radius[i] * radius[i];
    }
    /// The mass a contact sees: infinite for a fixed particle (like a wall).
    double contact_mass(std::size_t i) const { return fixed[i] ? infinite : mass[i]; }
    bool   moving(std::size_t i) const { return active[i] && !fixed[i]; }
  };

  /// FNV-1a over the bits of every particle's x, v, ω, force and torque (in
  /// that order, particle by particle): two builds, vector widths or thread
  /// counts that give the same hash computed the same bits, which a printed
  /// energy's digits cannot say (the DEM benchmark and tests print it).
  inline std::uint64_t state_hash(const ParticleSet &p)
  {
    std::uint64_t h = fnv1a_offset;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (const auto *field : {&p.x, &p.v, &p.omega, &p.force, &p.torque})
        h = fnv1a((*field)[i].data(), 3 * sizeof(double), h);
    return h;
  }
} // namespace granular::dem

#endif
