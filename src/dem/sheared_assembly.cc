#include <granular/dem/sheared_assembly.h>

#include <cmath>
#include <random>

namespace granular::dem
{
  DemSystem sheared_assembly(double rate, unsigned threads, double &L, bool ramp)
  {
    const double a = 5.6e-3 * std::sqrt(2.0); // cubic cell of the FCC lattice
    L              = 4 * a;
    Domain d;
    d.hi       = Vector3::Constant(L);
    d.periodic = {{true, true, true}};
    Material mat;
    mat.restitution = 0.88;
    mat.friction    = 0.5;
    DemSystemOptions set;
    set.gravity            = Vector3::Zero();
    set.lees_edwards       = true;
    set.shear_rate         = rate;
    set.threads            = threads;
    set.time_step_fraction = 0.05;
    set.skin               = 0.5e-3;
    // k_n = 6.41e4 N/m, k_t = 2/7 k_n (SpringCoefficients defaults, Table 2.1)
    DemSystem sys(d, {mat}, SpringCoefficients{}, {"hooke", "restitution", "linear_history", "coulomb"}, set);
    std::mt19937                           rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Vector3 basis[4] = {Vector3(0, 0, 0), Vector3(0.5, 0.5, 0), Vector3(0.5, 0, 0.5),
                              Vector3(0, 0.5, 0.5)};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k)
          for (const auto &b : basis)
            {
              const Vector3 x = a * (Vector3(i + 0.25, j + 0.25, k + 0.25) + b);
              Vector3       v = 0.1 * Vector3(u(rng), u(rng), u(rng));
              if (ramp)
                v.x() += rate * (x.z() - 0.5 * L);
              sys.add_particle(0, 2.5e-3 * (1 + 0.1 * u(rng)), x, v);
            }
    return sys;
  }
} // namespace granular::dem
