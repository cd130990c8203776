// Parsing and checking of per-boundary velocity conditions (no deal.II).
#include <granular/continuum/boundary_conditions.h>
#include <granular/core/errors.h>

#include <sstream>

namespace granular::continuum
{
  namespace
  {
    const std::pair<BoundaryKind, const char *> kind_names[] = {
      {BoundaryKind::no_slip, "no slip"},
      {BoundaryKind::free_slip, "free slip"},
      {BoundaryKind::velocity, "velocity"},
      {BoundaryKind::periodic, "periodic"},
      {BoundaryKind::traction_free, "traction free"}};

    std::string trim(const std::string &s)
    {
      const auto b = s.find_first_not_of(" \t");
      const auto e = s.find_last_not_of(" \t");
      return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    }

    std::string allowed_kinds()
    {
      std::string out;
      for (const auto &[kind, name] : kind_names)
        out += (out.empty() ? "" : ", ") + std::string(name);
      return out;
    }

    // One "id: keyword [components]" item.
    std::pair<unsigned int, BoundaryCondition> parse_item(const std::string &item,
                                                          unsigned int       dim,
                                                          const std::string &entry)
    {
      const auto colon = item.find(':');
      const std::string where = "\"" + entry + "\" item \"" + trim(item) + "\": ";
      if (colon == std::string::npos)
        throw InputError(where + "expected \"<boundary id>: <condition>\"");
      unsigned int id = 0;
      try
        {
          std::size_t used = 0;
          id = static_cast<unsigned int>(std::stoul(trim(item.substr(0, colon)), &used));
          if (used != trim(item.substr(0, colon)).size())
            throw std::invalid_argument("id");
        }
      catch (const std::exception &)
        {
          throw InputError(where + "the boundary id must be an integer in 0.." + std::to_string(2 * dim - 1));
        }
      const std::string rest = trim(item.substr(colon + 1));
      for (const auto &[kind, name] : kind_names)
        if (rest.rfind(name, 0) == 0)
          {
            BoundaryCondition bc{kind, {}};
            std::istringstream values(rest.substr(std::string(name).size()));
            double v;
            while (values >> v)
              bc.velocity.push_back(v);
            if (!values.eof())
              throw InputError(where + "velocity components must be numbers [m/s]");
            if ((kind == BoundaryKind::velocity) != !bc.velocity.empty() ||
                (kind == BoundaryKind::velocity && bc.velocity.size() != dim))
              throw InputError(where + "\"velocity\" needs exactly " + std::to_string(dim) +
                               " components [m/s]; other conditions take none");
            return {id, bc};
          }
      throw InputError(where + "unknown condition; allowed: " + allowed_kinds());
    }
  } // namespace

  std::string to_string(BoundaryKind kind)
  {
    for (const auto &[k, name] : kind_names)
      if (k == kind)
        return name;
    return "unknown";
  }

  BoundaryConditions parse_boundary_conditions(const std::string &text,
                                               unsigned int       dim,
                                               const std::string &entry)
  {
    BoundaryConditions bcs;
    std::istringstream items(text);
    std::string        item;
    while (std::getline(items, item, ','))
      {
        if (trim(item).empty())
          continue;
        const auto [id, bc] = parse_item(item, dim, entry);
        if (!bcs.emplace(id, bc).second)
          throw InputError("\"" + entry + "\": boundary id " + std::to_string(id) + " given twice");
      }
    try
      {
        validate_boundary_conditions(bcs, dim);
      }
    catch (const InputError &e)
      {
        throw InputError("\"" + entry + "\": " + e.what());
      }
    return bcs;
  }

  void validate_boundary_conditions(const BoundaryConditions &bcs, unsigned int dim)
  {
    for (const auto &[id, bc] : bcs)
      {
        if (id >= 2 * dim)
          throw InputError("boundary id " + std::to_string(id) + " out of range 0.." +
                           std::to_string(2 * dim - 1) + " (box faces)");
        if (bc.kind == BoundaryKind::velocity && bc.velocity.size() != dim)
          throw InputError("boundary " + std::to_string(id) + ": velocity needs " +
                           std::to_string(dim) + " components");
      }
    for (unsigned int id = 0; id < 2 * dim; ++id)
      if (bcs.count(id) == 0)
        throw InputError("no condition for boundary id " + std::to_string(id) +
                         " (every box face 0.." + std::to_string(2 * dim - 1) + " needs one)");
    for (unsigned int k = 0; k < dim; ++k)
      if ((bcs.at(2 * k).kind == BoundaryKind::periodic) != (bcs.at(2 * k + 1).kind == BoundaryKind::periodic))
        throw InputError("boundary ids " + std::to_string(2 * k) + " and " + std::to_string(2 * k + 1) +
                         ": periodic must be set on both faces of a pair or on neither");
  }
} // namespace granular::continuum
