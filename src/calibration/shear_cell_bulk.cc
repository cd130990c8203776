#include <granular/analysis/linear_fit.h>
#include <granular/calibration/dem_snapshot.h>
#include <granular/calibration/shear_cell_bulk.h>
#include <granular/cg/coarse_grainer.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace granular::calibration
{
  BulkState coarse_grain_bulk(const dem::DemSystem &sys, double z_lo, double z_hi, double width)
  {
    const int n = std::max(4, int(std::ceil((z_hi - z_lo) / (0.5 * width))) + 1);
    cg::CoarseGrainingOptions o;
    o.kernel = cg::KernelType::gaussian;
    o.width  = width;
    const cg::CoarseGrainer grainer(o, cg::EvaluationSet::profile(2, z_lo, z_hi, n));
    const auto              fields = grainer.evaluate(dem_snapshot(sys));
    const auto             &z      = grainer.evaluation_set().points;
    BulkState               b;
    std::vector<double>     zs, us;
    for (std::size_t k = 0; k < fields.size(); ++k)
      {
        const Eigen::Matrix3d s = fields[k].stress();
        b.tau += -0.5 * (s(0, 2) + s(2, 0));
        b.pressure += fields[k].pressure(3);
        b.phi += fields[k].solid_fraction;
        zs.push_back(z[k].z());
        us.push_back(fields[k].velocity.x());
      }
    const double m = double(fields.size());
    b.tau /= m;
    b.pressure /= m;
    b.phi /= m;
    // A non-finite velocity is left to the caller's check of tau and P.
    b.shear_rate = std::all_of(us.begin(), us.end(), [](double u) { return std::isfinite(u); })
                     ? analysis::fit_line(zs, us).slope
                     : std::numeric_limits<double>::quiet_NaN();
    return b;
  }
} // namespace granular::calibration
