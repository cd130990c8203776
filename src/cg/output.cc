#include <granular/cg/output.h>
#include <granular/io/atomic_file.h>

namespace granular::cg
{
  namespace
  {
    /// Coordinate columns: only the resolved axis for a profile.
    std::vector<int> coordinate_axes(const CoarseGrainer &cg)
    {
      const EvaluationSet &s = cg.evaluation_set();
      if (s.resolution == Resolution::profile)
        return {s.axis};
      std::vector<int> axes;
      for (int a = 0; a < cg.options().dimension; ++a)
        axes.push_back(a);
      return axes;
    }

    std::vector<std::string> coordinate_names(const CoarseGrainer &cg)
    {
      std::vector<std::string> names;
      for (int a : coordinate_axes(cg))
        names.push_back(std::string(1, "xyz"[a]) + "_m");
      return names;
    }

    std::vector<double> coordinates(const CoarseGrainer &cg, std::size_t k)
    {
      std::vector<double> row;
      for (int a : coordinate_axes(cg))
        row.push_back(cg.evaluation_set().points[k][a]);
      return row;
    }

    void write_companion(const std::filesystem::path &csv, const io::Json &meta)
    {
      std::filesystem::path json = csv;
      json.replace_extension(".json");
      io::write_file_atomically(json, meta.dump(2) + "\n");
    }
  } // namespace

  io::Table fields_table(const CoarseGrainer &cg, const std::vector<Fields> &fields)
  {
    std::vector<std::string> names = coordinate_names(cg);
    const CoarseGrainingOptions &o = cg.options();
    for (const std::string &n : field_names(o.dimension, o.velocity_gradient, o.species_types))
      names.push_back(n);
    io::Table t(names);
    for (std::size_t k = 0; k < fields.size(); ++k)
      {
        std::vector<double> row = coordinates(cg, k);
        for (double v : flatten(fields[k], o.dimension, o.velocity_gradient, o.species_types))
          row.push_back(v);
        t.add_row(row);
      }
    return t;
  }

  io::Table fields_table(const CoarseGrainer &cg, const TimeAverage &average)
  {
    std::vector<std::string> names = coordinate_names(cg);
    for (const std::string &n : average.names())
      names.push_back(n);
    for (const std::string &n : average.names())
      names.push_back(n + "_std");
    io::Table         t(names);
    const std::size_t nf = average.names().size();
    for (std::size_t k = 0; k < average.n_points(); ++k)
      {
        std::vector<double> row = coordinates(cg, k);
        for (std::size_t j = 0; j < nf; ++j)
          row.push_back(average.mean(k, j));
        for (std::size_t j = 0; j < nf; ++j)
          row.push_back(average.standard_deviation(k, j));
        t.add_row(row);
      }
    return t;
  }

  io::Json metadata(const CoarseGrainer &cg, const io::Json &extra)
  {
    io::Json m             = io::Json::object();
    m["kernel"]            = cg.kernel_name();
    if (cg.evaluation_set().resolution != Resolution::box) // the box uses no kernel
      {
        m["width_m"]  = cg.options().width;
        m["cutoff_m"] = cg.kernel().cutoff();
      }
    m["dimension"]         = cg.options().dimension;
    m["mode"]              = cg.evaluation_set().mode_name();
    m["sign_convention"]   = "compressive positive";
    m["quadrature_points"] = cg.options().quadrature_points;
    m["velocity_gradient"] = cg.options().velocity_gradient;
    const EvaluationSet &s = cg.evaluation_set();
    if (s.resolution == Resolution::box)
      {
        m["box_lo_m"] = std::vector<double>{s.box_lo[0], s.box_lo[1], s.box_lo[2]};
        m["box_hi_m"] = std::vector<double>{s.box_hi[0], s.box_hi[1], s.box_hi[2]};
      }
    for (const auto &[key, value] : extra.members())
      m[key] = value;
    return m;
  }

  void write_fields(const std::filesystem::path &csv, const CoarseGrainer &cg,
                    const std::vector<Fields> &fields, double time)
  {
    fields_table(cg, fields).write_csv(csv);
    io::Json extra    = io::Json::object();
    extra["n_samples"] = 1;
    extra["time_s"]    = time;
    write_companion(csv, metadata(cg, extra));
  }

  void write_fields(const std::filesystem::path &csv, const CoarseGrainer &cg,
                    const TimeAverage &average)
  {
    fields_table(cg, average).write_csv(csv);
    io::Json extra          = io::Json::object();
    extra["n_samples"]      = static_cast<unsigned long>(average.n_samples());
    extra["first_time_s"]   = average.first_time();
    extra["last_time_s"]    = average.last_time();
    extra["std_definition"] = "sample standard deviation over snapshots (n - 1)";
    write_companion(csv, metadata(cg, extra));
  }
} // namespace granular::cg
