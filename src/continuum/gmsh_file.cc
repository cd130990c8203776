// Validation of a Gmsh 2.2 ASCII mesh before deal.II reads it (no deal.II).
#include <granular/continuum/gmsh_file.h>
#include <granular/core/errors.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace granular::continuum
{
  namespace
  {
    using Point = std::array<double, 3>;

    /// Reads the file line by line and words every complaint the same way.
    class Reader
    {
    public:
      explicit Reader(const std::filesystem::path &file)
        : file(file)
        , in(file)
      {
        if (!in)
          fail("cannot be opened");
      }

      /// The next line (trailing '\r' removed); false at the end of the file.
      bool next(std::string &line)
      {
        if (!std::getline(in, line))
          return false;
        ++line_no;
        if (!line.empty() && line.back() == '\r')
          line.pop_back();
        return true;
      }

      /// The next line, which must exist (`what` says what was expected).
      std::string expect(const std::string &what)
      {
        std::string line;
        if (!next(line))
          fail("ends before " + what);
        return line;
      }

      /// The next line must close the section: `end` ("$EndNodes").
      void expect_end(const std::string &end, const std::string &after)
      {
        if (expect(end) != end)
          fail(end + " expected after " + after);
      }

      [[noreturn]] void fail(const std::string &why) const
      {
        throw InputError("mesh file '" + file.string() + "'" +
                         (line_no > 0 ? " line " + std::to_string(line_no) : std::string()) + ": " + why +
                         " (granular reads ASCII Gmsh 2.2 meshes of quadrilaterals or hexahedra; "
                         "meshes/README.md)");
      }

      long line_number() const { return line_no; }

    private:
      std::filesystem::path file;
      std::ifstream         in;
      long                  line_no = 0;
    };

    /// Every word of `line` as an integer; false if one is not.
    bool integers(const std::string &line, std::vector<long> &out)
    {
      out.clear();
      std::istringstream words(line);
      std::string        w;
      while (words >> w)
        {
          errno     = 0;
          char *end = nullptr;
          const long v = std::strtol(w.c_str(), &end, 10);
          if (*end != '\0' || errno == ERANGE)
            return false;
          out.push_back(v);
        }
      return true;
    }

    long count_line(Reader &r, const std::string &section)
    {
      std::vector<long> n;
      if (!integers(r.expect("the " + section + " count"), n) || n.size() != 1 || n[0] < 0)
        r.fail("the " + section + " count must be one non-negative integer");
      return n[0];
    }

    /// Number of nodes of the Gmsh element types granular reads, 0 otherwise.
    unsigned int nodes_of_type(long type)
    {
      switch (type)
        {
          case 15: return 1; // point
          case 1: return 2;  // line
          case 3: return 4;  // quadrilateral
          case 5: return 8;  // hexahedron
          default: return 0;
        }
    }

    std::string type_name(long type)
    {
      switch (type)
        {
          case 2: return " (triangle)";
          case 4: return " (tetrahedron)";
          case 6: return " (prism)";
          case 7: return " (pyramid)";
          case 8: return " (second-order line)";
          case 9: return " (second-order triangle)";
          case 10: return " (second-order quadrilateral)";
          default: return "";
        }
    }

    Point minus(const Point &a, const Point &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

    /// The Jacobian determinant of the cell's multilinear map at each corner
    /// (Gmsh node order: counter-clockwise quadrilateral; hexahedron bottom
    /// face 0-3 counter-clockwise, top face 4-7 above it), scaled by the
    /// longest edge to the power dim.
    std::vector<double> corner_jacobians(const std::vector<Point> &p, unsigned int dim)
    {
      std::vector<double> det;
      double              h = 0;
      if (dim == 2)
        {
          for (unsigned int i = 0; i < 4; ++i)
            {
              const Point a = minus(p[(i + 1) % 4], p[i]), b = minus(p[(i + 3) % 4], p[i]);
              det.push_back(a[0] * b[1] - a[1] * b[0]);
              h = std::max(h, std::hypot(a[0], a[1]));
            }
        }
      else
        {
          static const unsigned int nb[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                                {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
          for (unsigned int i = 0; i < 8; ++i)
            {
              const Point a = minus(p[nb[i][0]], p[i]), b = minus(p[nb[i][1]], p[i]),
                          c = minus(p[nb[i][2]], p[i]);
              det.push_back(a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                            a[2] * (b[0] * c[1] - b[1] * c[0]));
              for (const Point &e : {a, b, c})
                h = std::max(h, std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]));
            }
        }
      for (double &d : det)
        d /= std::pow(h, dim);
      return det;
    }
  } // namespace

  void check_gmsh_file(const std::filesystem::path &file, const unsigned int dim)
  {
    if (!std::filesystem::is_regular_file(file))
      throw InputError("mesh file '" + file.string() + "' is not a regular file");
    Reader            r(file);
    // In 3D quadrilaterals are boundary faces; in 2D a hexahedron is wrong.
    const long        cell_type = dim == 2 ? 3 : 5, wrong_cell_type = dim == 2 ? 5 : -1;
    bool              format = false, nodes_seen = false, elements_seen = false;
    std::unordered_map<long, Point> nodes;
    struct Cell
    {
      long              id, line;
      std::vector<long> nodes;
    };
    std::vector<Cell> cells;
    std::string       line;
    std::vector<long> words;
    while (r.next(line))
      {
        if (line.empty())
          continue;
        if (line == "$MeshFormat")
          {
            std::istringstream head(r.expect("the format line"));
            std::string        version;
            int                file_type = -1;
            if (!(head >> version >> file_type) || version.rfind("2.", 0) != 0 || file_type != 0)
              r.fail("format '" + version + " " + std::to_string(file_type) +
                     "' is not Gmsh 2.x ASCII (version 2.2, file-type 0)");
            r.expect_end("$EndMeshFormat", "the format line");
            format = true;
          }
        else if (line == "$Nodes")
          {
            if (!format)
              r.fail("$Nodes before $MeshFormat");
            const long n = count_line(r, "node");
            for (long i = 0; i < n; ++i)
              {
                std::istringstream node(r.expect("node " + std::to_string(i + 1) + " of " + std::to_string(n)));
                long               id = 0;
                Point              x{};
                std::string        rest;
                if (!(node >> id >> x[0] >> x[1] >> x[2]) || (node >> rest) || id < 1 ||
                    !std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
                  r.fail("a node line must be 'id x y z' with a positive id and finite coordinates");
                if (!nodes.emplace(id, x).second)
                  r.fail("node id " + std::to_string(id) + " is declared twice");
              }
            r.expect_end("$EndNodes", std::to_string(n) + " nodes (the count announced)");
            nodes_seen = true;
          }
        else if (line == "$Elements")
          {
            if (!nodes_seen)
              r.fail("$Elements before $Nodes");
            const long n = count_line(r, "element");
            for (long i = 0; i < n; ++i)
              {
                if (!integers(r.expect("element " + std::to_string(i + 1) + " of " + std::to_string(n)), words) ||
                    words.size() < 3)
                  r.fail("an element line must be integers 'id type n_tags tags... nodes...'");
                const long id = words[0], type = words[1], n_tags = words[2];
                const unsigned int n_nodes = nodes_of_type(type);
                if (n_nodes == 0 || type == wrong_cell_type)
                  r.fail("element " + std::to_string(id) + " is of Gmsh type " + std::to_string(type) +
                         type_name(type) + "; a " + std::to_string(dim) +
                         "D mesh may hold points (15), lines (1)" +
                         (dim == 2 ? " and quadrilaterals (3)" : ", quadrilaterals (3) and hexahedra (5)"));
                if (n_tags < 0 || n_tags > 64)
                  r.fail("element " + std::to_string(id) + " has " + std::to_string(n_tags) +
                         " tags; the count must be in 0..64");
                if (words.size() != std::size_t(3 + n_tags + n_nodes))
                  r.fail("element " + std::to_string(id) + " of type " + std::to_string(type) + " with " +
                         std::to_string(n_tags) + " tags needs " + std::to_string(3 + n_tags + n_nodes) +
                         " numbers, the line has " + std::to_string(words.size()));
                std::vector<long> element_nodes(words.begin() + 3 + n_tags, words.end());
                for (const long v : element_nodes)
                  if (nodes.count(v) == 0)
                    r.fail("element " + std::to_string(id) + " uses node " + std::to_string(v) +
                           ", which $Nodes does not declare");
                if (type == cell_type)
                  cells.push_back({id, r.line_number(), std::move(element_nodes)});
              }
            r.expect_end("$EndElements", std::to_string(n) + " elements (the count announced)");
            elements_seen = true;
          }
        else if (line[0] == '$') // another section ($PhysicalNames...): skipped
          {
            const std::string end = "$End" + line.substr(1);
            while (r.expect(end) != end)
              {
              }
          }
        else
          r.fail("unexpected text '" + line.substr(0, 40) + "' outside a section");
      }
    if (!elements_seen)
      r.fail("no $Nodes and $Elements sections");
    if (cells.empty())
      r.fail(std::string("no ") + (dim == 2 ? "quadrilateral" : "hexahedron") + " cells");

    // Untangled: one strict sign of the corner Jacobians, shared by all
    // cells (the sign most corners have; 0 counts as wrong).
    std::vector<std::vector<int>> signs;
    long                          balance = 0;
    for (const Cell &c : cells)
      {
        std::vector<Point> p;
        for (const long v : c.nodes)
          p.push_back(nodes.at(v));
        signs.emplace_back();
        for (const double det : corner_jacobians(p, dim))
          {
            signs.back().push_back(det > 1e-12 ? 1 : det < -1e-12 ? -1 : 0);
            balance += signs.back().back();
          }
      }
    const int orientation = balance >= 0 ? 1 : -1;
    for (std::size_t i = 0; i < cells.size(); ++i)
      for (std::size_t k = 0; k < signs[i].size(); ++k)
        if (signs[i][k] != orientation)
          throw InputError("mesh file '" + file.string() + "' line " + std::to_string(cells[i].line) +
                           ": cell " + std::to_string(cells[i].id) + " is tangled at its corner node " +
                           std::to_string(cells[i].nodes[k]) + " (the Jacobian there is " +
                           (signs[i][k] == 0 ? "zero" : "of the opposite sign to the other cells'") +
                           "): a node lies on or across an edge of the cell; the mesh must be remade");
  }
} // namespace granular::continuum
