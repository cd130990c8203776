// Access and validation of GridField.
#include <granular/analysis/argument_check.h>
#include <granular/analysis/grid_field.h>

#include <cmath>
#include <string>

namespace granular::analysis
{
  double GridField::at(std::size_t i, std::size_t j) const
  {
    if (i >= nx)
      reject_argument("GridField::at", "column index i", static_cast<double>(i),
                      ("[0, " + std::to_string(nx) + ")").c_str());
    if (j >= nz)
      reject_argument("GridField::at", "row index j", static_cast<double>(j),
                      ("[0, " + std::to_string(nz) + ")").c_str());
    return values[j * nx + i];
  }

  void GridField::validate(const char *context) const
  {
    if (nx < 1)
      reject_argument(context, "grid field nx", 0, "[1, inf)");
    if (nz < 1)
      reject_argument(context, "grid field nz", 0, "[1, inf)");
    if (!(dx > 0) || !std::isfinite(dx))
      reject_argument(context, "grid field dx", dx, "(0, inf) m");
    if (!(dz > 0) || !std::isfinite(dz))
      reject_argument(context, "grid field dz", dz, "(0, inf) m");
    if (!std::isfinite(x0))
      reject_argument(context, "grid field x0", x0, "(-inf, inf) m");
    if (!std::isfinite(z0))
      reject_argument(context, "grid field z0", z0, "(-inf, inf) m");
    if (values.size() != nx * nz)
      reject_input(context, "grid field has " + std::to_string(values.size()) +
                              " values, nx nz = " + std::to_string(nx * nz) + " expected");
  }
} // namespace granular::analysis
