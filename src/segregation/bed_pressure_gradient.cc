#include <granular/calibration/dem_snapshot.h>
#include <granular/cg/coarse_grainer.h>
#include <granular/core/errors.h>
#include <granular/dem/vibrated_box.h>
#include <granular/segregation/bed_pressure_gradient.h>

#include <cmath>
#include <string>
#include <vector>

namespace granular::segregation
{
  namespace
  {
    void check(const BedPressureGradientOptions &o)
    {
      const auto bad = [](const std::string &what) { throw InputError("pressure gradient: " + what); };
      if (!(o.kernel_width > 0) || !std::isfinite(o.kernel_width))
        bad("kernel width " + std::to_string(o.kernel_width) + " m: must be > 0");
      if (!(o.upper > o.lower) || !std::isfinite(o.lower) || !std::isfinite(o.upper))
        bad("band [" + std::to_string(o.lower) + ", " + std::to_string(o.upper) + "] m: needs lower < upper");
      if (!(o.spacing > 0) || !(o.spacing <= o.upper - o.lower))
        bad("spacing " + std::to_string(o.spacing) + " m: must be > 0 and at most the band's width");
    }
  } // namespace

  analysis::LineFit pressure_profile_fit(const cg::Snapshot &snapshot, const BedPressureGradientOptions &o)
  {
    check(o);
    const int           n = int(std::floor((o.upper - o.lower) / o.spacing + 1e-9)) + 1;
    std::vector<double> z(std::size_t(n), 0.0), P;
    for (int k = 0; k < n; ++k)
      z[std::size_t(k)] = o.lower + o.spacing * k;
    cg::CoarseGrainingOptions go;
    go.kernel = cg::KernelType::gaussian;
    go.width  = o.kernel_width;
    const cg::CoarseGrainer cg(go, cg::EvaluationSet::profile_at(2, z));
    for (const cg::Fields &f : cg.evaluate(snapshot))
      P.push_back(f.pressure());
    return analysis::fit_line(z, P);
  }

  analysis::LineFit pressure_profile_fit(const dem::DemSystem &system, const BedPressureGradientOptions &o)
  {
    cg::Snapshot       snap  = calibration::dem_snapshot(system);
    const dem::AxisBox walls = dem::wall_bounds(system, system.time(), snap.box.lo, snap.box.hi);
    for (int a = 0; a < 2; ++a)
      snap.box.lo[a] = walls.lo[a], snap.box.hi[a] = walls.hi[a];
    return pressure_profile_fit(snap, o);
  }
} // namespace granular::segregation
