#ifndef granular_cg_time_average_h
#define granular_cg_time_average_h

/**
 * @file
 * Time averaging of coarse-grained fields over a window of snapshots:
 * per point and per field (the columns of field_names()) the mean and the
 * sample standard deviation (n - 1 in the denominator, 0 for one sample),
 * accumulated with Welford's update so long windows lose no digits.
 */

#include <granular/cg/coarse_grainer.h>
#include <granular/cg/fields.h>

#include <limits>
#include <vector>

namespace granular::cg
{
  class TimeAverage
  {
  public:
    /// `gradient`: also average the velocity gradient; `species_types`: the
    /// per-species solid fractions (see field_names()).
    TimeAverage(std::size_t n_points, int dimension = 3, bool gradient = false,
                std::vector<int> species_types = {});

    /// Adds one snapshot's fields (one Fields per point) taken at `time`.
    void add(const std::vector<Fields> &fields, double time);

    std::size_t n_samples() const { return n; }
    std::size_t n_points() const { return points; }
    int         dimension() const { return dim; }
    double      first_time() const { return t_first; }
    double      last_time() const { return t_last; }

    /// Names of the columns; index j of mean()/standard_deviation().
    const std::vector<std::string> &names() const { return column_names; }
    double mean(std::size_t point, std::size_t column) const;
    double standard_deviation(std::size_t point, std::size_t column) const;
    /// Column index by name; throws InputError if there is none.
    std::size_t column(const std::string &name) const;

  private:
    std::size_t                      points;
    int                              dim;
    bool                             with_gradient;
    std::vector<int>                 species;
    std::size_t                      n = 0;
    double                           t_first = 0.0, t_last = 0.0;
    std::vector<std::string>         column_names;
    std::vector<std::vector<double>> m, m2; ///< running mean, sum of squared deviations
  };

  /**
   * Coarse-grains every snapshot with t_begin <= time <= t_end and averages
   * them. Throws InputError if the window holds no snapshot.
   */
  TimeAverage time_average(const CoarseGrainer &cg, const std::vector<Snapshot> &snapshots,
                           double t_begin = -std::numeric_limits<double>::infinity(),
                           double t_end   = std::numeric_limits<double>::infinity());
} // namespace granular::cg

#endif
