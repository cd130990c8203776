#include <granular/analysis/series_statistics.h>
#include <granular/calibration/dem_snapshot.h>
#include <granular/dem/system.h>
#include <granular/segregation/buoyancy.h>
#include <granular/segregation/chute_lift_measurement.h>
#include <granular/segregation/jing_buoyancy.h>
#include <granular/segregation/neutral_buoyancy.h>
#include <granular/segregation/saffman_lift.h>

#include <cmath>

namespace granular::segregation
{
  namespace
  {
    cg::CoarseGrainingOptions heaviside(double w)
    {
      cg::CoarseGrainingOptions o;
      o.kernel = cg::KernelType::heaviside;
      o.width  = w;
      return o;
    }

    // Four points at y_0, at a quarter and three quarters of length and width.
    std::vector<Eigen::Vector3d> reference_points(const ChuteProbeLayout &l)
    {
      std::vector<Eigen::Vector3d> points;
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
          points.emplace_back((0.25 + 0.5 * a) * l.length, (0.25 + 0.5 * b) * l.width, l.anchor_height);
      return points;
    }

    // The Gaussian depth profile at y_0 (w = d_p/2, with the velocity gradient).
    cg::CoarseGrainer anchor_profile(const ChuteProbeLayout &l)
    {
      cg::CoarseGrainingOptions go;
      go.kernel            = cg::KernelType::gaussian;
      go.width             = 0.5 * l.particle_diameter;
      go.velocity_gradient = true;
      return cg::CoarseGrainer(go, cg::EvaluationSet::profile_at(2, {l.anchor_height}));
    }

  } // namespace

  ChuteProbes::ChuteProbes(const ChuteProbeLayout &layout)
    : layout(layout)
    , w_P(0.5 * (layout.intruder_diameter + layout.particle_diameter))
    , w_T(0.5 * layout.intruder_diameter + layout.particle_diameter)
    , points(reference_points(layout))
    , reference_P(heaviside(w_P), cg::EvaluationSet::at_points(points))
    , reference_T(heaviside(w_T), cg::EvaluationSet::at_points(points))
    , profile(anchor_profile(layout))
  {}

  ChuteReferenceFrame ChuteProbes::reference(const dem::DemSystem &system) const
  {
    const cg::Snapshot  snap = calibration::dem_snapshot(system);
    ChuteReferenceFrame f;
    for (const cg::Fields &x : reference_P.evaluate(snap))
      f.pressure += x.pressure() / double(points.size());
    for (const cg::Fields &x : reference_T.evaluate(snap))
      f.temperature += x.temperature / double(points.size());
    const cg::Fields pf = profile.evaluate(snap).front();
    f.solid_fraction    = pf.solid_fraction;
    f.shear_rate        = pf.velocity_gradient(0, 2);
    // Compressive-positive σ, τ = −σ_xz (dem_chute's convention).
    f.friction         = -pf.stress()(0, 2) / pf.pressure();
    f.profile_pressure = pf.pressure();
    const auto &p      = system.particles();
    double      m_above = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.moving(i) && p.x[i].z() > layout.anchor_height)
        m_above += p.mass[i];
    f.overburden = m_above * layout.gravity_normal / (layout.length * layout.width);
    return f;
  }

  ChuteIntruderFrame ChuteProbes::at_intruder(const dem::DemSystem &system, std::size_t intruder) const
  {
    ChuteIntruderFrame      f;
    f.position              = system.particles().x[intruder];
    const cg::Snapshot      snap = calibration::dem_snapshot(system);
    const cg::CoarseGrainer cP(heaviside(w_P), cg::EvaluationSet::at_points({f.position}));
    const cg::CoarseGrainer cT(heaviside(w_T), cg::EvaluationSet::at_points({f.position}));
    f.pressure    = cP.evaluate(snap).front().pressure();
    f.temperature = cT.evaluate(snap).front().temperature;
    return f;
  }

  void ChuteLiftSamples::add(const ChuteReferenceFrame &f)
  {
    P0.push_back(f.pressure);
    T0.push_back(f.temperature);
    solid_fraction.push_back(f.solid_fraction);
    shear_rate.push_back(f.shear_rate);
    friction.push_back(f.friction);
    profile_pressure.push_back(f.profile_pressure);
    overburden.push_back(f.overburden);
  }

  void ChuteLiftSamples::add(const ChuteIntruderFrame &f)
  {
    P1.push_back(f.pressure);
    T1.push_back(f.temperature);
  }

  ChuteLift chute_lift(const ChuteLiftSamples &samples, const ChuteLiftSetting &setting)
  {
    const double d = setting.particle_diameter, rho_p = setting.particle_density, g_y = setting.gravity_normal;
    const double d_I = setting.size_ratio * d, rho_I = setting.density_ratio * rho_p;
    const double V_I = M_PI / 6.0 * d_I * d_I * d_I, k_s = setting.stiffness;
    const auto   window_mean = [&](const std::vector<double> &y) {
      return calibration::batch_means(y, 0, y.size(), setting.sub_windows);
    };
    ChuteLift r;
    r.weight                         = rho_I * g_y * V_I;
    r.extension                      = window_mean(samples.extension);
    r.spring_force                   = -k_s * r.extension.mean;
    r.spring_force_standard_error    = k_s * r.extension.standard_error;
    r.lift                           = -r.spring_force + r.weight; // −(F_s + F_g), F_g = −m_I g_y
    r.lift_normalised                = r.lift / r.weight;
    r.lift_normalised_standard_error = r.spring_force_standard_error / r.weight;
    r.lift_over_bed_weight           = r.lift / (rho_p * g_y * V_I);

    r.P0 = window_mean(samples.P0), r.T0 = window_mean(samples.T0);
    r.P1 = window_mean(samples.P1), r.T1 = window_mean(samples.T1);
    r.perturbation = thermal_perturbation({r.P0.mean, r.T0.mean}, {r.P1.mean, r.T1.mean});
    // Errors of the ratios, the two windows independent.
    const auto ratio_error = [](const calibration::BatchMeans &x1, const calibration::BatchMeans &x0) {
      return std::hypot(x1.standard_error / x0.mean, x1.mean * x0.standard_error / (x0.mean * x0.mean));
    };
    r.pressure_change_standard_error    = ratio_error(r.P1, r.P0);
    r.temperature_change_standard_error = ratio_error(r.T1, r.T0);

    r.overburden     = analysis::mean(samples.overburden);
    r.solid_fraction = analysis::mean(samples.solid_fraction);
    r.shear_rate     = analysis::mean(samples.shear_rate);
    r.friction       = analysis::mean(samples.friction);
    Bed bed;
    bed.solid_fraction    = r.solid_fraction;
    bed.particle_density  = rho_p;
    bed.particle_diameter = d;
    bed.gravity           = g_y;
    const Intruder   sphere{d_I, rho_I};
    const ShearState flow{inertial_number(bed, r.shear_rate, analysis::mean(samples.profile_pressure)), r.friction,
                          r.shear_rate};
    r.inertial_number         = flow.inertial_number;
    r.lift_model              = normalised_thermal_lift(r.perturbation, setting.density_ratio);
    r.lift_jing               = jing_lift(bed, sphere) / r.weight;
    r.lift_classic_archimedes = classic_archimedean_buoyancy(bed, sphere) / r.weight;
    r.neutral_density_ratio   = neutral_density_ratio(r.perturbation);
    if (setting.size_ratio >= 1.0)
      {
        const double phi_I              = intruder_solid_fraction(bed, sphere, SolidFractionFit::sheared());
        r.intruder_solid_fraction_fit   = phi_I;
        r.lift_van_der_vaart            = van_der_vaart_lift(bed, sphere, flow, phi_I) / r.weight;
        r.lift_van_der_vaart_thesis_fit = van_der_vaart_lift(bed, sphere, flow, phi_I, SaffmanFit::thesis()) / r.weight;
      }
    return r;
  }
} // namespace granular::segregation
