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
    static_assert(sizeof(Vector3) == 3 * sizeof(double), "a Vector3 is stored as three doubles");

    std::uint64_t fnv1a(const std::string &data) { return granular::fnv1a(data.data(), data.size()); }

    /// What the field list (DemSystem::CheckpointFields::transfer) does on
    /// save: every field appended as raw bytes; the checks of the load are
    /// no-ops (the system's own state passes them).
    class Writer
    {
    public:
      unsigned version() const { return checkpoint_version; }

      template <class T>
      void value(const T &x, const char *)
      {
        put(x);
      }
      /// A field stored as `Stored` (a bool as one byte, an int as 32 bits).
      template <class Stored, class T>
      void as(const T &x, const char *)
      {
        put(Stored(x));
      }
      template <class E>
      void enumeration(const E &e, int, const char *)
      {
        put(std::int32_t(e));
      }
      /// A fingerprint entry: the loading system must have the same value.
      template <class T>
      void check(const T &x, const char *)
      {
        put(x);
      }
      /// A length-prefixed array.
      template <class T>
      void vector(const std::vector<T> &v, const char *)
      {
        put(std::uint64_t(v.size()));
        for (const auto &x : v)
          put(x);
      }
      /// A length-prefixed array whose elements `each` transfers.
      template <class T, class F>
      void sequence(std::vector<T> &v, std::size_t, const char *, F &&each)
      {
        put(std::uint64_t(v.size()));
        for (auto &x : v)
          each(x);
      }
      /// An array of a length already known (no prefix).
      template <class T>
      void sized(std::vector<T> &, std::size_t)
      {}
      void extras(const CheckpointExtras &e, const char *)
      {
        put(std::uint64_t(e.size()));
        for (const auto &[key, values] : e)
          {
            put(key);
            vector(values, nullptr);
          }
      }
      template <class M>
      void require(bool, M &&)
      {}

      std::string data;

    private:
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
    };

    /// What the field list does on load: every field read back from the
    /// bytes, checked as it comes (lengths against the bytes left, ranges,
    /// the fingerprint against the loading system). `what` names the
    /// section in the message of a truncated file.
    class Reader
    {
    public:
      Reader(const std::string &data, std::string file, unsigned version = checkpoint_version)
        : data(data), file(std::move(file)), file_version(version)
      {}

      unsigned version() const { return file_version; }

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
      template <class T>
      void value(T &x, const char *what)
      {
        x = get<T>(what);
      }
      void value(Vector3 &v, const char *what)
      {
        for (int k = 0; k < 3; ++k)
          v[k] = get<double>(what);
      }
      void value(std::string &s, const char *what)
      {
        const auto n = count(what, 1);
        s = data.substr(pos, n);
        pos += n;
      }
      template <class Stored, class T>
      void as(T &x, const char *what)
      {
        x = static_cast<T>(get<Stored>(what));
      }
      template <class E>
      void enumeration(E &e, int max, const char *what)
      {
        const auto k = get<std::int32_t>(what);
        if (k < 0 || k > max)
          fail(std::string("bad ") + what);
        e = E(k);
      }
      template <class T>
      void check(const T &expected, const char *name)
      {
        T found{};
        value(found, "fingerprint");
        if (!(found == expected))
          fail(std::string("written by an incompatible system: ") + name);
      }
      template <class T>
      void vector(std::vector<T> &v, const char *what)
      {
        v.resize(count(what, sizeof(T)));
        for (auto &x : v)
          value(x, what);
      }
      template <class T, class F>
      void sequence(std::vector<T> &v, std::size_t min_bytes, const char *what, F &&each)
      {
        v.resize(count(what, min_bytes));
        for (auto &x : v)
          each(x);
      }
      template <class T>
      void sized(std::vector<T> &v, std::size_t n)
      {
        v.resize(n);
      }
      void extras(CheckpointExtras &e, const char *what)
      {
        const std::size_t n = count(what, 16);
        for (std::size_t k = 0; k < n; ++k)
          {
            std::string key;
            value(key, what);
            vector(e[key], what);
          }
      }
      void require(bool ok, const char *message)
      {
        if (!ok)
          fail(message);
      }
      /// `message()` builds the message, only when it is needed.
      template <class M>
      void require(bool ok, M &&message)
      {
        if (!ok)
          fail(message());
      }

      [[noreturn]] void fail(const std::string &message) const
      {
        throw InputError("DEM checkpoint " + file + ": " + message);
      }
      bool at_end() const { return pos == data.size(); }

    private:
      /// A length prefix, checked against the bytes left (each element >= `size` bytes).
      std::size_t count(const char *what, std::size_t size)
      {
        const auto n = get<std::uint64_t>(what);
        if (n > (data.size() - pos) / size)
          fail(std::string("truncated or corrupt at ") + what + " (length " + std::to_string(n) + ")");
        return std::size_t(n);
      }
      void need(std::size_t n, const char *what) const
      {
        if (data.size() - pos < n)
          fail(std::string("truncated at ") + what);
      }
      const std::string &data;
      std::string        file;
      unsigned           file_version;
      std::size_t        pos = 0;
    };
  } // namespace

  /// The state a checkpoint holds: the system's own members on save, the
  /// temporaries a load fills (so that a bad file leaves the system as it
  /// was) on load.
  struct DemSystem::CheckpointFields
  {
    const DemSystem                   &system; ///< for the fingerprint
    double                            &t;
    std::uint64_t                     &steps;
    double                            &dt, &dt_set, &r_min;
    bool                              &forces_valid;
    Domain                            &box;
    double                            &shear_rate;
    ParticleSet                       &p;
    std::vector<PlaneWall>            &walls;
    std::vector<std::vector<Vector3>> &wall_history;
    WallMotion                        &container;
    std::vector<GluedGroup>           &groups;
    std::vector<std::int64_t>         &lost;
    std::vector<NeighborPair>         &pairs;
    std::vector<Vector3>              &x_build;
    double                            &offset_build;
    std::size_t                       &builds;
    std::vector<PairResult>           &results;
    CheckpointExtras                  &extras;

    /// The one list of the fields, in the order of the file, for both
    /// directions (Writer, Reader).
    template <class Archive>
    void transfer(Archive &a) const;
  };

  template <class Archive>
  void DemSystem::CheckpointFields::transfer(Archive &a) const
  {
    // Fingerprint of what the loading system must share.
    a.check(std::uint32_t(system.n_species), "number of species");
    a.check(std::int32_t(system.config.dimension), "Dimension");
    a.check(std::uint8_t(system.config.disks), "Two-dimensional particles");
    a.check(system.config.disk_thickness, "Disk thickness");
    a.check(system.model.keywords().normal, "Normal model");
    a.check(system.model.keywords().damping, "Damping model");
    a.check(system.model.keywords().tangential, "Tangential model");
    a.check(system.model.keywords().friction, "Friction model");
    // Time and integration state.
    a.value(t, "time");
    a.value(steps, "time");
    a.value(dt, "time");
    a.value(dt_set, "time");
    a.value(r_min, "time");
    a.template as<std::uint8_t>(forces_valid, "time");
    // Domain with the Lees–Edwards state.
    a.value(box.lo, "domain");
    a.value(box.hi, "domain");
    for (int k = 0; k < 3; ++k)
      a.template as<std::uint8_t>(box.periodic[k], "domain");
    a.template as<std::uint8_t>(box.shear.active, "domain");
    a.template as<std::int32_t>(box.shear.flow, "domain");
    a.template as<std::int32_t>(box.shear.gradient, "domain");
    a.value(box.shear.velocity, "domain");
    a.value(box.shear.offset, "domain");
    a.value(shear_rate, "domain");
    // Particles.
    a.value(p.inertia_factor, "particles");
    a.vector(p.id, "particle ids");
    const std::size_t n = p.id.size();
    a.vector(p.species, "particle species");
    a.vector(p.radius, "particle radii");
    a.vector(p.mass, "particle masses");
    a.vector(p.x, "particle positions");
    a.vector(p.v, "particle velocities");
    a.vector(p.omega, "particle angular velocities");
    a.vector(p.force, "particle forces");
    a.vector(p.torque, "particle torques");
    a.vector(p.active, "particle flags");
    a.vector(p.fixed, "particle flags");
    for (const std::size_t m : {p.species.size(), p.radius.size(), p.mass.size(), p.x.size(), p.v.size(),
                                p.omega.size(), p.force.size(), p.torque.size(), p.active.size(), p.fixed.size()})
      a.require(m == n, "particle arrays of different lengths");
    const int n_species = system.n_species;
    for (const int s : p.species)
      a.require(s >= 0 && s < n_species, [&] {
        return "particle species " + std::to_string(s) + " outside [0, " + std::to_string(n_species - 1) + "]";
      });
    // Walls and their per-particle tangential springs.
    a.sequence(walls, 1, "walls", [&](PlaneWall &wall) {
      a.value(wall.point, "walls");
      a.value(wall.normal, "walls");
      a.template as<std::int32_t>(wall.species, "walls");
      a.enumeration(wall.motion, 2, "wall motion");
      a.require(wall.species >= 0 && wall.species < n_species, "bad wall species");
      a.value(wall.velocity, "walls");
      a.value(wall.direction, "walls");
      a.value(wall.amplitude, "walls");
      a.value(wall.frequency, "walls");
    });
    a.sized(wall_history, walls.size());
    for (auto &h : wall_history)
      {
        a.vector(h, "wall histories");
        a.require(h.size() == n, "wall history of the wrong length");
      }
    // The motion of the whole container (version 2; version 1: static walls).
    if (a.version() >= 2)
      {
        a.enumeration(container.kind, 1, "wall motion");
        a.value(container.direction, "wall motion");
        a.value(container.amplitude, "wall motion");
        a.value(container.frequency, "wall motion");
      }
    // Glued groups.
    a.sequence(groups, 1, "glued groups", [&](GluedGroup &g) {
      a.sequence(g.members, sizeof(std::uint64_t), "glued group members", [&](std::size_t &i) {
        a.template as<std::uint64_t>(i, "glued group members");
        a.require(i < n && p.fixed[i],
                  [&] { return "glued group member " + std::to_string(i) + " is not a glued particle"; });
      });
      a.value(g.velocity, "glued groups");
    });
    a.vector(lost, "lost particles");
    // Neighbour list with the contact histories, and the last pair forces.
    a.sequence(pairs, 2 * 4 + 3 * 8, "neighbour pairs", [&](NeighborPair &np) {
      a.value(np.i, "neighbour pairs");
      a.value(np.j, "neighbour pairs");
      a.value(np.history, "neighbour pairs");
      a.require(np.i < np.j && np.j < n, [&] {
        return "neighbour pair (" + std::to_string(np.i) + ", " + std::to_string(np.j) + ") out of range";
      });
    });
    a.vector(x_build, "neighbour build positions");
    a.require(x_build.empty() || x_build.size() == n, "neighbour build positions of the wrong length");
    a.value(offset_build, "neighbour list");
    a.template as<std::uint64_t>(builds, "neighbour list");
    a.sequence(results, 6 * 8 + 1, "pair forces", [&](PairResult &r) {
      a.value(r.force, "pair forces");
      a.value(r.n_cross_f, "pair forces");
      a.template as<std::uint8_t>(r.touching, "pair forces");
    });
    a.require(results.empty() || results.size() == pairs.size(),
              "pair forces and neighbour pairs of different lengths");
    // The caller's own state.
    a.extras(extras, "extras");
  }

  void DemSystem::save_checkpoint(const std::filesystem::path &file,
                                  const CheckpointExtras &extras) const
  {
    // The writer only reads through the references.
    auto  &self         = const_cast<DemSystem &>(*this);
    double offset_build = neighbors.offset_at_build();
    Writer w;
    CheckpointFields{*this, self.t, self.steps, self.dt_cached, self.config.time_step, self.r_min,
                     self.forces_valid, self.box, self.config.shear_rate, self.p, self.wall_list,
                     self.wall_history, self.container, self.groups, self.lost, self.neighbors.pairs,
                     const_cast<std::vector<Vector3> &>(neighbors.positions_at_build()), offset_build,
                     self.neighbors.n_builds, self.pair_results, const_cast<CheckpointExtras &>(extras)}
      .transfer(w);

    Writer header;
    header.data.append(magic, sizeof(magic));
    header.value(std::uint32_t(checkpoint_version), "");
    header.value(byte_order, "");
    header.value(std::uint64_t(w.data.size()), "");
    header.value(fnv1a(w.data), "");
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

    // Everything into temporaries first: a bad file leaves the system as it was.
    double                            t_new = 0, dt_new = 0, dt_set = 0, r_min_new = 0, shear_rate_new = 0;
    std::uint64_t                     steps_new = 0;
    bool                              valid_new = false;
    Domain                            box_new;
    ParticleSet                       q;
    std::vector<PlaneWall>            walls_new;
    std::vector<std::vector<Vector3>> wall_history_new;
    WallMotion                        container_new;
    std::vector<GluedGroup>           groups_new;
    std::vector<std::int64_t>         lost_new;
    std::vector<NeighborPair>         pairs;
    std::vector<Vector3>              x_build;
    double                            offset_build = 0;
    std::size_t                       builds       = 0;
    std::vector<PairResult>           results;
    CheckpointExtras                  extras;
    Reader                            r(payload, name, version);
    CheckpointFields{*this,         t_new,    steps_new, dt_new,  dt_set,       r_min_new, valid_new,
                     box_new,       shear_rate_new,      q,       walls_new,    wall_history_new,
                     container_new, groups_new,          lost_new, pairs,       x_build,   offset_build,
                     builds,        results,             extras}
      .transfer(r);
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
    lost              = std::move(lost_new);
    neighbors.restore(std::move(pairs), std::move(x_build), offset_build, builds, p.id.size());
    pair_results = std::move(results);
    // The forces were stored with the state they belong to; without them
    // (a checkpoint before the first step) they are evaluated as at set-up.
    forces_valid = valid_new && pair_results.size() == neighbors.pairs.size();
    inverse_radius.clear(); // recomputed from the restored particles
    return extras;
  }
} // namespace granular::dem
