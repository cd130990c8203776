#include <granular/dem/snapshot_writers.h>
#include <granular/io/atomic_file.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace granular::dem
{
  namespace
  {
    // Full precision: CG and restarts read these back.
    std::ostringstream precise_stream()
    {
      std::ostringstream s;
      s << std::setprecision(17);
      return s;
    }

    template <class F>
    void data_array(std::ostringstream &s, const char *type, const char *name, int components,
                    std::size_t n, F &&value_of)
    {
      s << "        <DataArray type=\"" << type << "\" Name=\"" << name
        << "\" NumberOfComponents=\"" << components << "\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < n; ++i)
        s << "          " << value_of(i) << "\n";
      s << "        </DataArray>\n";
    }

    std::string vec(const Vector3 &v)
    {
      std::ostringstream s;
      s << std::setprecision(17) << v.x() << ' ' << v.y() << ' ' << v.z();
      return s.str();
    }
  } // namespace

  void write_vtu(const std::filesystem::path &file, const ParticleSet &p)
  {
    const std::size_t n = p.size();
    auto              s = precise_stream();
    s << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
      << "      <Points>\n";
    data_array(s, "Float64", "Points", 3, n, [&](std::size_t i) { return vec(p.x[i]); });
    s << "      </Points>\n      <Cells>\n";
    // One VTK_VERTEX (type 1) cell per particle, so that every filter sees them.
    data_array(s, "Int64", "connectivity", 1, n, [](std::size_t i) { return i; });
    data_array(s, "Int64", "offsets", 1, n, [](std::size_t i) { return i + 1; });
    data_array(s, "UInt8", "types", 1, n, [](std::size_t) { return 1; });
    s << "      </Cells>\n      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    data_array(s, "Int64", "id", 1, n, [&](std::size_t i) { return p.id[i]; });
    data_array(s, "Int32", "species", 1, n, [&](std::size_t i) { return p.species[i]; });
    data_array(s, "Float64", "radius", 1, n, [&](std::size_t i) { return p.radius[i]; });
    data_array(s, "Float64", "velocity", 3, n, [&](std::size_t i) { return vec(p.v[i]); });
    data_array(s, "Float64", "angular_velocity", 3, n, [&](std::size_t i) { return vec(p.omega[i]); });
    s << "      </PointData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
    io::write_file_atomically(file, s.str());
  }

  std::string liggghts_box_header(const Domain &d)
  {
    std::ostringstream s;
    s << std::setprecision(17) << "ITEM: BOX BOUNDS";
    for (int k = 0; k < 3; ++k)
      s << (d.periodic[k] ? " pp" : " ff");
    s << "\n";
    for (int k = 0; k < 3; ++k)
      s << d.lo[k] << ' ' << d.hi[k] << "\n";
    return s.str();
  }

  void write_liggghts_atom_dump(const std::filesystem::path &file, std::uint64_t timestep,
                                const DemSystem &system)
  {
    const ParticleSet &p = system.particles();
    std::size_t        n_active = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      n_active += p.active[i] ? 1 : 0;
    auto s = precise_stream();
    s << "ITEM: TIMESTEP\n" << timestep << "\nITEM: NUMBER OF ATOMS\n" << n_active << "\n"
      << liggghts_box_header(system.domain()) << "ITEM: ATOMS id type x y z vx vy vz radius mass\n";
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.active[i])
        s << p.id[i] << ' ' << p.species[i] + 1 << ' ' << vec(p.x[i]) << ' ' << vec(p.v[i]) << ' '
          << p.radius[i] << ' ' << p.mass[i] << "\n";
    io::write_file_atomically(file, s.str());
  }

  void write_liggghts_contact_dump(const std::filesystem::path &file, std::uint64_t timestep,
                                   const DemSystem &system, bool include_walls)
  {
    auto contacts = system.contacts();
    if (!include_walls)
      contacts.erase(std::remove_if(contacts.begin(), contacts.end(),
                                    [](const ContactRecord &c) { return c.id2 < 0; }),
                     contacts.end());
    auto       s        = precise_stream();
    s << "ITEM: TIMESTEP\n" << timestep << "\nITEM: NUMBER OF ENTRIES\n" << contacts.size() << "\n"
      << liggghts_box_header(system.domain()) << "ITEM: ENTRIES id1 id2 fx fy fz cx cy cz\n";
    for (const auto &c : contacts)
      s << c.id1 << ' ' << c.id2 << ' ' << vec(c.force) << ' ' << vec(c.point) << "\n";
    io::write_file_atomically(file, s.str());
  }
} // namespace granular::dem
