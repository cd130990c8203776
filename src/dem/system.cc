// Set-up, time step and velocity-Verlet integration of a DemSystem.
// Forces: system_forces.cc; energy, stress, contact lists: system_observables.cc.
#include <granular/dem/system.h>
#include <granular/core/errors.h>

#include "hot_path.h"
#include "periodic_box.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace granular::dem
{
  DemSystem::DemSystem(const Domain &domain, std::vector<Material> species,
                       const SpringCoefficients &springs, const ContactModelKeywords &keywords,
                       const DemSystemOptions &settings)
    : box(domain)
    , materials(std::move(species))
    , n_species(int(materials.size()))
    , model(keywords)
    , config(settings)
    , neighbors(settings.skin)
    , pool(std::make_unique<ThreadPool>(settings.threads))
  {
    if (materials.empty())
      throw InputError("DEM: at least one species is needed");
    for (int k = 0; k < 3; ++k)
      if (!(box.hi[k] > box.lo[k]))
        throw InputError("DEM domain: upper bound must exceed lower bound in direction " +
                         std::to_string(k));
    if (settings.dimension != 2 && settings.dimension != 3)
      throw InputError("DEM/Dimension: must be 2 or 3, got " + std::to_string(settings.dimension));
    if (settings.dimension == 2 && (settings.gravity.z() != 0.0 || box.periodic[2] ||
                                    !(box.lo.z() < 0.0 && box.hi.z() > 0.0)))
      throw InputError("DEM/Dimension = 2: the plane is z = 0; it needs gravity_z = 0 and a "
                       "non-periodic z range containing 0");
    if (settings.disks && settings.dimension != 2)
      throw InputError("DEM/Two-dimensional particles = disks: needs Dimension = 2");
    if (settings.disks && !(settings.disk_thickness > 0.0 && std::isfinite(settings.disk_thickness)))
      throw InputError("DEM/Disk thickness: must be > 0 m, got " +
                       std::to_string(settings.disk_thickness));
    if (settings.disks)
      p.inertia_factor = 0.5; // solid disk about its axis
    if (settings.lees_edwards)
      {
        const int s = settings.shear_direction, g = settings.gradient_direction;
        if (s < 0 || s > 2 || g < 0 || g > 2 || s == g)
          throw InputError("DEM/Lees-Edwards: shear and gradient directions must be two different "
                           "directions among x, y, z");
        if (!box.periodic[s] || !box.periodic[g])
          throw InputError("DEM/Lees-Edwards: the domain must be periodic in the shear and the "
                           "gradient direction");
        if (!std::isfinite(settings.shear_rate))
          throw InputError("DEM/Shear rate: must be finite");
        box.shear.active   = true;
        box.shear.flow     = s;
        box.shear.gradient = g;
        box.shear.velocity = settings.shear_rate * (box.hi[g] - box.lo[g]);
        box.shear.offset   = 0.0;
      }
    else
      box.shear = LeesEdwards{};
    if (!(settings.skin > 0.0))
      throw InputError("DEM/Skin: must be > 0 m, got " + std::to_string(settings.skin));
    for (const auto &m : materials)
      if (!(m.restitution > 0.0 && m.restitution <= 1.0) || !(m.friction >= 0.0) ||
          !(m.density > 0.0) || !(m.youngs_modulus > 0.0) ||
          !(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
        throw InputError("DEM species: need 0 < e <= 1, mu >= 0, density > 0, E > 0, "
                         "-1 < nu < 0.5");
    // Mixing and the restitution mappings run once per species pair, not per contact.
    coefficients.resize(materials.size() * materials.size());
    for (int a = 0; a < n_species; ++a)
      for (int b = 0; b < n_species; ++b)
        {
          coefficients[a * n_species + b] = mix(materials[a], materials[b], springs);
          model.prepare(coefficients[a * n_species + b]);
        }
    set_time_step(settings.time_step);
  }

  DemSystem::~DemSystem()                                = default;
  DemSystem::DemSystem(DemSystem &&) noexcept            = default;
  DemSystem &DemSystem::operator=(DemSystem &&) noexcept = default;

  std::size_t DemSystem::add_particle(int species, double radius, const Vector3 &x,
                                      const Vector3 &v, const Vector3 &omega, std::int64_t id)
  {
    if (species < 0 || species >= n_species)
      throw InputError("DEM particle: species " + std::to_string(species) + " outside [0, " +
                       std::to_string(n_species - 1) + "]");
    if (!(radius > 0.0) || !x.allFinite() || !v.allFinite() || !omega.allFinite())
      throw InputError("DEM particle: radius must be > 0 and x, v, omega finite");
    if (config.dimension == 2 && (x.z() != 0.0 || v.z() != 0.0 || omega.x() != 0.0 || omega.y() != 0.0))
      throw InputError("DEM particle: with Dimension = 2 particles need z = 0, v_z = 0 and spin "
                       "about z only");
    const double rho  = materials[species].density;
    const double mass = config.disks ? rho * M_PI * radius * radius * config.disk_thickness
                                     : rho * 4.0 / 3.0 * M_PI * radius * radius * radius;
    Vector3      xw = x, vw = v;
    box.wrap(xw, vw); // Lees–Edwards: a particle given outside the gradient range is remapped
    const std::size_t i = p.add(id < 0 ? std::int64_t(p.size() + 1) : id, species, radius, mass,
                                xw, vw, config.rotation ? omega : Vector3::Zero());
    for (auto &h : wall_history)
      h.push_back(Vector3::Zero());
    r_min        = std::min(r_min, radius);
    forces_valid = false;
    if (config.time_step == 0.0)
      dt_cached = 0.0; // the automatic step depends on the smallest particle
    return i;
  }

  std::size_t DemSystem::add_fixed_particle(int species, double radius, const Vector3 &x,
                                            std::int64_t id)
  {
    const std::size_t i = add_particle(species, radius, x, Vector3::Zero(), Vector3::Zero(), id);
    p.fixed[i]          = 1;
    return i;
  }

  void DemSystem::resize_particle(std::size_t i, int species, double radius)
  {
    if (i >= p.size() || !p.moving(i))
      throw InputError("DEM resize_particle: particle " + std::to_string(i) + " is not a moving particle");
    if (species < 0 || species >= n_species)
      throw InputError("DEM resize_particle: species " + std::to_string(species) + " outside [0, " +
                       std::to_string(n_species - 1) + "]");
    if (!(radius > 0.0) || !std::isfinite(radius))
      throw InputError("DEM resize_particle: radius must be finite and > 0");
    const double rho = materials[species].density;
    p.species[i]     = species;
    p.radius[i]      = radius;
    p.mass[i]        = config.disks ? rho * M_PI * radius * radius * config.disk_thickness
                                    : rho * 4.0 / 3.0 * M_PI * radius * radius * radius;
    r_min = infinite;
    for (const double r : p.radius)
      r_min = std::min(r_min, r);
    // The list was built for the old radius: a larger sphere may touch a
    // particle that is not listed, so rebuild now (histories are kept).
    neighbors.build(p, box);
    forces_valid = false;
    if (config.time_step == 0.0)
      dt_cached = 0.0;
  }

  std::size_t DemSystem::add_wall(const PlaneWall &wall)
  {
    if (wall.species < 0 || wall.species >= n_species)
      throw InputError("DEM wall: species " + std::to_string(wall.species) + " outside [0, " +
                       std::to_string(n_species - 1) + "]");
    PlaneWall w = wall;
    w.normal.normalize();
    wall_list.push_back(w);
    wall_history.emplace_back(p.size(), Vector3::Zero());
    forces_valid = false;
    if (config.time_step == 0.0)
      dt_cached = 0.0;
    return wall_list.size() - 1;
  }

  void DemSystem::set_wall_motion(const WallMotion &motion)
  {
    WallMotion m = motion;
    if (m.moving())
      {
        if (!(m.amplitude >= 0.0 && std::isfinite(m.amplitude)) ||
            !(m.frequency >= 0.0 && std::isfinite(m.frequency)))
          throw InputError("DEM wall motion: amplitude and frequency must be finite and >= 0");
        if (!(m.direction.norm() > 0.0) || !m.direction.allFinite())
          throw InputError("DEM wall motion: the direction must be a finite non-zero vector");
        if (config.dimension == 2 && m.direction.z() != 0.0)
          throw InputError("DEM wall motion: with Dimension = 2 the direction must lie in the "
                           "x-y plane");
        m.direction.normalize();
      }
    container    = m;
    forces_valid = false;
  }

  std::size_t DemSystem::add_glued_group(const std::vector<std::size_t> &members)
  {
    std::vector<char> taken(p.size(), 0);
    for (const auto &g : groups)
      for (const auto i : g.members)
        taken[i] = 1;
    for (const auto i : members)
      {
        if (i >= p.size() || !p.fixed[i])
          throw InputError("DEM glued group: member " + std::to_string(i) +
                           " is not a glued particle (add_fixed_particle)");
        if (taken[i])
          throw InputError("DEM glued group: particle " + std::to_string(i) +
                           " is already in a group");
        taken[i] = 1;
      }
    groups.push_back({members, Vector3::Zero()});
    return groups.size() - 1;
  }

  void DemSystem::set_group_velocity(std::size_t group, const Vector3 &velocity)
  {
    if (!velocity.allFinite())
      throw NumericalFailure("DEM glued group " + std::to_string(group) + ": non-finite velocity");
    GluedGroup &g = groups.at(group);
    g.velocity    = velocity;
    if (config.dimension == 2)
      g.velocity.z() = 0.0;
    for (const auto i : g.members)
      p.v[i] = g.velocity;
  }

  Vector3 DemSystem::group_force(std::size_t group) const
  {
    Vector3 f = Vector3::Zero();
    for (const auto i : groups.at(group).members)
      f += p.force[i];
    return f;
  }

  void DemSystem::set_shear_rate(double shear_rate)
  {
    if (!box.shear.active)
      throw InputError("DEM: set_shear_rate needs Lees-Edwards boundaries (DEM/Lees-Edwards = true)");
    if (!std::isfinite(shear_rate))
      throw InputError("DEM/Shear rate: must be finite");
    const int g        = box.shear.gradient;
    box.shear.velocity = shear_rate * (box.hi[g] - box.lo[g]);
    config.shear_rate  = shear_rate;
  }

  void DemSystem::set_time_step(double dt)
  {
    if (!(dt >= 0.0) || !std::isfinite(dt))
      throw InputError("DEM/Time step: must be >= 0 s (0 = automatic), got " + std::to_string(dt));
    config.time_step = dt;
    dt_cached        = dt;
  }

  double DemSystem::shortest_contact_time() const
  {
    // The smallest particle of each species has the shortest contacts
    // (Hooke: t ∝ sqrt(m*); Hertz: t ∝ (m*²/R*)^1/5 ∝ r). Glued particles
    // and walls are partners of infinite mass.
    const std::size_t        none = p.size();
    std::vector<std::size_t> mobile(n_species, none), glued(n_species, none);
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        std::size_t &slot = p.fixed[i] ? glued[p.species[i]] : mobile[p.species[i]];
        if (slot == none || p.radius[i] < p.radius[slot])
          slot = i;
      }
    const double v     = config.characteristic_velocity;
    double       t_min = infinite;
    auto consider = [&](std::size_t i, std::size_t j, int species_j, double r_j) {
      const double m_j   = j == none ? infinite : p.contact_mass(j);
      const double m_eff = 1.0 / (1.0 / p.mass[i] + 1.0 / m_j);
      const double r_eff = 1.0 / (1.0 / p.radius[i] + 1.0 / r_j);
      t_min = std::min(t_min, model.normal().contact_time(m_eff, r_eff,
                                                          pair(p.species[i], species_j), v));
    };
    for (int a = 0; a < n_species; ++a)
      if (mobile[a] != none)
        {
          for (int b = 0; b < n_species; ++b)
            for (const std::size_t j : {mobile[b], glued[b]})
              if (j != none)
                consider(mobile[a], j, b, p.radius[j]);
          for (const auto &w : wall_list)
            consider(mobile[a], none, w.species, infinite);
        }
    return t_min;
  }

  double DemSystem::time_step()
  {
    if (dt_cached == 0.0)
      {
        const double tc = shortest_contact_time();
        if (!std::isfinite(tc))
          throw InputError("DEM: automatic time step needs at least one particle");
        dt_cached = config.time_step_fraction * tc;
      }
    return dt_cached;
  }

  bool DemSystem::report_too_fast(std::size_t i, std::vector<std::string> &offenders) const
  {
    offenders.push_back(describe(i) + " has speed " + std::to_string(p.v[i].norm()) + " m/s");
    return false;
  }

  void DemSystem::throw_if_too_fast(const std::vector<std::vector<std::string>> &offenders,
                                    double limit) const
  {
    std::ostringstream m;
    m << "DEM: particle too fast at step " << steps << " (t = " << t << " s): limit " << limit
      << " m/s (0.2 r_min/dt unless `Maximum speed` is set):";
    std::size_t n = 0;
    for (const auto &list : offenders)
      for (const auto &o : list)
        if (n++ < 5)
          m << "\n  " << o;
    if (n > 0)
      throw NumericalFailure(m.str());
  }

  // Kick, speed check, drift, lost-particle scan and the neighbour list's
  // displacement check are one pass over the particles: each particle's
  // part needs only its own state, so the results are those of separate
  // passes, with one synchronisation of the threads instead of three.
  struct DemSystem::KickDriftPass
  {
    DemSystem   &s;
    const double half_dt, dt, limit, limit2;
    const bool   built;

    /// Particles [b, e): whether one left the box (`outside`) or moved
    /// beyond the list's displacement limit (`moved`). The box's tests
    /// (Domain::needs_wrap, inside and, without Lees–Edwards, the minimum
    /// image of the displacement: PeriodicBox) are written out on plain
    /// numbers in locals, which the compiler keeps in registers: 5 % of a
    /// step at 8·10³ spheres (docs/bench/liggghts.md).
    GRANULAR_DEM_HOT void run(std::size_t b, std::size_t e, std::vector<std::string> &offenders,
                              char &outside, char &moved) const
    {
      ParticleSet  &p   = s.p;
      const Domain &box = s.box;
      double        lo[3], hi[3];
      bool          periodic[3];
      for (int k = 0; k < 3; ++k)
        {
          lo[k]       = box.lo[k];
          hi[k]       = box.hi[k];
          periodic[k] = box.periodic[k];
        }
      const PeriodicBox image   = PeriodicBox::of(box);
      const bool        sheared = box.shear.active;
      const Vector3 *x_build = s.neighbors.positions_at_build().data();
      for (std::size_t i = b; i < e; ++i)
        {
          if (!s.kick_one(i, half_dt, limit, offenders))
            continue; // not moved: the step ends with the failure
          if (!p.active[i]) // glued particles move with their (group) velocity, 0 unless set
            continue;
          double *x = p.x[i].data();
          for (int k = 0; k < 3; ++k) // x += dt v, on plain numbers (see kick_one())
            x[k] += dt * p.v[i][k];
          bool wrap = false, out = false;
          for (int k = 0; k < 3; ++k)
            {
              wrap |= periodic[k] && !(x[k] >= lo[k] && x[k] < hi[k]);
              out |= !periodic[k] && (x[k] < lo[k] || x[k] > hi[k]);
            }
          if (!wrap) // wrap() would change nothing
            ;
          else if (p.fixed[i])
            box.wrap(p.x[i]); // a prescribed velocity is not remapped
          else
            box.wrap(p.x[i], p.v[i]); // moves periodic coordinates only: `out` stands
          if (out)
            outside = 1;
          if (!built)
            continue;
          // NeighborList::moved_beyond(), the same arithmetic ((d₀² + d₁²) + d₂²,
          // as Eigen's squaredNorm sums); through the Domain with Lees–Edwards.
          double d[3];
          image.separation(x, x_build[i].data(), d);
          const bool far = sheared ? s.neighbors.moved_beyond(p, box, i, limit2)
                                   : (d[0] * d[0] + d[1] * d[1]) + d[2] * d[2] > limit2;
          if (far)
            moved = 1;
        }
    }
  };

  void DemSystem::kick_drift(double half_dt, double dt)
  {
    const double limit = speed_limit(dt);
    if (box.shear.active) // the images move first: Δ(t + dt) for the wrap and the forces
      {
        const double Ls = box.hi[box.shear.flow] - box.lo[box.shear.flow];
        box.shear.offset += box.shear.velocity * dt;
        if (box.shear.offset >= Ls)
          box.shear.offset -= Ls;
        else if (box.shear.offset < 0.0)
          box.shear.offset += Ls;
      }
    const bool   built  = neighbors.built_for(p.size());
    const double limit2 = neighbors.displacement_limit2(box);
    const KickDriftPass pass{*this, half_dt, dt, limit, limit2, built};
    const unsigned T = pool->size();
    std::vector<std::vector<std::string>> offenders(T);
    std::vector<char> outside(T, 0), moved(T, 0);
    // Each thread takes the particles it owns in the force pass (the
    // schedule of the last evaluation), so that their state stays in its
    // core's cache; an equal split if there is no schedule for T threads.
    const bool by_owner = schedule.threads == T && schedule.first.size() == T + 1 &&
                          schedule.first[T] == p.size();
    pool->parallel_for(by_owner ? T : p.size(), [&](std::size_t b, std::size_t e, unsigned thread) {
      if (by_owner)
        b = schedule.first[b], e = schedule.first[e];
      pass.run(b, e, offenders[thread], outside[thread], moved[thread]);
    });
    throw_if_too_fast(offenders, limit);
    list_checked = true;
    list_stale   = !built || limit2 < 0.0 || std::find(moved.begin(), moved.end(), 1) != moved.end();
    if (std::find(outside.begin(), outside.end(), 1) != outside.end())
      freeze_lost(); // rebuilds the list
  }

  void DemSystem::freeze_lost()
  {
    for (std::size_t i = 0; i < p.size(); ++i) // rare: serial, in id order of indices
      if (p.active[i] && !box.inside(p.x[i]))
        {
          p.active[i] = 0;
          p.v[i].setZero();
          p.omega[i].setZero();
          lost.push_back(p.id[i]);
        }
    neighbors.build(p, box); // drop the lost particles' pairs at once
    list_stale = false;
  }

  std::string DemSystem::describe(std::size_t i) const
  {
    std::ostringstream s;
    s << "particle id " << p.id[i] << " (r = " << p.radius[i] << " m, x = (" << p.x[i].x() << ", "
      << p.x[i].y() << ", " << p.x[i].z() << ") m)";
    return s.str();
  }

  void DemSystem::prepare()
  {
    if (!forces_valid)
      compute_forces(0.0);
  }

  void DemSystem::step()
  {
    const double dt = time_step();
    prepare();
    // The speed check before moving: an exploding contact must not carry
    // particles out of the box (where they would count as lost) or far past
    // each other.
    kick_drift(0.5 * dt, dt);
    t += dt;
    ++steps;
    compute_forces(dt, 0.5 * dt); // with the closing half kick
  }

  DemSystemOptions::Prefetch prefetch_from_name(const std::string &name)
  {
    if (name == "auto")
      return DemSystemOptions::Prefetch::automatic;
    if (name == "on")
      return DemSystemOptions::Prefetch::on;
    if (name == "off")
      return DemSystemOptions::Prefetch::off;
    throw InputError("DEM prefetch \"" + name + "\": must be auto, on or off");
  }

  void DemSystem::run(std::size_t n_steps)
  {
    // Only the last step's pair forces can be seen (contacts(), checkpoints):
    // the steps before leave the own pairs' slots unwritten, which saves two
    // vector stores per contact (about 10 % of a step at 5e5 spheres:
    // docs/bench/liggghts.md).
    struct KeepForcesAgain
    {
      bool &keep;
      ~KeepForcesAgain() { keep = true; } // also if a step throws
    } again{keep_pair_forces};
    for (std::size_t s = 0; s < n_steps; ++s)
      {
        keep_pair_forces = s + 1 == n_steps;
        step();
      }
  }

  void DemSystem::set_pair_friction(int a, int b, double mu)
  {
    if (a < 0 || a >= n_species || b < 0 || b >= n_species)
      throw InputError("DEM pair friction: species outside [0, " + std::to_string(n_species - 1) + "]");
    if (!(mu >= 0.0) || !std::isfinite(mu))
      throw InputError("DEM pair friction: mu must be finite and >= 0, got " + std::to_string(mu));
    coefficients[a * n_species + b].friction = mu;
    coefficients[b * n_species + a].friction = mu;
  }
} // namespace granular::dem
