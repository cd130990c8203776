#include <granular/cg/fields.h>

#include <stdexcept>

namespace granular::cg
{
  namespace
  {
    const char *axis_name = "xyz";

    double trace(const Eigen::Matrix3d &s, int dim)
    {
      double t = 0.0;
      for (int a = 0; a < dim; ++a)
        t += s(a, a);
      return t;
    }
  } // namespace

  double Fields::pressure(int dim) const { return trace(stress(), dim) / dim; }

  double Fields::contact_pressure(int dim) const { return trace(contact_stress, dim) / dim; }

  std::vector<std::string> field_names(int dim, bool gradient, const std::vector<int> &species_types)
  {
    // Per-volume units in 3D, per-area units for disks.
    const std::string per_v  = dim == 2 ? "_per_m2" : "_per_m3";
    const std::string stress = dim == 2 ? "_N_per_m" : "_Pa";
    const std::string mom    = dim == 2 ? "_kg_per_m_s" : "_kg_per_m2_s";
    std::vector<std::string> n{"n" + per_v, "rho_kg" + per_v, "phi"};
    for (int a = 0; a < dim; ++a)
      n.push_back(std::string("p") + axis_name[a] + mom);
    for (int a = 0; a < dim; ++a)
      n.push_back(std::string("u") + axis_name[a] + "_m_per_s");
    for (const std::string prefix : {"s", "cs", "ks"})
      for (int a = 0; a < dim; ++a)
        for (int b = 0; b < dim; ++b)
          n.push_back(prefix + axis_name[a] + axis_name[b] + stress);
    n.push_back("P" + stress);
    n.push_back("Pc" + stress);
    n.push_back("T_J");
    n.push_back("T_m2_per_s2");
    if (gradient)
      for (int a = 0; a < dim; ++a)
        for (int b = 0; b < dim; ++b)
          n.push_back(std::string("du") + axis_name[a] + "_d" + axis_name[b] + "_per_s");
    for (const char *prefix : {"phi_type", "fraction_type"})
      for (const int t : species_types)
        n.push_back(prefix + std::to_string(t));
    return n;
  }

  std::vector<double> flatten(const Fields &f, int dim, bool gradient,
                              const std::vector<int> &species_types)
  {
    std::vector<double> v{f.number_density, f.density, f.solid_fraction};
    for (int a = 0; a < dim; ++a)
      v.push_back(f.momentum[a]);
    for (int a = 0; a < dim; ++a)
      v.push_back(f.velocity[a]);
    const Eigen::Matrix3d total = f.stress();
    for (const Eigen::Matrix3d *s : {&total, &f.contact_stress, &f.kinetic_stress})
      for (int a = 0; a < dim; ++a)
        for (int b = 0; b < dim; ++b)
          v.push_back((*s)(a, b));
    v.push_back(f.pressure(dim));
    v.push_back(f.contact_pressure(dim));
    v.push_back(f.temperature);
    v.push_back(f.specific_temperature);
    if (gradient)
      for (int a = 0; a < dim; ++a)
        for (int b = 0; b < dim; ++b)
          v.push_back(f.velocity_gradient(a, b));
    if (f.species_solid_fraction.size() != species_types.size())
      throw std::logic_error("cg::flatten: fields with " +
                             std::to_string(f.species_solid_fraction.size()) +
                             " species for columns of " + std::to_string(species_types.size()));
    for (std::size_t k = 0; k < species_types.size(); ++k)
      v.push_back(f.species_solid_fraction[k]);
    for (std::size_t k = 0; k < species_types.size(); ++k)
      v.push_back(f.species_fraction(k));
    return v;
  }
} // namespace granular::cg
