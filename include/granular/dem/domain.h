#ifndef granular_dem_domain_h
#define granular_dem_domain_h

/**
 * @file
 * The simulation box [lo, hi], periodic or not per direction. Non-periodic
 * directions are bounded: a particle whose centre leaves them is "lost"
 * (reported, frozen), never silently dropped.
 *
 * Lees–Edwards sheared periodic images (`shear`), with the convention of
 * LAMMPS `fix deform ... remap v` on a box with tilt xz: the image of the box
 * displaced by +L_g along the gradient direction g is displaced by +Δ along
 * the flow direction s and moves with +U along s (U = γ̇ L_g, Δ = U t mod L_s).
 * A particle leaving through the upper g face re-enters through the lower
 * one with x_s −= Δ and v_s −= U; through the lower face, x_s += Δ and
 * v_s += U. The mean flow is then u_s = γ̇ (x_g − centre_g).
 */

#include <granular/dem/contact_geometry.h>

#include <array>
#include <cmath>

namespace granular::dem
{
  /// Lees–Edwards state (see the file comment). Set through DemSystemOptions; the
  /// offset advances with the time step (DemSystem::drift).
  struct LeesEdwards
  {
    bool   active   = false;
    int    flow     = 0;   ///< s: shear (flow) direction
    int    gradient = 2;   ///< g: velocity-gradient direction
    double velocity = 0.0; ///< [m/s] U = γ̇ L_g, velocity of the upper image along s
    double offset   = 0.0; ///< [m] Δ in [0, L_s): displacement of the upper image along s
  };

  struct Domain
  {
    Vector3             lo = Vector3::Zero();
    Vector3             hi = Vector3::Ones();
    std::array<bool, 3> periodic{{false, false, false}};
    LeesEdwards         shear;

    Vector3 length() const { return hi - lo; }
    double  volume() const { const Vector3 l = length(); return l.x() * l.y() * l.z(); }

    /// Shortest periodic image of a separation vector of two wrapped
    /// positions (|d_k| < L_k; one shift suffices, no division).
    Vector3 minimum_image(Vector3 d) const
    {
      int image;
      return minimum_image(d, image);
    }

    /**
     * The same, reporting which Lees–Edwards image of the partner was used:
     * for d = x_i − x_j the result is x_i − (x_j + n (L_g e_g + Δ e_s)) up to
     * plain periodic shifts, and that image moves with v_j + n U e_s. n = 0
     * without Lees–Edwards.
     */
    Vector3 minimum_image(Vector3 d, int &image) const
    {
      image = 0;
      if (shear.active)
        {
          const int    g = shear.gradient, s = shear.flow;
          const double L = hi[g] - lo[g];
          if (d[g] > 0.5 * L)
            image = 1;
          else if (d[g] < -0.5 * L)
            image = -1;
          d[g] -= image * L;
          d[s] -= image * shear.offset;
          // |d_s| < 2 L_s after the offset: one rounding brings it to [-L_s/2, L_s/2].
          const double Ls = hi[s] - lo[s];
          d[s] -= Ls * std::round(d[s] / Ls);
        }
      for (int k = 0; k < 3; ++k)
        if (periodic[k] && !(shear.active && (k == shear.gradient || k == shear.flow)))
          {
            const double L = hi[k] - lo[k];
            if (d[k] > 0.5 * L)
              d[k] -= L;
            else if (d[k] < -0.5 * L)
              d[k] += L;
          }
      return d;
    }

    /// Maps a position back into the box along periodic directions (with the
    /// Lees–Edwards shift of the flow coordinate; the velocity is left alone).
    void wrap(Vector3 &x) const
    {
      Vector3 v = Vector3::Zero();
      wrap(x, v);
    }

    /// Maps a particle back into the box; a Lees–Edwards crossing of the
    /// gradient faces also shifts x_s by ∓Δ and v_s by ∓U. Returns the number
    /// of upward crossings n (x_s −= n Δ, v_s −= n U); 0 without shear.
    int wrap(Vector3 &x, Vector3 &v) const
    {
      int crossings = 0;
      if (shear.active)
        {
          const int    g = shear.gradient, s = shear.flow;
          const double L = hi[g] - lo[g];
          const double n = std::floor((x[g] - lo[g]) / L);
          x[g] -= n * L;
          crossings = int(n);
          if (x[g] >= hi[g]) // round-off at the upper face: that is one more crossing
            {
              x[g] = lo[g];
              ++crossings;
            }
          if (crossings != 0)
            {
              x[s] -= crossings * shear.offset;
              v[s] -= crossings * shear.velocity;
            }
        }
      for (int k = 0; k < 3; ++k)
        if (periodic[k] && !(shear.active && k == shear.gradient))
          {
            const double L = hi[k] - lo[k];
            x[k] -= L * std::floor((x[k] - lo[k]) / L);
            if (x[k] >= hi[k]) // round-off of floor at the upper edge
              x[k] = lo[k];
          }
      return crossings;
    }

    /// The Lees–Edwards mean flow U (x_g − centre_g)/L_g e_s at x (zero without shear).
    Vector3 streaming_velocity(const Vector3 &x) const
    {
      Vector3 u = Vector3::Zero();
      if (shear.active)
        {
          const int g = shear.gradient;
          u[shear.flow] =
            shear.velocity * (x[g] - 0.5 * (lo[g] + hi[g])) / (hi[g] - lo[g]);
        }
      return u;
    }

    /// False if x lies in [lo, hi) along every periodic direction: then
    /// wrap() would leave x and v as they are (the common case in a step).
    bool needs_wrap(const Vector3 &x) const
    {
      bool out = false;
      for (int k = 0; k < 3; ++k)
        out |= periodic[k] && !(x[k] >= lo[k] && x[k] < hi[k]);
      return out;
    }

    bool inside(const Vector3 &x) const
    {
      for (int k = 0; k < 3; ++k)
        if (!periodic[k] && (x[k] < lo[k] || x[k] > hi[k]))
          return false;
      return true;
    }
  };
} // namespace granular::dem

#endif
