#ifndef granular_dem_system_h
#define granular_dem_system_h

/**
 * @file
 * A DEM system: particles, species, plane walls, one contact law, gravity,
 * an optional per-particle external force, velocity-Verlet integration on
 * 1..n threads. Results do not depend on the thread count: every particle
 * sums its pair forces in ascending pair order, whichever thread computed
 * them (system_forces.cc).
 *
 * Failures end a step with granular::NumericalFailure naming the particles:
 * overlap above `max_overlap_fraction` of the smaller radius, a non-finite
 * force or torque, a speed above the limit. Positions stay finite.
 */

#include <granular/dem/checkpoint.h>
#include <granular/dem/contact_model.h>
#include <granular/dem/domain.h>
#include <granular/dem/material.h>
#include <granular/dem/neighbor_list.h>
#include <granular/dem/particles.h>
#include <granular/dem/thread_pool.h>
#include <granular/dem/wall.h>
#include <granular/dem/wall_motion.h>

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace granular::dem
{
  struct DemSystemOptions
  {
    double   time_step = 0.0;               ///< [s]; 0 = automatic
    double   time_step_fraction = 0.02;     ///< dt = fraction · shortest contact time
    double   characteristic_velocity = 1.0; ///< [m/s] impact speed for the Hertz contact time
    double   skin = 1e-3;                   ///< [m] Verlet skin
    unsigned threads = 1;
    bool     rotation = true;               ///< false: angular velocities stay zero
    /// 2: particles confined to the x-y plane (LIGGGHTS/LAMMPS enforce2d): no force
    /// along z, spin only about z; the contact law is the same code.
    int      dimension = 3;
    /// With dimension 2: true = disks of thickness `disk_thickness` (m = ρ π r² t,
    /// I = m r²/2, LAMMPS `set density/disc` + `fix nve/sphere disc`); false =
    /// spheres (m = 4/3 ρ π r³, I = 2/5 m r², LIGGGHTS enforce2d, the default).
    bool     disks = false;
    double   disk_thickness = 5e-3;         ///< [m] t of every disk (the cell's thickness)
    Vector3  gravity = Vector3(0.0, 0.0, -9.81); ///< [m/s^2]
    /// Lees–Edwards periodic shear (domain.h: LAMMPS fix deform remap v
    /// convention). Both directions must be periodic.
    bool     lees_edwards = false;
    double   shear_rate = 0.0;              ///< [1/s] γ̇ = du_s/dx_g; U = γ̇ L_g
    int      shear_direction = 0;           ///< s (0 = x)
    int      gradient_direction = 2;        ///< g (2 = z)
    double   max_overlap_fraction = 0.25;   ///< of the smaller radius
    double   max_speed = 0.0;               ///< [m/s]; 0 = 0.2 r_min / dt (one step moves < r_min/5)
    /// Whether the force pass prefetches the particles of the pairs ahead
    /// of the one it computes. It pays once the particles and their pairs
    /// outgrow the last-level cache, and costs a few per cent while they
    /// fit; `automatic` turns it on above prefetch_threshold_bytes (an
    /// estimate of what one step streams). Results are the same bits either way.
    enum class Prefetch
    {
      automatic,
      on,
      off
    };
    Prefetch prefetch = Prefetch::automatic;
  };

  /// DemSystemOptions::Prefetch of its parameter name: auto, on or off (else InputError).
  DemSystemOptions::Prefetch prefetch_from_name(const std::string &name);

  /// Force [N] on particle i at time t (e.g. gas drag). Called concurrently
  /// from several threads: it must not modify shared state, nor read the
  /// particles' force or torque (they are being summed while it runs).
  using ExternalForce = std::function<Vector3(const ParticleSet &, std::size_t i, double t)>;

  struct Energy
  {
    double kinetic = 0, rotational = 0, elastic = 0, gravitational = 0; ///< [J]
    double total() const { return kinetic + rotational + elastic + gravitational; }
  };

  /// One active contact as a LIGGGHTS local dump lists it. Walls: id2 = -(wall index + 1).
  struct ContactRecord
  {
    std::int64_t id1, id2;
    Vector3      force; ///< [N] on particle id1
    Vector3      point; ///< [m] contact point (middle of the overlap)
    Vector3      branch; ///< [m] x_1 - x_2 (minimum image); for walls x_1 - contact point
  };

  class DemSystem
  {
  public:
    DemSystem(const Domain &domain, std::vector<Material> species,
              const SpringCoefficients &springs, const ContactModelKeywords &model,
              const DemSystemOptions &settings = {});
    ~DemSystem();
    DemSystem(DemSystem &&) noexcept;
    DemSystem &operator=(DemSystem &&) noexcept;

    /// Adds a sphere; its mass comes from the species density. id < 0: index + 1.
    std::size_t add_particle(int species, double radius, const Vector3 &x,
                             const Vector3 &v = Vector3::Zero(),
                             const Vector3 &omega = Vector3::Zero(), std::int64_t id = -1);
    /// A glued particle (rough base, thesis Fig. 2.2): never moves, acts as infinite mass.
    std::size_t add_fixed_particle(int species, double radius, const Vector3 &x, std::int64_t id = -1);
    std::size_t add_wall(const PlaneWall &wall);
    /// Gives moving particle i a new radius and species (an intruder grown
    /// or shrunk in place): the mass from the species' density, the
    /// neighbour list rebuilt at once (a larger sphere may reach particles
    /// it did not list), forces re-evaluated before the next step, springs
    /// kept, the automatic time step recomputed at the next time_step().
    /// InputError for a particle that does not move, a species out of
    /// range or a radius that is not finite and > 0.
    void        resize_particle(std::size_t i, int species, double radius);
    /// Moves the whole container: from now on every wall (those added later
    /// too) is displaced by motion.offset(t) and moves with motion.velocity(t)
    /// on top of its own motion; the contacts see that velocity (at the time
    /// of the half-step velocities, t − dt/2, like the partner of a pair). The motion is
    /// a function of the time t of the system, not of when it was set, so a
    /// vibration that starts during a run should start at a zero of its
    /// offset (or the walls jump). InputError for a negative or non-finite
    /// amplitude or frequency, a zero direction, or a direction out of the
    /// plane with Dimension = 2. The direction is normalised.
    void        set_wall_motion(const WallMotion &motion);
    const WallMotion &wall_motion() const { return container; }

    /// A rigid group of glued particles (e.g. the moving rough wall of a shear
    /// cell). All members move together with the group velocity, which their
    /// contacts see; they still have infinite contact mass. Returns the group
    /// index. InputError for a member that is not a glued particle or is
    /// already in a group.
    std::size_t add_glued_group(const std::vector<std::size_t> &members);
    /// Prescribes the velocity [m/s] of a group from the next drift on (a
    /// prescribed motion: forces are not re-evaluated, springs keep their history).
    void        set_group_velocity(std::size_t group, const Vector3 &velocity);
    Vector3     group_velocity(std::size_t group) const { return groups.at(group).velocity; }
    /// Total contact force [N] that the mobile particles exerted on the group
    /// in the last force evaluation (summed in member order: thread independent).
    Vector3     group_force(std::size_t group) const;
    void        set_external_force(ExternalForce f) { external = std::move(f); forces_valid = false; }
    /// The hook again after load_checkpoint(), without invalidating the
    /// loaded forces: they were computed with this same hook, and a
    /// re-evaluation would change the restarted run's bits.
    void        restore_external_force(ExternalForce f) { external = std::move(f); }
    const ExternalForce &external_force() const { return external; }
    /// Changes the Lees–Edwards shear rate [1/s] from the next step on (the
    /// offset Δ keeps its value; InputError without Lees–Edwards).
    void        set_shear_rate(double shear_rate);
    void        set_time_step(double dt);

    /// The time step: as set, or fraction · shortest contact time of any species pair or wall.
    double time_step();
    /// The shortest contact time [s] over species pairs and walls (smallest particle of each species).
    double shortest_contact_time() const;

    void step();
    void run(std::size_t n_steps);
    /// Evaluates the forces of the present state if they are not valid
    /// (building the neighbour list, springs not advanced): what the next
    /// step() would do first, so that a timed loop of steps can leave it out.
    void prepare();

    double                       time() const { return t; }
    std::uint64_t                step_count() const { return steps; }
    const ParticleSet           &particles() const { return p; }
    /// Write access (e.g. to set velocities): forces are re-evaluated before the
    /// next step, without advancing the tangential springs.
    ParticleSet                 &edit_particles() { forces_valid = false; return p; }
    const Domain                &domain() const { return box; }
    const std::vector<PlaneWall> &walls() const { return wall_list; }
    const ContactModel          &contact_model() const { return model; }
    const PairCoefficients      &pair(int a, int b) const { return coefficients[a * n_species + b]; }
    /// Overrides the Coulomb friction of the species pairs (a, b) and (b, a),
    /// which is otherwise the mean of the two materials' (material.h): e.g.
    /// frictionless walls against a frictional bed. μ ≥ 0 and finite.
    void                         set_pair_friction(int a, int b, double mu);
    const std::vector<Material> &species() const { return materials; }
    const DemSystemOptions           &settings() const { return config; }
    std::size_t                  n_neighbor_builds() const { return neighbors.n_builds; }
    /// Whether the last force evaluation prefetched (DemSystemOptions::prefetch).
    bool                         prefetching() const { return prefetch_j; }
    /// Above this estimate of the bytes a step streams (particles and
    /// pairs), Prefetch::automatic prefetches: twice the 32 MiB last-level
    /// cache of a server core complex. Measured on such a machine, the
    /// crossover lies between 1.3e5 and 2.9e5 spheres (docs/theory/dem.md §3).
    static constexpr std::size_t prefetch_threshold_bytes = std::size_t(64) << 20;

    /// Ids of particles that left a non-periodic direction of the box (frozen since).
    const std::vector<std::int64_t> &lost_particles() const { return lost; }

    Energy            energy() const;
    /// σ = (Σ_c f_c ⊗ b_c + Σ_p m c ⊗ c) / V [Pa], positive in compression;
    /// c = v minus the Lees–Edwards mean flow (c = v without shear).
    Eigen::Matrix3d   stress() const;
    std::vector<ContactRecord> contacts() const;

    /// Writes the whole dynamic state (checkpoint.h) atomically to `file`.
    void save_checkpoint(const std::filesystem::path &file,
                         const CheckpointExtras &extras = {}) const;
    /**
     * Replaces the state by that of a checkpoint (particles, walls, groups,
     * histories, time, domain); the system must have been built with the same
     * species, contact law, dimension and body shape. Returns the extras.
     * InputError naming the file if it is truncated, corrupt or incompatible.
     */
    CheckpointExtras load_checkpoint(const std::filesystem::path &file);

  private:
    /// The fields of a checkpoint, one list for save and load (checkpoint.cc).
    struct CheckpointFields;

    /// `spring_dt`: time by which the tangential springs advance (0 when the
    /// forces are re-evaluated at an unchanged state, as LAMMPS does at set-up).
    /// `half_kick` > 0: each thread ends with the closing half kick of its
    /// particles (v += half_kick F/m) and the speed check for a step
    /// `spring_dt`, right after their forces are summed (no pass of its own).
    void compute_forces(double spring_dt, double half_kick = 0.0);
    /// The force loop over pairs and particles for one concrete contact law (system_forces.cc).
    template <class Law>
    struct ForceLoop;
    /// Recomputes `schedule` if the pair list or the thread count changed.
    void update_schedule();
    /// Where the container is at the current time (WallMotion offset and velocity).
    struct ContainerState
    {
      Vector3 offset   = Vector3::Zero();
      Vector3 velocity = Vector3::Zero();
    };
    ContainerState container_state() const { return {container.offset(t), container.velocity(t)}; }
    /// Signed distance of x from a wall at the current time, container motion included.
    double  wall_distance(const PlaneWall &wall, const ContainerState &c, const Vector3 &x) const
    {
      return container.moving() ? wall.distance(x - c.offset, t) : wall.distance(x, t);
    }
    /// Velocity of a wall at the current time, container motion included.
    Vector3 wall_velocity(const PlaneWall &wall, const ContainerState &c) const
    {
      return container.moving() ? Vector3(wall.wall_velocity(t) + c.velocity) : wall.wall_velocity(t);
    }
    /// The speed limit [m/s] for a step dt (Maximum speed, else 0.2 r_min/dt).
    double speed_limit(double dt) const
    {
      return config.max_speed > 0.0 ? config.max_speed : 0.2 * r_min / dt;
    }
    /// v += half_dt F/m (and the spin) of particle i; false (with a message
    /// in `offenders`) if its speed is then above `limit` (or NaN). Always
    /// inlined: it runs once per particle and half step, inside loops that
    /// are compiled for several vector widths (src/dem/hot_path.h).
    [[gnu::always_inline]] bool kick_one(std::size_t i, double half_dt, double limit, std::vector<std::string> &offenders)
    {
      // On plain numbers, the arithmetic of Eigen's v += (h/m) F: an Eigen
      // operation is a call that the wide clones of a loop cannot inline.
      double *v = p.v[i].data();
      if (p.moving(i))
        {
          const double a = half_dt / p.mass[i];
          for (int k = 0; k < 3; ++k)
            v[k] += a * p.force[i][k];
          if (config.rotation)
            {
              const double b = half_dt / p.inertia(i);
              for (int k = 0; k < 3; ++k)
                p.omega[i][k] += b * p.torque[i][k];
            }
        }
      const double s = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      if (p.active[i] && !(s <= limit * limit)) // also catches NaN
        return report_too_fast(i, offenders);
      return true;
    }
    bool report_too_fast(std::size_t i, std::vector<std::string> &offenders) const;
    void throw_if_too_fast(const std::vector<std::vector<std::string>> &offenders, double limit) const;
    /// One pass per thread: the opening half kick with the speed check, then
    /// x += dt v, wrapped (a particle too fast is not moved, and the step
    /// ends with NumericalFailure after the pass), the lost-particle scan and
    /// the neighbour list's displacement check (`list_stale`).
    void kick_drift(double half_dt, double dt);
    /// kick_drift() on a range of particles (system.cc).
    struct KickDriftPass;
    void freeze_lost();
    void throw_if_failed(const std::vector<std::vector<std::string>> &per_thread,
                         const char *what) const;
    std::string describe(std::size_t i) const;

    Domain                        box;
    std::vector<Material>         materials;
    int                           n_species;
    ContactModel                  model;
    DemSystemOptions                   config;
    std::vector<PairCoefficients> coefficients;
    ParticleSet                   p;
    std::vector<PlaneWall>        wall_list;
    WallMotion                    container;       ///< motion of all walls together
    ContainerState                container_now;   ///< of the force evaluation in progress
    std::vector<std::vector<Vector3>> wall_history; ///< [wall][particle]
    NeighborList                  neighbors;
    std::unique_ptr<ThreadPool>   pool;
    ExternalForce                 external;

    /// Result of one neighbour pair in the last force evaluation that wrote
    /// it (every one for a cross pair; see keep_pair_forces), read back by
    /// both particles' owners and by the observers. Torques are -r n × F on
    /// each side.
    struct PairResult
    {
      Vector3 force;       ///< [N] on particle i
      Vector3 n_cross_f;   ///< [N] n × force
      bool    touching;
    };
    std::vector<PairResult> pair_results;
    /// Whether this evaluation writes the forces of the pairs one thread
    /// sums alone into their slots (the cross pairs' slots are always
    /// written: both owners read them). run() clears it for all but its
    /// last step, whose forces are the only ones an observer can read.
    bool keep_pair_forces = true;

    /**
     * Which thread sums which forces. Thread t owns the particles
     * [first[t], first[t+1]) and computes the pairs whose i it owns
     * (pairs[pair_begin[t] .. pair_begin[t+1])), scattering each force to i
     * and j at once. A pair whose j another thread owns ("cross" pair) is
     * computed beforehand into its slot: its owner of i adds it in pair order,
     * its owner of j (`incoming`) before any own pair, which is where it comes
     * in ascending pair order. So every particle's sum runs in ascending pair
     * order, as on one thread. Balanced by pairs per particle.
     */
    struct ForceSchedule
    {
      std::uint64_t              generation = ~std::uint64_t(0); ///< of the neighbour list
      unsigned                   threads    = 0;
      std::vector<std::uint32_t> first;          ///< threads + 1 particle bounds
      std::vector<std::size_t>   pair_begin;     ///< threads + 1 pair bounds
      std::vector<std::uint32_t> cross;          ///< cross pairs, ascending
      std::vector<std::size_t>   incoming_begin; ///< threads + 1 bounds into incoming
      std::vector<std::uint32_t> incoming;       ///< cross pairs by owner of j, ascending
    };
    ForceSchedule schedule;
    /// The neighbour-list generation `touching_flags` belong to (until then
    /// every pair's slot and history are set as if its contact had changed).
    std::uint64_t slots_generation = ~std::uint64_t(0);
    /// pair_results[k].touching, compact: what the pair pass streams through.
    std::vector<std::uint8_t> touching_flags;
    std::vector<std::vector<std::uint32_t>> touch_lists; ///< per thread: touching pairs
    /// 1/r and 1/m (0 for glued particles) of every particle, as the contacts use them.
    std::vector<double> inverse_radius, inverse_mass;

    struct GluedGroup
    {
      std::vector<std::size_t> members;
      Vector3                  velocity = Vector3::Zero();
    };
    std::vector<GluedGroup> groups;

    std::vector<std::int64_t> lost;
    double                    t = 0.0, dt_cached = 0.0, r_min = infinite;
    std::uint64_t             steps = 0;
    bool                      forces_valid = false;
    /// Set by kick_drift(): the displacement check of the neighbour list is
    /// done (`list_checked`) and its verdict; compute_forces() uses it once.
    bool                      list_checked = false, list_stale = false;
    double                    half_kick    = 0.0; ///< of the force evaluation in progress
    double                    kick_limit   = 0.0; ///< its speed limit
    double                    spring_dt    = 0.0; ///< of the force evaluation in progress
    bool                      prefetch_j   = false; ///< DemSystemOptions::prefetch, decided for this bed
  };
} // namespace granular::dem

#endif
