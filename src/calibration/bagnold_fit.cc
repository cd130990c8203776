#include <granular/calibration/bagnold_fit.h>
#include <granular/calibration/levenberg_marquardt.h>

#include <algorithm>
#include <cmath>

namespace granular::calibration
{
  double bagnold_shape(double z, double z_base, double depth)
  {
    return 1.0 - std::pow(std::max(0.0, 1.0 - (z - z_base) / depth), 1.5);
  }

  BagnoldFit fit_bagnold_profile(const std::vector<double> &z, const std::vector<double> &u, double z_base,
                                 double depth, double z_lo, double z_hi)
  {
    std::vector<double> zf, uf;
    for (std::size_t k = 0; k < z.size() && k < u.size(); ++k)
      if (z[k] >= z_lo && z[k] <= z_hi)
        {
          zf.push_back(z[k]);
          uf.push_back(u[k]);
        }
    BagnoldFit result;
    result.n_points = zf.size();
    if (zf.size() < 4)
      {
        result.reason = "fewer than 4 points in the fit window";
        return result;
      }
    auto shape = [&](double zz) { return bagnold_shape(zz, z_base, depth); };
    const LevenbergMarquardtResult fit = levenberg_marquardt(
      [&](const Eigen::VectorXd &q, Eigen::VectorXd &r, Eigen::MatrixXd &J) {
        r.resize(long(zf.size()));
        J.resize(long(zf.size()), 2);
        for (std::size_t k = 0; k < zf.size(); ++k)
          {
            const double s = shape(zf[k]);
            r[long(k)]     = q[0] + q[1] * s - uf[k];
            J(long(k), 0)  = 1.0;
            J(long(k), 1)  = s;
          }
      },
      Eigen::Vector2d(0.0, *std::max_element(uf.begin(), uf.end())));
    result.converged = fit.converged;
    result.reason    = fit.reason;
    if (!fit.converged)
      return result;
    result.slip             = fit.parameters[0];
    result.amplitude        = fit.parameters[1];
    result.surface_velocity = result.slip + result.amplitude;
    for (std::size_t k = 0; k < zf.size(); ++k)
      result.residual_max =
        std::max(result.residual_max, std::abs(result.slip + result.amplitude * shape(zf[k]) - uf[k]));
    result.residual_rms = std::sqrt(fit.chi2 / double(zf.size()));
    return result;
  }

  double bagnold_inertial_number(double amplitude, double d, double phi, double g, double theta, double depth)
  {
    return 1.5 * amplitude * d / (std::sqrt(phi * g * std::cos(theta)) * std::pow(depth, 1.5));
  }
} // namespace granular::calibration
