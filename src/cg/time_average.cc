#include <granular/cg/time_average.h>
#include <granular/core/errors.h>

#include <cmath>

namespace granular::cg
{
  TimeAverage::TimeAverage(std::size_t n_points, int dimension, bool gradient,
                           std::vector<int> species_types)
    : points(n_points)
    , dim(dimension)
    , with_gradient(gradient)
    , species(std::move(species_types))
    , column_names(field_names(dimension, gradient, species))
    , m(n_points, std::vector<double>(column_names.size(), 0.0))
    , m2(m)
  {}

  void TimeAverage::add(const std::vector<Fields> &fields, double time)
  {
    if (fields.size() != points)
      throw std::logic_error("TimeAverage::add: " + std::to_string(fields.size()) +
                             " points for an average over " + std::to_string(points));
    if (n == 0)
      t_first = time;
    t_last = time;
    ++n;
    for (std::size_t k = 0; k < points; ++k)
      {
        const std::vector<double> v = flatten(fields[k], dim, with_gradient, species);
        for (std::size_t j = 0; j < v.size(); ++j)
          {
            const double delta = v[j] - m[k][j];
            m[k][j] += delta / n;
            m2[k][j] += delta * (v[j] - m[k][j]);
          }
      }
  }

  double TimeAverage::mean(std::size_t point, std::size_t column) const
  {
    return m.at(point).at(column);
  }

  double TimeAverage::standard_deviation(std::size_t point, std::size_t column) const
  {
    if (n < 2)
      return 0.0;
    // Welford's m2 can go a hair below zero by round-off for constant data.
    return std::sqrt(std::max(0.0, m2.at(point).at(column)) / (n - 1));
  }

  std::size_t TimeAverage::column(const std::string &name) const
  {
    for (std::size_t j = 0; j < column_names.size(); ++j)
      if (column_names[j] == name)
        return j;
    throw InputError("no coarse-grained field '" + name + "'");
  }

  TimeAverage time_average(const CoarseGrainer &cg, const std::vector<Snapshot> &snapshots,
                           double t_begin, double t_end)
  {
    TimeAverage avg(cg.evaluation_set().size(), cg.options().dimension,
                    cg.options().velocity_gradient, cg.options().species_types);
    for (const Snapshot &s : snapshots)
      if (s.time >= t_begin && s.time <= t_end)
        avg.add(cg.evaluate(s), s.time);
    if (avg.n_samples() == 0)
      throw InputError("time average: no snapshot between t = " + std::to_string(t_begin) +
                       " s and " + std::to_string(t_end) + " s (" +
                       std::to_string(snapshots.size()) + " snapshots given)");
    return avg;
  }
} // namespace granular::cg
