// Scene-side checkpoint contents (scene_checkpoint.h).
#include "scene_checkpoint.h"

#include <granular/core/errors.h>
#include <granular/core/parameter_file.h>
#include <granular/io/json.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <sstream>

namespace granular::scene_checkpoint
{
  /// Every entry as "Section/Entry = value" lines, without the resumable ones.
  std::map<std::string, std::string> result_parameters(const dealii::ParameterHandler &prm,
                                                       const std::vector<std::string>  &resumable)
  {
    std::map<std::string, std::string> out;
    auto visit = [&](auto &&self, const io::Json &node, const std::string &path) -> void {
      for (const auto &[name, child] : node.members())
        if (child.type() == io::Json::Type::object)
          self(self, child, path + name + "/");
        else
          out[path + name] = child.type() == io::Json::Type::string ? child.as_string() : child.dump();
    };
    visit(visit, io::Json::parse(parameters_as_json(prm)), "");
    for (const std::string &entry : resumable)
      out.erase(entry);
    return out;
  }

  std::string as_lines(const std::map<std::string, std::string> &entries)
  {
    std::string text;
    for (const auto &[entry, value] : entries)
      text += entry + " = " + value + "\n";
    return text;
  }

  std::map<std::string, std::string> from_lines(const std::string &text)
  {
    std::map<std::string, std::string> entries;
    std::istringstream                 in(text);
    std::string                        line;
    while (std::getline(in, line))
      if (const auto eq = line.find(" = "); eq != std::string::npos)
        entries[line.substr(0, eq)] = line.substr(eq + 3);
    return entries;
  }

  /// A table as exact text (hexadecimal floats), for the checkpoint.
  std::string exact_text(const io::Table &table)
  {
    std::ostringstream out;
    out << std::hexfloat;
    for (std::size_t c = 0; c < table.n_columns(); ++c)
      out << (c ? "," : "") << table.column_names()[c];
    out << "\n";
    for (std::size_t i = 0; i < table.n_rows(); ++i)
      for (std::size_t c = 0; c < table.n_columns(); ++c)
        out << table.at(i, c) << (c + 1 < table.n_columns() ? "," : "\n");
    return out.str();
  }

  /// The rows of exact_text() into `table` (same columns); InputError
  /// naming `file` if the text is not such a table.
  void read_exact_text(const std::string &text, io::Table &table, const std::filesystem::path &file)
  {
    std::istringstream in(text);
    std::string        line;
    std::string        header;
    for (std::size_t c = 0; c < table.n_columns(); ++c)
      header += (c ? "," : "") + table.column_names()[c];
    if (!std::getline(in, line) || line != header)
      throw InputError("Resume from checkpoint: " + file.string() + ": the header is not '" + header + "'");
    while (std::getline(in, line))
      {
        std::vector<double> row;
        std::istringstream  cells(line);
        std::string         cell;
        while (std::getline(cells, cell, ','))
          {
            errno          = 0;
            char        *end = nullptr;
            const double v   = std::strtod(cell.c_str(), &end);
            if (cell.empty() || *end != '\0' || errno == ERANGE)
              throw InputError("Resume from checkpoint: " + file.string() + ": '" + cell.substr(0, 40) +
                               "' is not a number");
            row.push_back(v);
          }
        if (row.size() != table.n_columns())
          throw InputError("Resume from checkpoint: " + file.string() + ": a row of " +
                           std::to_string(row.size()) + " values, not " + std::to_string(table.n_columns()));
        table.add_row(row);
      }
  }

  void require_same_parameters(const std::map<std::string, std::string> &now, const std::string &then,
                               const std::filesystem::path &file, const std::vector<std::string> &resumable)
  {
    // Values are compared as typed, numbers by value ("0.05" = "5e-2").
    const auto same = [](const std::string &a, const std::string &b) {
      char        *end_a = nullptr, *end_b = nullptr;
      const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
      return a == b || (!a.empty() && !b.empty() && *end_a == '\0' && *end_b == '\0' && x == y);
    };
    const auto  then_entries = from_lines(then);
    std::string changed;
    for (const auto &[entry, value] : now)
      if (then_entries.count(entry) == 0 || !same(then_entries.at(entry), value))
        changed += "\n  " + entry + " = " + value + " (checkpoint: " +
                   (then_entries.count(entry) ? then_entries.at(entry) : std::string("not set")) + ")";
    // An entry a resume may change is skipped even when the checkpoint lists
    // it (written before the entry became one that may change).
    const auto may_change = [&](const std::string &entry) {
      return std::find(resumable.begin(), resumable.end(), entry) != resumable.end();
    };
    for (const auto &[entry, value] : then_entries)
      if (now.count(entry) == 0 && !may_change(entry))
        changed += "\n  " + entry + " (checkpoint: " + value + ") is not an entry of this run";
    if (!changed.empty())
      {
        std::string allowed;
        for (const std::string &entry : resumable)
          allowed += (allowed.empty() ? "" : ", ") + entry;
        throw InputError("Resume from checkpoint: " + file.string() +
                         ": the checkpoint was written with other values of entries that change the "
                         "result:" + changed + "\nOnly " + allowed + " may differ on resume.");
      }
  }
} // namespace granular::scene_checkpoint
