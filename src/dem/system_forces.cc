// Force evaluation of a DemSystem. One pass per thread over the pairs of
// the particles it owns: each contact force is computed once (half list)
// and added to both particles at once; pairs that join two threads'
// particles are computed first into per-pair slots (ForceSchedule in
// system.h). Every particle's sum — body forces, its pairs in ascending pair
// order, its walls — runs in the same order for any thread count, so results
// are bitwise independent of it. The contact law is the template of
// contact_law.h over the concrete sub-models: no virtual call per contact.
#include <granular/dem/system.h>
#include <granular/core/errors.h>

#include "contact_law.h"
#include "hot_path.h"
#include "periodic_box.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace granular::dem
{
  namespace
  {
    /// In a touch list: a pair computed before (a cross pair), of which only i is ours.
    constexpr std::uint32_t cross_flag = 1u << 31;

    /// Whether all three components are +0.0 (the bits of setZero()).
    GRANULAR_DEM_INLINE bool is_positive_zero(const Vector3 &v)
    {
      return !std::signbit(v.x()) && !std::signbit(v.y()) && !std::signbit(v.z()) &&
             v.x() == 0.0 && v.y() == 0.0 && v.z() == 0.0;
    }
  } // namespace

  template <class Law>
  struct DemSystem::ForceLoop
  {
    DemSystem                &s;
    const Law                &law;
    ParticleSet              &p;
    std::vector<NeighborPair> &pairs;
    const bool                walls = !s.wall_list.empty();
    const bool                prefetch = s.prefetch_j;

    const bool                sheared = s.box.shear.active;

    const PeriodicBox         periodic = PeriodicBox::of(s.box);

    ForceLoop(DemSystem &system, const Law &l)
      : s(system), law(l), p(system.p), pairs(system.neighbors.pairs)
    {
    }

    /// d = x_i - x_j, minimum image (Domain::minimum_image). Returns the
    /// Lees–Edwards image.
    GRANULAR_DEM_INLINE int separation(std::uint32_t i, std::uint32_t j, double *d,
                                       const PeriodicBox &box) const
    {
      if (sheared)
        {
          int           image;
          const Vector3 e = s.box.minimum_image(p.x[i] - p.x[j], image);
          d[0] = e.x(), d[1] = e.y(), d[2] = e.z();
          return image;
        }
      box.separation(p.x[i].data(), p.x[j].data(), d);
      return 0;
    }
    GRANULAR_DEM_INLINE int separation(std::uint32_t i, std::uint32_t j, double *d) const
    {
      return separation(i, j, d, periodic);
    }

    /// Asks for particle j's lines of everything a pair reads or adds to:
    /// in a bed larger than the caches, a pair's j is mostly a miss, and
    /// the hardware cannot guess it (it comes from the pair list).
    GRANULAR_DEM_INLINE void prefetch_particle(std::uint32_t j) const
    {
      __builtin_prefetch(p.x[j].data());
      __builtin_prefetch(p.v[j].data());
      __builtin_prefetch(p.omega[j].data());
      __builtin_prefetch(&p.radius[j]);
      __builtin_prefetch(&p.species[j]);
      __builtin_prefetch(&s.inverse_radius[j]);
      __builtin_prefetch(&s.inverse_mass[j]);
      __builtin_prefetch(p.force[j].data(), 1);
      __builtin_prefetch(p.torque[j].data(), 1);
    }

    /// How many listed pairs ahead prefetch_particle() runs: far enough for
    /// a miss to arrive (at 5.12e5 spheres 32 and 64 measured alike, 128
    /// a little slower).
    static constexpr std::size_t prefetch_distance = 32;

    /**
     * First pass over pairs ks[0 .. n): which touch (or have coincident
     * centres, reported in the second pass). Appends them to `touch` in
     * order, without a data-dependent branch; a pair that is "cross" for
     * this thread (j above `hi`) only goes in, flagged, if its slot says so.
     * Histories of contacts that ended are reset (history starts afresh).
     */
    template <class Index>
    GRANULAR_DEM_INLINE void classify(Index ks, std::size_t n, std::uint32_t hi, std::vector<std::uint32_t> &touch) const
    {
      touch.resize(n);
      std::uint32_t *out = touch.data();
      std::size_t    m   = 0;
      const bool     fresh = s.slots_generation != s.neighbors.generation;
      std::uint8_t  *flag  = s.touching_flags.data();
      const PeriodicBox box = periodic;
      for (std::size_t c = 0; c < n; ++c)
        {
          const std::uint32_t k  = ks(c);
          if (prefetch && c + prefetch_distance < n)
            prefetch_particle(pairs[ks(c + prefetch_distance)].j);
          NeighborPair       &np = pairs[k];
          double              d[3];
          separation(np.i, np.j, d, box);
          const double sum      = p.radius[np.i] + p.radius[np.j];
          const bool   cross    = np.j >= hi;
          const bool   was      = flag[k]; // at the last evaluation (unless fresh)
          const bool   touching = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < sum * sum;
          out[m] = k | (cross ? cross_flag : 0u);
          m += cross ? was : touching;
          if (!cross)
            {
              // Written only when it changes: an unchanged flag would still
              // dirty its cache line, written back to memory every step.
              if (fresh || touching != was) // a contact began or ended (rare)
                {
                  flag[k]                    = touching;
                  s.pair_results[k].touching = touching;
                  if (!touching)
                    np.history.setZero();
                }
            }
        }
      touch.resize(m);
    }

    /**
     * Touching pairs in structure-of-arrays form, `size` lanes of one
     * species pair (`coefficients`): gathered by add(), computed by
     * compute() in one loop without branches (which the compiler
     * vectorises), read back by lane index.
     */
    struct Batch
    {
      static constexpr std::size_t capacity = 64;
      std::size_t                  size = 0;
      const PairCoefficients      *coefficients = nullptr;
      std::uint32_t                pair[capacity];
      double dx[capacity], dy[capacity], dz[capacity];   // x_i - x_j (minimum image)
      double reach[capacity], limit[capacity];           // r_i + r_j; overlap limit
      double overlap[capacity];                          // NaN for coincident centres
      double r_eff[capacity], m_eff[capacity];           // 1/r_i + 1/r_j, 1/m_i + 1/m_j until compute()
      double vx[capacity], vy[capacity], vz[capacity];   // v_i - v_j (image velocity)
      double wx[capacity], wy[capacity], wz[capacity];   // r_i ω_i + r_j ω_j
      double hx[capacity], hy[capacity], hz[capacity];   // tangential history
      double fx[capacity], fy[capacity], fz[capacity];   // force on i
      double tx[capacity], ty[capacity], tz[capacity];   // n × force
    };

    /// Adds touching pair k to the batch; false if it is full or of another species pair.
    GRANULAR_DEM_INLINE bool add(Batch &b, std::uint32_t k) const
    {
      const NeighborPair     &np = pairs[k];
      const auto              i = np.i, j = np.j;
      const PairCoefficients *c = &s.pair(p.species[i], p.species[j]);
      if (b.size == Batch::capacity || (b.size > 0 && c != b.coefficients))
        return false;
      const std::size_t l = b.size++;
      b.coefficients      = c;
      b.pair[l]           = k;
      double    d[3];
      const int image = separation(i, j, d); // Lees–Edwards image of j: it moves with v_j + image U e_s
      const double *vi = p.v[i].data(), *vj = p.v[j].data();
      double        v_j[3] = {vj[0], vj[1], vj[2]};
      if (image != 0)
        v_j[s.box.shear.flow] += image * s.box.shear.velocity;
      const double r_i = p.radius[i], r_j = p.radius[j];
      const double *wi = p.omega[i].data(), *wj = p.omega[j].data();
      // make_geometry() with the particles' inverse radii and contact masses
      // (the same arithmetic: 1/(1/r_i + 1/r_j), divided in compute(), where
      // the division is vectorised).
      b.dx[l] = d[0], b.dy[l] = d[1], b.dz[l] = d[2];
      b.vx[l] = vi[0] - v_j[0], b.vy[l] = vi[1] - v_j[1], b.vz[l] = vi[2] - v_j[2];
      b.wx[l] = r_i * wi[0] + r_j * wj[0];
      b.wy[l] = r_i * wi[1] + r_j * wj[1];
      b.wz[l] = r_i * wi[2] + r_j * wj[2];
      b.reach[l] = p.radius[i] + p.radius[j];
      b.limit[l] = s.config.max_overlap_fraction * std::min(p.radius[i], p.radius[j]);
      b.r_eff[l] = s.inverse_radius[i] + s.inverse_radius[j];
      b.m_eff[l] = s.inverse_mass[i] + s.inverse_mass[j];
      b.hx[l] = np.history.x(), b.hy[l] = np.history.y(), b.hz[l] = np.history.z();
      return true;
    }

    /// The contact law on every lane (overlap, normal, relative velocity, law).
    GRANULAR_DEM_INLINE void compute(Batch &b) const
    {
      if (b.size == 0)
        return;
      // Local copies: the stores to the batch cannot alias them.
      const PairCoefficients c  = *b.coefficients;
      const double           dt = s.spring_dt;
      const std::size_t      n_lanes = b.size;
      for (std::size_t l = 0; l < n_lanes; ++l)
        {
          const double d2   = b.dx[l] * b.dx[l] + b.dy[l] * b.dy[l] + b.dz[l] * b.dz[l];
          const double dist = std::sqrt(d2);
          ContactGeometry g;
          g.overlap = b.reach[l] - dist;
          b.overlap[l] = d2 > 0.0 ? g.overlap : std::numeric_limits<double>::quiet_NaN();
          g.r_eff   = 1.0 / b.r_eff[l];
          g.m_eff   = 1.0 / b.m_eff[l];
          const double n[3] = {b.dx[l] / dist, b.dy[l] / dist, b.dz[l] / dist};
          // v_rel = v_i - v_j - (r_i ω_i + r_j ω_j) × n
          const double v[3] = {b.vx[l] - (b.wy[l] * n[2] - b.wz[l] * n[1]),
                               b.vy[l] - (b.wz[l] * n[0] - b.wx[l] * n[2]),
                               b.vz[l] - (b.wx[l] * n[1] - b.wy[l] * n[0])};
          double h[3] = {b.hx[l], b.hy[l], b.hz[l]}, f[3];
          law.lane(g, n, v, h, f, c, dt);
          b.hx[l] = h[0], b.hy[l] = h[1], b.hz[l] = h[2];
          b.fx[l] = f[0], b.fy[l] = f[1], b.fz[l] = f[2];
          b.tx[l] = n[1] * f[2] - n[2] * f[1];
          b.ty[l] = n[2] * f[0] - n[0] * f[2];
          b.tz[l] = n[0] * f[1] - n[1] * f[0];
        }
    }

    /// Lane l's result into its pair's history and, if `keep_force`, its
    /// slot; false (with a message) for an overlap explosion or coincident
    /// centres.
    GRANULAR_DEM_INLINE bool store(const Batch &b, std::size_t l, std::vector<std::string> &failures,
                                   bool keep_force) const
    {
      const std::uint32_t k    = b.pair[l];
      PairResult         &slot = s.pair_results[k];
      if (!(b.overlap[l] <= b.limit[l]))
        {
          const auto   i = pairs[k].i, j = pairs[k].j;
          const double r_small = std::min(p.radius[i], p.radius[j]);
          const double overlap =
            b.reach[l] - std::sqrt(b.dx[l] * b.dx[l] + b.dy[l] * b.dy[l] + b.dz[l] * b.dz[l]);
          std::ostringstream m;
          m << s.describe(i) << " and " << s.describe(j) << " overlap by " << overlap << " m = "
            << overlap / r_small << " of the smaller radius (limit " << s.config.max_overlap_fraction
            << ")";
          failures.push_back(m.str());
          s.touching_flags[k] = 0;
          slot.touching       = false;
          return false;
        }
      double *h = pairs[k].history.data(), *f = slot.force.data(), *t = slot.n_cross_f.data();
      h[0] = b.hx[l], h[1] = b.hy[l], h[2] = b.hz[l];
      if (keep_force)
        {
          f[0] = b.fx[l], f[1] = b.fy[l], f[2] = b.fz[l];
          t[0] = b.tx[l], t[1] = b.ty[l], t[2] = b.tz[l];
        }
      return true;
    }

    /// The cross pairs cross[b .. e) into their slots (before any thread sums).
    GRANULAR_DEM_HOT void cross_pairs(std::size_t b, std::size_t e, std::vector<std::uint32_t> &touch,
                     std::vector<std::string> &failures) const
    {
      const auto &cross = s.schedule.cross;
      classify([&](std::size_t c) { return cross[b + c]; }, e - b,
               std::numeric_limits<std::uint32_t>::max(), touch);
      Batch       batch;
      std::size_t next = 0;
      while (next < touch.size())
        {
          batch.size = 0;
          while (next < touch.size() && add(batch, touch[next]))
            ++next;
          compute(batch);
          for (std::size_t l = 0; l < batch.size; ++l)
            store(batch, l, failures, true); // read by both particles' owners
        }
    }

    /// Body forces of particle i: the start of its sum. The torque slot
    /// collects Σ n × F over its pairs until finish().
    GRANULAR_DEM_INLINE void start(std::size_t i) const
    {
      p.torque[i].setZero();
      if (!p.moving(i)) // lost: no force; glued: only the contact force, for group_force()
        {
          p.force[i].setZero();
          return;
        }
      for (int k = 0; k < 3; ++k) // p.mass[i] * gravity, on plain numbers (as in finish())
        p.force[i][k] = p.mass[i] * s.config.gravity[k];
      if (s.external)
        p.force[i] += s.external(p, i, s.t);
    }

    // Component by component (as Eigen's += would): no wide load of what was
    // just stored in parts, which would stall store forwarding. `force` and
    // `n_cross_f` come from a slot or, for a pair computed here, straight
    // from its batch lane (the same numbers, not read back from memory).
    GRANULAR_DEM_INLINE void add_to_i(std::uint32_t i, const double *force, const double *n_cross_f) const
    {
      double *f = p.force[i].data(), *t = p.torque[i].data();
      for (int k = 0; k < 3; ++k)
        {
          f[k] += force[k];
          t[k] += n_cross_f[k]; // torque -r_i n × F on both sides of the pair
        }
    }
    GRANULAR_DEM_INLINE void add_to_j(std::uint32_t j, const double *force, const double *n_cross_f) const
    {
      double *f = p.force[j].data(), *t = p.torque[j].data();
      for (int k = 0; k < 3; ++k)
        {
          f[k] -= force[k]; // reaction force
          t[k] += n_cross_f[k];
        }
    }

    GRANULAR_DEM_INLINE void wall_contact(std::size_t w, std::size_t i, Vector3 &f, Vector3 &tq,
                      std::vector<std::string> &failures) const
    {
      const PlaneWall &wall    = s.wall_list[w];
      Vector3         &history = s.wall_history[w][i];
      const double     overlap = p.radius[i] - s.wall_distance(wall, s.container_now, p.x[i]);
      if (overlap <= 0.0)
        {
          // Most particles are off most walls: the reset is skipped when it
          // would write the zeros already there (bitwise, so a -0 is still
          // reset), so that their history lines stay clean.
          if (!is_positive_zero(history))
            history.setZero();
          return;
        }
      if (!(overlap <= s.config.max_overlap_fraction * p.radius[i]))
        {
          std::ostringstream m;
          m << s.describe(i) << " overlaps wall " << w << " by " << overlap << " m = "
            << overlap / p.radius[i] << " of its radius (limit " << s.config.max_overlap_fraction
            << ")";
          failures.push_back(m.str());
          return;
        }
      const ContactGeometry g =
        make_geometry(wall.normal, overlap, {p.radius[i], p.mass[i], p.v[i], p.omega[i]},
                      {infinite, infinite, s.wall_velocity(wall, s.container_now), Vector3::Zero()});
      const ContactForce cf =
        law.compute(g, s.pair(p.species[i], wall.species), history, s.spring_dt);
      f += cf.force;
      tq -= p.radius[i] * wall.normal.cross(cf.force);
    }

    /// After all pairs of i: torque from Σ n × F, walls, checks; false if
    /// the force or torque is not finite.
    GRANULAR_DEM_INLINE bool finish(std::size_t i, std::vector<std::string> &failures) const
    {
      if (!p.moving(i))
        {
          p.torque[i].setZero();
          return true;
        }
      // On plain numbers (as Eigen's tq = 0 - r τ would be): an Eigen
      // operation is a call that the wide clones of the loop cannot inline.
      Vector3 f = p.force[i];
      Vector3 tq;
      for (int k = 0; k < 3; ++k)
        tq[k] = 0.0 - p.radius[i] * p.torque[i][k];
      if (walls)
        for (std::size_t w = 0; w < s.wall_list.size(); ++w)
          wall_contact(w, i, f, tq, failures);
      // One sum for the common case: it is finite if all six terms are
      // (an overflow to inf of finite terms is sorted out by allFinite()).
      const double any    = f.x() + f.y() + f.z() + tq.x() + tq.y() + tq.z();
      const bool   finite = std::isfinite(any) || (f.allFinite() && tq.allFinite());
      if (!finite)
        {
          std::ostringstream m;
          m << s.describe(i) << " has a non-finite force (" << f.transpose() << ") N or torque ("
            << tq.transpose() << ") N m";
          failures.push_back(m.str());
        }
      if (s.config.dimension == 2)
        {
          f.z() = 0.0;
          tq.x() = tq.y() = 0.0;
        }
      p.force[i]  = f;
      p.torque[i] = tq;
      return finite;
    }

    /// Own pairs classified and computed per chunk of this many listed
    /// pairs, so that the law's second read of a pair and its particles
    /// finds them in cache and the touch list stays small. Classifying all
    /// of a thread's pairs first reads both from memory twice once they
    /// outgrow the caches (the gain measured at 5e5 particles was within
    /// the noise of a shared machine: docs/bench/liggghts.md).
    static constexpr std::size_t chunk = 2048;

    /// The touching pairs of `touch` (one chunk, ascending), computed in
    /// batches and added to their particles in order, cross pairs
    /// (computed before) in their places.
    GRANULAR_DEM_INLINE void own_pairs(const std::vector<std::uint32_t> &touch,
                   std::vector<std::string> &pair_failures) const
    {
      Batch       batch;
      std::size_t next = 0;
      while (next < touch.size())
        {
          batch.size        = 0;
          const std::size_t first = next;
          while (next < touch.size() && ((touch[next] & cross_flag) || add(batch, touch[next])))
            ++next;
          compute(batch);
          std::size_t l = 0;
          for (std::size_t c = first; c < next; ++c)
            {
              const std::uint32_t k = touch[c] & ~cross_flag;
              if (touch[c] & cross_flag) // only i is ours
                {
                  const PairResult &r = s.pair_results[k];
                  add_to_i(pairs[k].i, r.force.data(), r.n_cross_f.data());
                }
              else if (store(batch, l, pair_failures, s.keep_pair_forces))
                {
                  const double f[3] = {batch.fx[l], batch.fy[l], batch.fz[l]};
                  const double t[3] = {batch.tx[l], batch.ty[l], batch.tz[l]};
                  add_to_i(pairs[k].i, f, t);
                  add_to_j(pairs[k].j, f, t);
                  ++l;
                }
              else
                ++l;
            }
        }
    }

    /// Everything thread t owns (see ForceSchedule), after the cross pairs.
    GRANULAR_DEM_HOT void own(unsigned t, std::vector<std::uint32_t> &touch, std::vector<std::string> &pair_failures,
             std::vector<std::string> &failures, std::vector<std::string> &too_fast) const
    {
      const ForceSchedule &sc = s.schedule;
      const std::uint32_t  lo = sc.first[t], hi = sc.first[t + 1];
      for (std::uint32_t i = lo; i < hi; ++i)
        start(i);
      for (std::size_t c = sc.incoming_begin[t]; c < sc.incoming_begin[t + 1]; ++c)
        {
          const std::uint32_t k = sc.incoming[c];
          if (s.touching_flags[k])
            add_to_j(pairs[k].j, s.pair_results[k].force.data(), s.pair_results[k].n_cross_f.data());
        }
      // The closing half kick of the step, as soon as a particle's sum is
      // complete and while it is in cache: its pairs as j came before its
      // own (i < j, pairs sorted by i), so every particle below the i of
      // the next chunk's first pair is complete. A particle whose force is
      // not finite is not kicked (the step ends with the failure and its
      // velocity stays finite).
      std::uint32_t done = lo;
      const auto    close_below = [&](std::uint32_t complete) GRANULAR_DEM_LAMBDA_INLINE {
        for (; done < complete; ++done)
          if (finish(done, failures) && s.half_kick > 0.0)
            s.kick_one(done, s.half_kick, s.kick_limit, too_fast);
      };
      const std::size_t pb = sc.pair_begin[t], pe = sc.pair_begin[t + 1];
      for (std::size_t cb = pb; cb < pe; cb += chunk)
        {
          const std::size_t ce = std::min(cb + chunk, pe);
          classify([cb](std::size_t c) { return std::uint32_t(cb + c); }, ce - cb, hi, touch);
          own_pairs(touch, pair_failures);
          close_below(ce < pe ? pairs[ce].i : hi);
        }
      close_below(hi);
    }
  };

  void DemSystem::update_schedule()
  {
    ForceSchedule   &sc = schedule;
    const unsigned   T  = pool->size();
    if (sc.generation == neighbors.generation && sc.threads == T)
      return;
    const auto       &pairs = neighbors.pairs;
    const std::size_t n     = p.size();
    sc.generation           = neighbors.generation;
    sc.threads              = T;
    // Bounds with equal shares of (pairs per particle + 2): the pair work
    // and the per-particle work (body forces, walls).
    sc.first.assign(T + 1, std::uint32_t(n));
    sc.first[0]        = 0;
    const auto &offset = neighbors.offsets;
    const double total = double(offset[n]) + 2.0 * double(n);
    std::size_t i      = 0;
    for (unsigned t = 1; t < T; ++t)
      {
        while (i < n && double(offset[i]) + 2.0 * double(i) < total * t / T)
          ++i;
        sc.first[t] = std::uint32_t(i);
      }
    sc.pair_begin.assign(T + 1, pairs.size());
    std::vector<unsigned> owner_of_j_count(T, 0);
    sc.cross.clear();
    std::vector<unsigned> owner(n, 0);
    for (unsigned t = 0; t < T; ++t)
      {
        std::fill(owner.begin() + sc.first[t], owner.begin() + sc.first[t + 1], t);
        sc.pair_begin[t] = std::size_t(
          std::lower_bound(pairs.begin(), pairs.end(), sc.first[t],
                           [](const NeighborPair &a, std::uint32_t v) { return a.i < v; }) -
          pairs.begin());
      }
    for (std::size_t k = 0; k < pairs.size(); ++k)
      if (owner[pairs[k].j] != owner[pairs[k].i])
        {
          sc.cross.push_back(std::uint32_t(k));
          ++owner_of_j_count[owner[pairs[k].j]];
        }
    sc.incoming_begin.assign(T + 1, 0);
    for (unsigned t = 0; t < T; ++t)
      sc.incoming_begin[t + 1] = sc.incoming_begin[t] + owner_of_j_count[t];
    sc.incoming.resize(sc.cross.size());
    std::vector<std::size_t> fill(sc.incoming_begin.begin(), sc.incoming_begin.end() - 1);
    for (const std::uint32_t k : sc.cross)
      sc.incoming[fill[owner[pairs[k].j]]++] = k;
  }

  void DemSystem::compute_forces(double dt_springs, double half_kick_dt)
  {
    spring_dt     = dt_springs;
    half_kick     = half_kick_dt;
    kick_limit    = half_kick_dt > 0.0 ? speed_limit(dt_springs) : 0.0;
    // Once per evaluation, not per particle and wall. The walls' offset is that
    // of the positions (t); their velocity that of the half-step velocities
    // the dashpot sees (t - dt/2, t when re-evaluating an unchanged state), as
    // in a pair, so a particle riding the container sees no spurious
    // relative velocity A ω² dt/2.
    container_now = {container.offset(t), container.velocity(t - 0.5 * dt_springs)};
    // The displacement check of kick_drift() when it ran since the last
    // evaluation, else a pass of its own (set-up, edited particles).
    const bool stale = list_checked ? list_stale || !neighbors.built_for(p.size())
                                    : neighbors.needs_rebuild(p, box, pool.get());
    list_checked = false;
    if (stale)
      neighbors.build(p, box);
    if (neighbors.pairs.size() >= cross_flag)
      throw NumericalFailure("DEM: more than 2^31 neighbour pairs");
    pair_results.resize(neighbors.pairs.size());
    touching_flags.resize(neighbors.pairs.size());
    update_schedule();
    const std::size_t n = p.size();
    // What a step streams: the particle arrays the passes read and write,
    // and each listed pair with its flag.
    const std::size_t streamed = n * (5 * sizeof(Vector3) + 4 * sizeof(double) + sizeof(int) + 2) +
                                 neighbors.pairs.size() * (sizeof(NeighborPair) + 1);
    prefetch_j = config.prefetch == DemSystemOptions::Prefetch::on ||
                 (config.prefetch == DemSystemOptions::Prefetch::automatic && streamed > prefetch_threshold_bytes);
    if (!forces_valid || inverse_radius.size() != n) // the particles may have changed
      {
        inverse_radius.resize(n);
        inverse_mass.resize(n);
        for (std::size_t i = 0; i < n; ++i)
          {
            inverse_radius[i] = 1.0 / p.radius[i];
            inverse_mass[i]   = 1.0 / p.contact_mass(i);
          }
      }

    const unsigned                        T = pool->size();
    std::vector<std::vector<std::string>> pair_failures(T), failures(T), too_fast(T);
    touch_lists.resize(T);
    with_contact_law(model, [&](const auto &law) {
      const ForceLoop<std::decay_t<decltype(law)>> loop(*this, law);
      if (!schedule.cross.empty())
        pool->parallel_for(schedule.cross.size(), [&](std::size_t b, std::size_t e, unsigned thread) {
          loop.cross_pairs(b, e, touch_lists[thread], pair_failures[thread]);
        });
      pool->parallel_for(T, [&](std::size_t b, std::size_t e, unsigned thread) {
        for (std::size_t t = b; t < e; ++t)
          loop.own(unsigned(t), touch_lists[thread], pair_failures[thread], failures[thread],
                   too_fast[thread]);
      });
    });
    slots_generation = neighbors.generation;
    throw_if_failed(pair_failures, "overlap explosion");
    throw_if_failed(failures, "contact failure");
    forces_valid = true;
    if (half_kick > 0.0)
      throw_if_too_fast(too_fast, kick_limit);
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
