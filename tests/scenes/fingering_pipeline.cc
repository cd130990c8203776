// The two routes into the shared fingering analysis give the same k_c, n
// and onset on one manufactured interface: three wall modes on a plateau,
// then growing at their own rates, plus noise. Continuum route: a smeared
// concentration field on a grid -> 0.5 contour -> spectrum (what the
// rayleigh_taylor scene does). Particle route: disks on a jittered lattice
// tagged heavy above the interface -> species coarse graining on a grid ->
// upper-medium fraction -> equivalent height -> spectrum (what dem_fingering
// does, calibration::sample_fingering()). Both end in analysis::analyse_fingering.
#include <granular/analysis/fingering_analysis.h>
#include <granular/analysis/interface.h>
#include <granular/calibration/fingering_sample.h>
#include <granular/cg/snapshot.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using namespace granular;
using namespace granular::analysis;
using granular::calibration::FingeringGrid;
using granular::calibration::FingeringSampleResult;
using granular::calibration::sample_fingering;

namespace
{
  constexpr double width = 0.2, h0 = 0.05, z_top = 0.1, d = 1e-3; // [m]

  struct GrowingMode
  {
    int    m;       // cos(m pi x / width), k = m / (2 width)
    double plateau; // [m]
    double n;       // [1/s]
    double t_on;    // [s]
    double k() const { return m / (2 * width); }
    double amplitude(double t) const { return plateau * std::exp(n * std::max(0.0, t - t_on)); }
  };
  // k = 5, 7.5, 12.5 1/m (lambda 200, 133, 80 mm); the middle one is
  // fastest. Plateaus of 0.3 mm (0.3 d): the interface stays in the linear
  // regime (peak-to-peak < 0.15 lambda of the dominant mode) to the end.
  const std::vector<GrowingMode> modes = {{2, 0.3e-3, 1.2, 0.3}, {3, 0.3e-3, 1.8, 0.4}, {5, 0.36e-3, 1.0, 0.2}};

  double height(double x, double t)
  {
    double h = h0;
    for (const GrowingMode &q : modes)
      h += q.amplitude(t) * std::cos(M_PI * q.m * x / width);
    return h;
  }

  std::vector<double> times()
  {
    std::vector<double> t;
    for (int i = 0; i <= 36; ++i)
      t.push_back(0.05 * i);
    return t;
  }

  /// Cell-centred field (1 + tanh((z - h)/w))/2, w = 2 mm, plus uniform noise of +-0.02 on every value.
  GridField continuum_field(double t, std::mt19937_64 &rng)
  {
    std::uniform_real_distribution<double> noise(-0.02, 0.02);
    GridField                              f;
    f.nx = 200, f.nz = 100;
    f.dx = width / f.nx, f.dz = z_top / f.nz;
    f.x0 = 0.5 * f.dx, f.z0 = 0.5 * f.dz;
    f.x_sampling = Sampling::cell_centres;
    f.values.resize(f.nx * f.nz);
    for (std::size_t i = 0; i < f.nx; ++i)
      for (std::size_t j = 0; j < f.nz; ++j)
        f.values[j * f.nx + i] = 0.5 * (1 + std::tanh((f.z(j) - height(f.x(i), t)) / 2e-3)) + noise(rng);
    return f;
  }

  /// Disks of diameter d in columns of spacing d, each column shifted up
  /// by a random fraction of d (a lattice in register with the interface
  /// would quantise its height to whole rows), every disk jittered by
  /// +-0.1 d; type 2 (heavy, upper) above the interface, 1 below. A new
  /// draw every frame: the noise of a moving packing.
  cg::Snapshot particles(double t, std::mt19937_64 &rng)
  {
    std::uniform_real_distribution<double> jitter(-0.1 * d, 0.1 * d), shift(0.0, d);
    cg::Snapshot                           s;
    s.time   = t;
    s.box.lo = Eigen::Vector3d(0, 0, -d);
    s.box.hi = Eigen::Vector3d(width, z_top, d);
    long id  = 1;
    for (int i = 0; i < int(width / d); ++i)
      {
        const double offset = shift(rng);
        for (int j = 0; j < int(z_top / d) - 1; ++j)
        {
          cg::Particle p;
          p.id       = id++;
          p.position = Eigen::Vector3d((i + 0.5) * d + jitter(rng), (j + 0.5) * d + offset + jitter(rng), 0);
          p.radius   = 0.45 * d;
          p.mass     = 1e-6;
          p.type     = p.position.y() > height(p.position.x(), t) ? 2 : 1;
          s.particles.push_back(p);
        }
      }
    return s;
  }
} // namespace

TEST_CASE("fingering analysis: a particle set and a continuum field give the same k_c, n and onset",
          "[scenes][fingering]")
{
  FingeringGrid g;
  g.dimension      = 2;
  g.x_lo           = 0, g.x_hi = width, g.z_lo = 0, g.z_hi = z_top;
  g.spacing        = d;
  g.width          = 0.5 * d;
  g.upper_type     = 2;
  g.disk_thickness = d;
  InterfaceHistory    continuum, points;
  std::vector<double> p2p_c, p2p_p;
  std::mt19937_64     rng(7);
  for (const double t : times())
    {
      const InterfaceProfile c = extract_interface(continuum_field(t, rng), 0.5);
      continuum.add(t, amplitude_spectrum(c, Basis::cosine));
      p2p_c.push_back(interface_amplitude(c));
      const FingeringSampleResult p = sample_fingering(particles(t, rng), g, 0.0);
      points.add(t, p.spectrum);
      p2p_p.push_back(interface_amplitude(p.profile));
    }
  FingeringFitParameters o;
  o.minimum_wavelength = 8 * d;
  const FingeringAnalysis fc = analyse_fingering(continuum, p2p_c, o), fp = analyse_fingering(points, p2p_p, o);
  INFO("continuum: " << fc.why_not << " linear to " << fc.linear_regime_end << " s; particles: " << fp.why_not
                      << " linear to " << fp.linear_regime_end << " s");
  REQUIRE(fc.growing);
  REQUIRE(fp.growing);
  const GrowthFit &c = fc.fits[fc.mode_c], &p = fp.fits[fp.mode_c];
  INFO("continuum: k_c " << fc.k[fc.mode_c] << " 1/m, n " << c.growth_rate << " +- " << c.growth_rate_error
                         << " 1/s, onset " << c.onset_time << " s, window " << c.t_begin << "-" << c.t_end
                         << "; particles: k_c " << fp.k[fp.mode_c] << ", n " << p.growth_rate << " +- "
                         << p.growth_rate_error << ", onset " << p.onset_time << ", window " << p.t_begin << "-"
                         << p.t_end);
  // Measured: continuum n = 1.803 +- 0.004 1/s, onset 0.395 s; particles
  // n = 1.806 +- 0.026 1/s, onset 0.426 s (true: 1.8 1/s, 0.4 s). The
  // bounds: each rate within 3 of its own standard errors of the truth
  // and of the other route (the errors themselves below 2 % of n, so the
  // bound cannot widen into a pass), each onset within one sample
  // interval (0.05 s) of the truth.
  const GrowingMode &fastest = modes[1];
  CHECK(fc.k[fc.mode_c] == Approx(fastest.k()).epsilon(1e-12));
  CHECK(fp.k[fp.mode_c] == Approx(fastest.k()).epsilon(1e-12));
  CHECK(c.growth_rate_error < 0.02 * fastest.n);
  CHECK(p.growth_rate_error < 0.02 * fastest.n);
  CHECK(std::abs(c.growth_rate - fastest.n) < 3 * c.growth_rate_error);
  CHECK(std::abs(p.growth_rate - fastest.n) < 3 * p.growth_rate_error);
  CHECK(std::abs(c.growth_rate - p.growth_rate) <
        3 * std::hypot(c.growth_rate_error, p.growth_rate_error));
  CHECK(std::abs(c.onset_time - fastest.t_on) < 0.05);
  CHECK(std::abs(p.onset_time - fastest.t_on) < 0.05);
}

// The agitation measure of dem_fingering: sample_fingering's kinetic
// pressure of each medium is the CG kinetic pressure of its bulk. Disks on
// a square lattice of spacing a, the upper medium (type 2) above z = H/2,
// each disk moving along x at +-v (alternating from column to column, so
// the local mean velocity vanishes): sigma_xx = m v^2 / a^2 per length,
// P = sigma_xx / 2, divided by the disk thickness. The lattice extends 12
// kernel widths beyond the sampled grid on every side, so no cell sees an
// edge of the packing.
TEST_CASE("sample_fingering: the kinetic pressure of each medium's bulk", "[fingering][cg]")
{
  constexpr double a = 1e-3, W = 0.06, H = 0.06, m = 1e-6, thickness = 1e-3; // [m], [kg]
  constexpr double v_upper = 0.1, v_lower = 0.05;                            // [m/s]
  FingeringGrid    g;
  g.dimension = 2, g.x_lo = 0, g.x_hi = W, g.z_lo = 0, g.z_hi = H;
  g.spacing = 2e-3, g.width = 2e-3, g.upper_type = 2, g.disk_thickness = thickness;
  cg::Snapshot s;
  const double margin = 12 * g.width;
  s.box.lo = Eigen::Vector3d(-margin, -margin, -a);
  s.box.hi = Eigen::Vector3d(W + margin, H + margin, a);
  long id  = 1;
  for (int i = 0; (i + 0.5) * a < W + 2 * margin; ++i)
    for (int j = 0; (j + 0.5) * a < H + 2 * margin; ++j)
      {
        cg::Particle p;
        p.id       = id++;
        p.position = Eigen::Vector3d((i + 0.5) * a - margin, (j + 0.5) * a - margin, 0);
        p.radius   = 0.45 * a;
        p.mass     = m;
        p.type     = p.position.y() > 0.5 * H ? 2 : 1;
        const double v = (p.type == 2 ? v_upper : v_lower) * (i % 2 == 0 ? 1 : -1);
        p.velocity = Eigen::Vector3d(v, 0, 0);
        s.particles.push_back(p);
      }
  const FingeringSampleResult r = sample_fingering(s, g, 0.0);
  const auto expected = [&](double v) { return m * v * v / (a * a) / 2 / thickness; };
  // 2 %: the bulk cells next to the interface (upper fraction 0.9-1) mix
  // in the other medium's agitation.
  CHECK(r.kinetic_pressure_upper == Approx(expected(v_upper)).epsilon(0.02));
  CHECK(r.kinetic_pressure_lower == Approx(expected(v_lower)).epsilon(0.02));
  CHECK(r.mean_height_upper > r.mean_height_lower);
}
