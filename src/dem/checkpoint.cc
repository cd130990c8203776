// Checkpoint/restart of a DemSystem: the binary format of checkpoint.h.
// Every field is written as raw bytes and read back into the same member, so
// the restarted run continues bit for bit; nothing is recomputed on load.
#include <granular/dem/system.h>
#include <granular/core/errors.h>
#include <granular/core/fnv1a.h>
#include <granular/io/atomic_file.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>

namespace granular::dem
{
  namespace
  {
    constexpr char          magic[8]   = {'G', 'R', 'D', 'E', 'M', 'C', 'K', 'P'};
    constexpr std::uint32_t byte_order = 0x01020304u;

    std::uint64_t fnv1a(const std::string &data) { return granular::fnv1a(data.data(), data.size()); }

    class Writer
    {
    public:
      template <class T>
      void put(const T &value)
      {
        static_assert(std::is_trivially_copyable_v<T>);
        data.append(reinterpret_cast<const char *>(&value), sizeof(T));
      }
      void put(const Vector3 &v)
      {
        for (int k = 0; k < 3; ++k)
          put(v[k]);
      }
      void put(const std::string &s)
      {
        put(std::uint64_t(s.size()));
        data.append(s);
      }
      template <class T>
      void put_vector(const std::vector<T> &v)
      {
        put(std::uint64_t(v.size()));
        for (const auto &x : v)
          put(x);
      }
      std::string data;
    };

    class Reader
    {
    public:
      Reader(const std::string &data, std::string file) : data(data), file(std::move(file)) {}

      template <class T>
      T get(const char *what)
      {
        static_assert(std::is_trivially_copyable_v<T>);
        need(sizeof(T), what);
        T value;
        std::memcpy(&value, data.data() + pos, sizeof(T));
        pos += sizeof(T);
        return value;
      }
      Vector3 get_vector3(const char *what)
      {
        Vector3 v;
        for (int k = 0; k < 3; ++k)
          v[k] = get<double>(what);
        return v;
      }
      std::string get_string(const char *what)
      {
        const auto n = count(what, 1);
        std::string s = data.substr(pos, n);
        pos += n;
        return s;
      }
      /// A length prefix, checked against the bytes left (each element >= `size` bytes).
      std::size_t count(const char *what, std::size_t size)
      {
        const auto n = get<std::uint64_t>(what);
        if (n > (data.size() - pos) / size)
          fail(std::string("truncated or corrupt at ") + what + " (length " + std::to_string(n) + ")");
        return std::size_t(n);
      }
      template <class T>
      std::vector<T> get_vector(const char *what)
      {
        std::vector<T> v(count(what, sizeof(T)));
        for (auto &x : v)
          x = get<T>(what);
        return v;
      }
      std::vector<Vector3> get_vector3s(const char *what)
      {
        std::vector<Vector3> v(count(what, 3 * sizeof(double)));
        for (auto &x : v)
          x = get_vector3(what);
        return v;
      }
      [[noreturn]] void fail(const std::string &message) const
      {
        throw InputError("DEM checkpoint " + file + ": " + message);
      }
      bool at_end() const { return pos == data.size(); }

    private:
      void need(std::size_t n, const char *what) const
      {
        if (data.size() - pos < n)
          fail(std::string("truncated at ") + what);
      }
      const std::string &data;
      std::string        file;
      std::size_t        pos = 0;
    };
  } // namespace

  void DemSystem::save_checkpoint(const std::filesystem::path &file,
                                  const CheckpointExtras &extras) const
  {
    Writer w;
    // Fingerprint of what the loading system must share.
    w.put(std::uint32_t(n_species));
    w.put(std::int32_t(config.dimension));
    w.put(std::uint8_t(config.disks));
    w.put(config.disk_thickness);
    w.put(model.keywords().normal);
    w.put(model.keywords().damping);
    w.put(model.keywords().tangential);
    w.put(model.keywords().friction);
    // Time and integration state.
    w.put(t);
    w.put(std::uint64_t(steps));
    w.put(dt_cached);
    w.put(config.time_step);
    w.put(r_min);
    w.put(std::uint8_t(forces_valid));
    // Domain with the Lees–Edwards state.
    w.put(box.lo);
    w.put(box.hi);
    for (int k = 0; k < 3; ++k)
      w.put(std::uint8_t(box.periodic[k]));
    w.put(std::uint8_t(box.shear.active));
    w.put(std::int32_t(box.shear.flow));
    w.put(std::int32_t(box.shear.gradient));
    w.put(box.shear.velocity);
    w.put(box.shear.offset);
    w.put(config.shear_rate);
    // Particles.
    w.put(p.inertia_factor);
    w.put_vector(p.id);
    w.put_vector(p.species);
    w.put_vector(p.radius);
    w.put_vector(p.mass);
    w.put_vector(p.x);
    w.put_vector(p.v);
    w.put_vector(p.omega);
    w.put_vector(p.force);
    w.put_vector(p.torque);
    w.put_vector(p.active);
    w.put_vector(p.fixed);
    // Walls and their per-particle tangential springs.
    w.put(std::uint64_t(wall_list.size()));
    for (const auto &wall : wall_list)
      {
        w.put(wall.point);
        w.put(wall.normal);
        w.put(std::int32_t(wall.species));
        w.put(std::int32_t(wall.motion));
        w.put(wall.velocity);
        w.put(wall.direction);
        w.put(wall.amplitude);
        w.put(wall.frequency);
      }
    for (const auto &h : wall_history)
      w.put_vector(h);
    // The motion of the whole container (version 2).
    w.put(std::int32_t(container.kind));
    w.put(container.direction);
    w.put(container.amplitude);
    w.put(container.frequency);
    // Glued groups.
    w.put(std::uint64_t(groups.size()));
    for (const auto &g : groups)
      {
        std::vector<std::uint64_t> members(g.members.begin(), g.members.end());
        w.put_vector(members);
        w.put(g.velocity);
      }
    w.put_vector(lost);
    // Neighbour list with the contact histories, and the last pair forces.
    w.put(std::uint64_t(neighbors.pairs.size()));
    for (const auto &np : neighbors.pairs)
      {
        w.put(np.i);
        w.put(np.j);
        w.put(np.history);
      }
    w.put_vector(neighbors.positions_at_build());
    w.put(neighbors.offset_at_build());
    w.put(std::uint64_t(neighbors.n_builds));
    w.put(std::uint64_t(pair_results.size()));
    for (const auto &r : pair_results)
      {
        w.put(r.force);
        w.put(r.n_cross_f);
        w.put(std::uint8_t(r.touching));
      }
    // The caller's own state.
    w.put(std::uint64_t(extras.size()));
    for (const auto &[key, values] : extras)
      {
        w.put(key);
        w.put_vector(values);
      }

    Writer header;
    header.data.append(magic, sizeof(magic));
    header.put(std::uint32_t(checkpoint_version));
    header.put(byte_order);
    header.put(std::uint64_t(w.data.size()));
    header.put(fnv1a(w.data));
    io::AtomicFile out(file);
    out.stream().write(header.data.data(), std::streamsize(header.data.size()));
    out.stream().write(w.data.data(), std::streamsize(w.data.size()));
    if (!out.stream())
      throw InputError("DEM checkpoint " + file.string() + ": write failed");
    out.commit();
  }

  CheckpointExtras DemSystem::load_checkpoint(const std::filesystem::path &file)
  {
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw InputError("DEM checkpoint " + file.string() + ": cannot open the file");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string name = file.string();
    Reader            head(bytes, name);
    for (const char c : magic)
      if (head.get<char>("the header") != c)
        head.fail("not a DEM checkpoint (bad magic)");
    const auto version = head.get<std::uint32_t>("the header");
    if (version < 1 || version > checkpoint_version)
      head.fail("version " + std::to_string(version) + ", this program reads versions 1 to " +
                std::to_string(checkpoint_version));
    if (head.get<std::uint32_t>("the header") != byte_order)
      head.fail("written on a machine of another byte order");
    const auto length = head.get<std::uint64_t>("the header");
    const auto hash   = head.get<std::uint64_t>("the header");
    const std::size_t header_size = sizeof(magic) + 2 * 4 + 2 * 8;
    if (bytes.size() - header_size != length)
      head.fail("truncated or padded: payload of " + std::to_string(bytes.size() - header_size) +
                " bytes, header says " + std::to_string(length));
    const std::string payload = bytes.substr(header_size);
    if (fnv1a(payload) != hash)
      head.fail("corrupt (checksum mismatch)");

    Reader r(payload, name);
    auto   expect = [&](bool ok, const std::string &what) {
      if (!ok)
        r.fail("written by an incompatible system: " + what);
    };
    expect(r.get<std::uint32_t>("fingerprint") == std::uint32_t(n_species), "number of species");
    expect(r.get<std::int32_t>("fingerprint") == config.dimension, "Dimension");
    expect(r.get<std::uint8_t>("fingerprint") == std::uint8_t(config.disks), "Two-dimensional particles");
    expect(r.get<double>("fingerprint") == config.disk_thickness, "Disk thickness");
    expect(r.get_string("fingerprint") == model.keywords().normal, "Normal model");
    expect(r.get_string("fingerprint") == model.keywords().damping, "Damping model");
    expect(r.get_string("fingerprint") == model.keywords().tangential, "Tangential model");
    expect(r.get_string("fingerprint") == model.keywords().friction, "Friction model");

    // Read everything into temporaries first: a bad file leaves the system as it was.
    const double        t_new     = r.get<double>("time");
    const std::uint64_t steps_new = r.get<std::uint64_t>("time");
    const double        dt_new    = r.get<double>("time");
    const double        dt_set    = r.get<double>("time");
    const double        r_min_new = r.get<double>("time");
    const bool          valid_new = r.get<std::uint8_t>("time") != 0;
    Domain              box_new;
    box_new.lo = r.get_vector3("domain");
    box_new.hi = r.get_vector3("domain");
    for (int k = 0; k < 3; ++k)
      box_new.periodic[k] = r.get<std::uint8_t>("domain") != 0;
    box_new.shear.active   = r.get<std::uint8_t>("domain") != 0;
    box_new.shear.flow     = r.get<std::int32_t>("domain");
    box_new.shear.gradient = r.get<std::int32_t>("domain");
    box_new.shear.velocity = r.get<double>("domain");
    box_new.shear.offset   = r.get<double>("domain");
    const double shear_rate_new = r.get<double>("domain");

    ParticleSet q;
    q.inertia_factor = r.get<double>("particles");
    q.id             = r.get_vector<std::int64_t>("particle ids");
    const std::size_t n = q.id.size();
    q.species = r.get_vector<int>("particle species");
    q.radius  = r.get_vector<double>("particle radii");
    q.mass    = r.get_vector<double>("particle masses");
    q.x       = r.get_vector3s("particle positions");
    q.v       = r.get_vector3s("particle velocities");
    q.omega   = r.get_vector3s("particle angular velocities");
    q.force   = r.get_vector3s("particle forces");
    q.torque  = r.get_vector3s("particle torques");
    q.active  = r.get_vector<char>("particle flags");
    q.fixed   = r.get_vector<char>("particle flags");
    for (const std::size_t m : {q.species.size(), q.radius.size(), q.mass.size(), q.x.size(),
                                q.v.size(), q.omega.size(), q.force.size(), q.torque.size(),
                                q.active.size(), q.fixed.size()})
      if (m != n)
        r.fail("particle arrays of different lengths");
    for (const int s : q.species)
      if (s < 0 || s >= n_species)
        r.fail("particle species " + std::to_string(s) + " outside [0, " +
               std::to_string(n_species - 1) + "]");

    std::vector<PlaneWall> walls_new(r.count("walls", 1));
    for (auto &wall : walls_new)
      {
        wall.point     = r.get_vector3("walls");
        wall.normal    = r.get_vector3("walls");
        wall.species   = r.get<std::int32_t>("walls");
        const int m    = r.get<std::int32_t>("walls");
        if (m < 0 || m > 2 || wall.species < 0 || wall.species >= n_species)
          r.fail("bad wall motion or species");
        wall.motion    = PlaneWall::Motion(m);
        wall.velocity  = r.get_vector3("walls");
        wall.direction = r.get_vector3("walls");
        wall.amplitude = r.get<double>("walls");
        wall.frequency = r.get<double>("walls");
      }
    std::vector<std::vector<Vector3>> wall_history_new(walls_new.size());
    for (auto &h : wall_history_new)
      if ((h = r.get_vector3s("wall histories")).size() != n)
        r.fail("wall history of the wrong length");
    WallMotion container_new; // version 1 files: static walls
    if (version >= 2)
      {
        const int kind = r.get<std::int32_t>("wall motion");
        if (kind < 0 || kind > 1)
          r.fail("bad wall motion");
        container_new.kind      = WallMotion::Kind(kind);
        container_new.direction = r.get_vector3("wall motion");
        container_new.amplitude = r.get<double>("wall motion");
        container_new.frequency = r.get<double>("wall motion");
      }

    std::vector<GluedGroup> groups_new(r.count("glued groups", 1));
    for (auto &g : groups_new)
      {
        for (const auto i : r.get_vector<std::uint64_t>("glued group members"))
          {
            if (i >= n || !q.fixed[i])
              r.fail("glued group member " + std::to_string(i) + " is not a glued particle");
            g.members.push_back(std::size_t(i));
          }
        g.velocity = r.get_vector3("glued groups");
      }
    const auto lost_new = r.get_vector<std::int64_t>("lost particles");

    std::vector<NeighborPair> pairs(r.count("neighbour pairs", 2 * 4 + 3 * 8));
    for (auto &np : pairs)
      {
        np.i       = r.get<std::uint32_t>("neighbour pairs");
        np.j       = r.get<std::uint32_t>("neighbour pairs");
        np.history = r.get_vector3("neighbour pairs");
        if (!(np.i < np.j && np.j < n))
          r.fail("neighbour pair (" + std::to_string(np.i) + ", " + std::to_string(np.j) +
                 ") out of range");
      }
    auto x_build = r.get_vector3s("neighbour build positions");
    if (!x_build.empty() && x_build.size() != n)
      r.fail("neighbour build positions of the wrong length");
    const double      offset_build = r.get<double>("neighbour list");
    const std::size_t builds       = std::size_t(r.get<std::uint64_t>("neighbour list"));
    std::vector<PairResult> results(r.count("pair forces", 6 * 8 + 1));
    for (auto &pr : results)
      {
        pr.force     = r.get_vector3("pair forces");
        pr.n_cross_f = r.get_vector3("pair forces");
        pr.touching  = r.get<std::uint8_t>("pair forces") != 0;
      }
    if (!results.empty() && results.size() != pairs.size())
      r.fail("pair forces and neighbour pairs of different lengths");

    CheckpointExtras extras;
    const std::size_t n_extras = r.count("extras", 16);
    for (std::size_t k = 0; k < n_extras; ++k)
      {
        const std::string key = r.get_string("extras");
        extras[key]           = r.get_vector<double>("extras");
      }
    if (!r.at_end())
      r.fail("unexpected data after the last section");

    // Commit.
    t                 = t_new;
    steps             = steps_new;
    dt_cached         = dt_new;
    config.time_step  = dt_set;
    r_min             = r_min_new;
    box               = box_new;
    config.shear_rate = shear_rate_new;
    p                 = std::move(q);
    wall_list         = std::move(walls_new);
    wall_history      = std::move(wall_history_new);
    container         = container_new;
    groups            = std::move(groups_new);
    lost              = lost_new;
    neighbors.restore(std::move(pairs), std::move(x_build), offset_build, builds, n);
    pair_results = std::move(results);
    // The forces were stored with the state they belong to; without them
    // (a checkpoint before the first step) they are evaluated as at set-up.
    forces_valid = valid_new && pair_results.size() == neighbors.pairs.size();
    inverse_radius.clear(); // recomputed from the restored particles
    return extras;
  }
} // namespace granular::dem
