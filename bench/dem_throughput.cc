// DEM throughput on the LIGGGHTS reference case (docs/bench/liggghts.md):
// 8000 Hertz spheres, d = 5 mm, periodic in x and y over a flat frictional
// wall at z = 0; Hertz + Mindlin + Coulomb, E = 5e7 Pa, nu = 0.3, e = 0.88,
// mu = 0.5, dt = 1e-5 s, skin 1 mm, gravity -z.
//
//   bench_dem_throughput DATA_FILE [N_STEPS=2000] [LIGGGHTS_DECK_DIR]
//   bench_dem_throughput --scaling DATA_FILE [PARTICLE_STEPS=4e6] [--only N] [--threads T] [--kind K]
//                        [--liggghts DECK_DIR] [--prefetch auto|on|off]
//   bench_dem_throughput --make-bed OUT_FILE [N=8000] [SEED=12345] [STEPS=60000]
//
// The first form prints particle-timesteps per second on 1 and 2 threads,
// and those of two independent one-thread runs at once (one per core,
// nothing shared): the machine's own two-core figure in the same run. Beside
// each two-thread figure it prints the round trip of a cache line between
// two threads: on a virtual machine whose host moves its vCPUs it tells the
// states apart (on ours ~100 ns or ~400 ns).
// With a deck directory (lig_bench.in, lig_common.in) and `liggghts` on PATH
// it also runs LIGGGHTS on the same data file and prints our throughput as a
// ratio to it.
//
// --scaling prints the cost per particle-step on 1 and 2 threads against
// the number of particles: the bed of DATA_FILE tiled 1, 2 x 4, 4 x 4, 6 x 6
// and 8 x 8 times in x and y (8e3, 6.4e4, 1.28e5, 2.88e5, 5.12e5 spheres
// for the reference bed: the two between show where the prefetch of the
// pairs' particles starts to pay, DemSystemOptions::prefetch), and
// a static hexagonal bed of 2D disks (same material, d = 5 mm, periodic in x
// and y, overlap 1e-5 m, no gravity) of about the same sizes. Each point runs
// about PARTICLE_STEPS particle-steps after its neighbour list is built.
// --only N keeps the points of N particles, --threads T those on T threads
// and --kind spheres|disks those beds: one point alone, to profile it
// (perf record) without the others. --liggghts DECK_DIR also runs LIGGGHTS
// (1 rank, the deck's lig_bench.in) on each tiled sphere bed, written to a
// temporary data file, for as many steps as our one-thread point, and
// prints its cost beside ours: the peer's curve from the same run.
// --prefetch sets DemSystemOptions::prefetch for our points (default auto).
//
// --make-bed writes the settled bed of the reference case (the data file the
// other two forms read; bench/liggghts/deck/lig_settle.in is the same settling in
// LIGGGHTS): N spheres on a jittered lattice in a 0.1 m x 0.1 m x 0.3 m box
// (lattice spacings L/floor(L/1.1 d) in x and y, 1.12 d in z, jitter
// 0.45 (min spacing - d), so no two spheres touch; first layer 0.5 mm above
// d/2; velocities uniform in +-0.1 m/s, no spin), then STEPS steps of the
// reference model under gravity over the wall at z = 0 (0.6 s for 60000).
#include <filesystem>
#include <granular/dem/lammps_data.h>
#include <granular/dem/system.h>
#include <granular/dem/wall.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <random>
#include <stdexcept>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <thread>

using namespace granular::dem;

namespace
{
  std::string load_average()
  {
    std::ifstream in("/proc/loadavg");
    std::string   a, b, c;
    in >> a >> b >> c;
    return a + " " + b + " " + c;
  }

  struct Throughput
  {
    double wall = 0, cpu = 0; ///< particle-timesteps per wall second and per CPU second
  };

  /// --prefetch of the scaling run (the other forms keep the default).
  DemSystemOptions::Prefetch prefetch_mode = DemSystemOptions::Prefetch::automatic;

  DemSystemOptions reference_settings(unsigned threads)
  {
    DemSystemOptions set;
    set.prefetch  = prefetch_mode;
    set.time_step = 1e-5;
    set.skin      = 1e-3;
    set.threads   = threads;
    return set;
  }

  DemSystem reference_system(const Domain &box, const DemSystemOptions &set)
  {
    Material glass; // E = 5e7, nu = 0.3, e = 0.88, mu = 0.5, rho = 2500 (Material defaults)
    return DemSystem(box, {glass}, SpringCoefficients{},
                     {"hertz/material", "hertz/liggghts", "mindlin", "coulomb"}, set);
  }

  struct Timing
  {
    double wall = 0, cpu = 0; ///< [s]
  };

  /// Times n_steps after the first neighbour-list build and force evaluation
  /// (like LIGGGHTS' set-up before its loop). (run(0) did nothing: the
  /// set-up was timed, half of the 10 timed steps' time at 5e5 particles.)
  Timing time_run(DemSystem &sys, std::size_t n_steps)
  {
    sys.prepare();
    const auto         start = std::chrono::steady_clock::now();
    const std::clock_t cpu0  = std::clock();
    sys.run(n_steps);
    // CPU time of the process (all threads): shows when the machine was shared.
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            double(std::clock() - cpu0) / CLOCKS_PER_SEC};
  }

  /// The bed of a data file: periodic in x and y over a wall at z = 0.
  DemSystem sphere_bed(const LammpsData &data, unsigned threads)
  {
    Domain box;
    box.lo       = data.lo;
    box.hi       = data.hi;
    box.periodic = {{true, true, false}};
    DemSystem sys = reference_system(box, reference_settings(threads));
    sys.add_wall(PlaneWall{});
    add_particles(sys, data);
    return sys;
  }

  Throughput run_ours(const LammpsData &data, unsigned threads, std::size_t n_steps)
  {
    DemSystem    sys  = sphere_bed(data, threads);
    const Timing time = time_run(sys, n_steps);
    const Energy e    = sys.energy();
    std::printf("  ours, %u thread(s): %zu steps in %.2f s wall (%.2f s CPU), %zu list builds, "
                "KE %.7e J, rotational KE %.7e J, %zu contacts, %zu lost, state %016llx\n",
                threads, n_steps, time.wall, time.cpu, sys.n_neighbor_builds(), e.kinetic,
                e.rotational, sys.contacts().size(), sys.lost_particles().size(),
                static_cast<unsigned long long>(state_hash(sys.particles())));
    const double work = double(data.atoms.size()) * double(n_steps);
    return {work / time.wall, work / time.cpu};
  }

  /// Round trip of one cache line between two threads, in ns: each writes
  /// the line in turn and waits for the other's write. On this project's
  /// 2-vCPU machine it is either ~100 ns or ~400 ns, switching within
  /// minutes as the host places the vCPUs; in the ~400 ns state our two
  /// threads on one bed run slower and two independent runs do not
  /// (docs/bench/liggghts.md, "Ninth round"). Printed beside every
  /// two-thread figure so that a run states which of the two it met.
  double line_round_trip_ns(long round_trips = 200000)
  {
    alignas(64) std::atomic<long> line{0};
    std::thread echo([&] {
      for (long i = 1; i < 2 * round_trips; i += 2)
        {
          while (line.load(std::memory_order_acquire) != i)
            ;
          line.store(i + 1, std::memory_order_release);
        }
    });
    const auto start = std::chrono::steady_clock::now();
    for (long i = 0; i < 2 * round_trips; i += 2)
      {
        line.store(i + 1, std::memory_order_release);
        while (line.load(std::memory_order_acquire) != i + 2)
          ;
      }
    const auto end = std::chrono::steady_clock::now();
    echo.join();
    return std::chrono::duration<double, std::nano>(end - start).count() / double(round_trips);
  }

  /// Two independent one-thread runs of the bed at once, one per thread,
  /// both timed from the same start: what the machine's two cores give when
  /// nothing is shared between them. Set beside our two-thread run of the
  /// same round, it says how much of a two-thread shortfall is ours and how
  /// much the machine's (docs/bench/liggghts.md, "Eighth round").
  std::array<double, 2> run_twins(const LammpsData &data, std::size_t n_steps)
  {
    std::array<double, 2>              wall{};
    std::array<std::exception_ptr, 2>  error{};
    std::atomic<int>                   ready{0};
    const auto twin = [&](int k) {
      try
        {
          DemSystem sys = sphere_bed(data, 1);
          sys.prepare();
          ready.fetch_add(1);
          while (ready.load() < 2) // both built: start together
            std::this_thread::yield();
          wall[k] = time_run(sys, n_steps).wall;
        }
      catch (...)
        {
          error[k] = std::current_exception();
          ready.fetch_add(2); // the other twin must not wait forever
        }
    };
    std::thread other(twin, 1);
    twin(0);
    other.join();
    for (const auto &e : error)
      if (e)
        std::rethrow_exception(e);
    const double work = double(data.atoms.size()) * double(n_steps);
    return {{work / wall[0], work / wall[1]}};
  }

  int make_bed(const std::string &out, std::size_t n, unsigned seed, std::size_t steps)
  {
    const double    d = 5e-3, L = 0.1, H = 0.3;
    const int       nx = int(L / (1.1 * d)), ny = int(L / (1.1 * d));
    const double    ax = L / nx, ay = L / ny, az = 1.12 * d;
    const double    jitter = 0.45 * (std::min({ax, ay, az}) - d);
    const double    z0     = 0.5 * d + jitter + 5e-4;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Domain box;
    box.lo       = Vector3::Zero();
    box.hi       = Vector3(L, L, H);
    box.periodic = {{true, true, false}};
    DemSystem sys = reference_system(box, reference_settings(1));
    sys.add_wall(PlaneWall{});
    for (int k = 0; sys.particles().size() < n; ++k)
      for (int i = 0; i < nx && sys.particles().size() < n; ++i)
        for (int j = 0; j < ny && sys.particles().size() < n; ++j)
          {
            const Vector3 x((i + 0.5) * ax + jitter * unit(rng), (j + 0.5) * ay + jitter * unit(rng),
                            z0 + k * az + jitter * unit(rng));
            if (x.z() + 0.5 * d >= H)
              throw std::runtime_error("--make-bed: the lattice of " + std::to_string(n) +
                                       " spheres does not fit below z = 0.3 m");
            sys.add_particle(0, 0.5 * d, x, 0.1 * Vector3(unit(rng), unit(rng), unit(rng)));
          }
    const auto start = std::chrono::steady_clock::now();
    sys.run(steps);
    const Energy e = sys.energy();
    double z_max = 0, z_mean = 0;
    for (std::size_t i = 0; i < sys.particles().size(); ++i)
      {
        z_max = std::max(z_max, sys.particles().x[i].z());
        z_mean += sys.particles().x[i].z() / double(n);
      }
    write_lammps_data(out, sys);
    std::printf("wrote %s: %zu spheres (%d x %d per layer), %zu steps in %.1f s wall, KE %.4e J, rotational "
                "KE %.4e J, mean centre height %.4f m, highest %.4f m, %zu lost (load average %s)\n",
                out.c_str(), n, nx, ny, steps,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), e.kinetic,
                e.rotational, z_mean, z_max, sys.lost_particles().size(), load_average().c_str());
    return 0;
  }

  /// The bed tiled nx x ny times in x and y (the box is periodic there).
  LammpsData tiled(const LammpsData &data, int nx, int ny)
  {
    LammpsData   out  = data;
    const double Lx   = data.hi.x() - data.lo.x(), Ly = data.hi.y() - data.lo.y();
    out.hi.x()        = data.lo.x() + nx * Lx;
    out.hi.y()        = data.lo.y() + ny * Ly;
    out.atoms.clear();
    std::int64_t id = 1;
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a)
        for (LammpsAtom atom : data.atoms)
          {
            atom.id = id++;
            atom.x += Vector3(a * Lx, b * Ly, 0.0);
            out.atoms.push_back(atom);
          }
    return out;
  }

  /// A static periodic hexagonal bed of n_x x n_y 2D disks (n_y even), in
  /// contact with overlap 1e-5 m, without gravity.
  DemSystem disk_bed(int n_x, int n_y, unsigned threads)
  {
    const double d = 5e-3, a = d - 1e-5, row = a * std::sqrt(3.0) / 2.0;
    Domain       box;
    box.lo       = Vector3(0.0, 0.0, -d);
    box.hi       = Vector3(n_x * a, n_y * row, d);
    box.periodic = {{true, true, false}};
    DemSystemOptions set = reference_settings(threads);
    set.dimension   = 2;
    set.disks       = true;
    set.gravity     = Vector3::Zero();
    DemSystem sys   = reference_system(box, set);
    for (int r = 0; r < n_y; ++r)
      for (int c = 0; c < n_x; ++c)
        sys.add_particle(0, 0.5 * d, Vector3((c + 0.5 * (r % 2) + 0.25) * a, (r + 0.5) * row, 0.0));
    return sys;
  }

  std::size_t scaling_steps(std::size_t n, double particle_steps)
  {
    return std::max<std::size_t>(10, std::size_t(particle_steps / double(n)));
  }

  /// Prints the point and returns its µs of wall time per particle-step.
  double print_scaling(const char *what, DemSystem &sys, double particle_steps, unsigned threads)
  {
    const std::size_t n     = sys.particles().size();
    const std::size_t steps = scaling_steps(n, particle_steps);
    const double      trip  = threads > 1 ? line_round_trip_ns() : 0;
    const Timing      time  = time_run(sys, steps);
    const double      work  = double(n) * double(steps);
    std::printf("  %-7s %7zu particles, %u thread(s): %5zu steps, %.3f us per particle-step "
                "(%.3e particle-steps/s; per CPU second %.3e), %zu contacts, prefetch %s",
                what, n, threads, steps, 1e6 * time.wall / work, work / time.wall,
                work / time.cpu, sys.contacts().size(), sys.prefetching() ? "on" : "off");
    if (threads > 1)
      std::printf(", line round trip %.0f ns before, %.0f after", trip, line_round_trip_ns());
    std::printf("\n");
    return 1e6 * time.wall / work;
  }

  /// Which points of the scaling run to time: all (0, "") or only N particles, T threads, one kind.
  struct ScalingSelection
  {
    std::size_t only_particles = 0;
    unsigned    only_threads   = 0;
    std::string only_kind;
    std::string liggghts_deck; ///< run LIGGGHTS on the sphere beds too (if not empty)

    bool wants(const std::string &kind, std::size_t n, unsigned threads) const
    {
      return (only_particles == 0 || n == only_particles) &&
             (only_threads == 0 || threads == only_threads) &&
             (only_kind.empty() || kind == only_kind);
    }
  };

  Throughput run_liggghts(const std::string &deck_dir, const std::string &data,
                          std::size_t n_steps, std::size_t n_atoms);

  /// LIGGGHTS on the bed of `sys` (written to a temporary data file), for
  /// the steps of our point; prints its cost and our ratio to it.
  void liggghts_scaling_point(const std::string &deck, const DemSystem &sys, double particle_steps,
                              double ours_us)
  {
    const std::size_t n    = sys.particles().size();
    const auto        file = std::filesystem::temp_directory_path() /
                      ("granular_bench_tiled_" + std::to_string(n) + ".data");
    write_lammps_data(file, sys);
    const std::size_t steps = scaling_steps(n, particle_steps);
    const Throughput  lig   = run_liggghts(deck, file.string(), steps, n);
    std::filesystem::remove(file);
    if (lig.wall > 0)
      std::printf("  LIGGGHTS %6zu particles, 1 rank:      %5zu steps, %.3f us per particle-step "
                  "(%.3e particle-steps/s); ours on 1 thread %.2fx LIGGGHTS\n",
                  n, steps, 1e6 / lig.wall, lig.wall, (1e6 / lig.wall) / ours_us);
  }

  void scaling(const LammpsData &data, double particle_steps, const ScalingSelection &selection)
  {
    std::printf("DEM cost per particle-step against the number of particles "
                "(load average %s)\n", load_average().c_str());
    const int tiles[][2] = {{1, 1}, {2, 4}, {4, 4}, {6, 6}, {8, 8}};
    for (const auto &t : tiles)
      for (const unsigned threads : {1u, 2u})
        if (selection.wants("spheres", data.atoms.size() * std::size_t(t[0] * t[1]), threads))
          {
            const LammpsData bed = tiled(data, t[0], t[1]);
            DemSystem        sys = sphere_bed(bed, threads);
            const double     us  = print_scaling("spheres", sys, particle_steps, threads);
            if (threads == 1 && !selection.liggghts_deck.empty()) // the bed before our steps
              liggghts_scaling_point(selection.liggghts_deck, sphere_bed(bed, 1), particle_steps, us);
          }
    const int disks[3][2] = {{100, 80}, {320, 200}, {800, 640}};
    for (const auto &b : disks)
      for (const unsigned threads : {1u, 2u})
        if (selection.wants("disks", std::size_t(b[0] * b[1]), threads))
          {
            DemSystem sys = disk_bed(b[0], b[1], threads);
            print_scaling("disks", sys, particle_steps, threads);
          }
    std::printf("  load average after: %s\n", load_average().c_str());
  }

  double children_cpu_seconds()
  {
    rusage r;
    getrusage(RUSAGE_CHILDREN, &r);
    return double(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
           1e-6 * double(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
  }

  /// LIGGGHTS' throughput from its "Loop time" (and per CPU second, which
  /// includes its set-up), or 0 if it cannot be run.
  Throughput run_liggghts(const std::string &deck_dir, const std::string &data,
                          std::size_t n_steps, std::size_t n_atoms)
  {
    if (std::system("command -v liggghts > /dev/null 2>&1") != 0)
      {
        std::printf("  LIGGGHTS: not installed (apt-get install liggghts), no ratio\n");
        return {};
      }
    const std::string log = (std::filesystem::temp_directory_path() / "granular_bench_liggghts.log").string();
    const std::string cmd = "cd '" + deck_dir + "' && liggghts -in lig_bench.in -var datafile '" +
                            data + "' -var nsteps " + std::to_string(n_steps) +
                            " -var skin 0.001 -log " + log + " > /dev/null 2>&1";
    const double cpu0 = children_cpu_seconds();
    if (std::system(cmd.c_str()) != 0)
      return {};
    const double cpu = children_cpu_seconds() - cpu0;
    std::ifstream in(log);
    std::string   line, last_thermo;
    while (std::getline(in, line))
      {
        // thermo_style custom step atoms ke c_rke cpu: the same state to compare with ours.
        std::istringstream s(line);
        double             step = -1, atoms = -1;
        if ((s >> step >> atoms) && step == double(n_steps) && atoms == double(n_atoms))
          last_thermo = line;
        if (line.rfind("Loop time of ", 0) == 0)
          {
            const double wall = std::stod(line.substr(13));
            std::printf("  LIGGGHTS: %zu steps in %.2f s wall (%.2f s CPU incl. set-up); "
                        "thermo 'step atoms KE rotational-KE cpu':%s\n",
                        n_steps, wall, cpu, last_thermo.c_str());
            const double work = double(n_atoms) * double(n_steps);
            return {work / wall, work / cpu};
          }
      }
    return {};
  }
} // namespace

int main(int argc, char **argv)
{
  const bool scale = argc > 1 && std::string(argv[1]) == "--scaling";
  const bool bed   = argc > 1 && std::string(argv[1]) == "--make-bed";
  if (argc < 2 + int(scale || bed))
    {
      std::cerr << "usage: " << argv[0] << " DATA_FILE [N_STEPS] [LIGGGHTS_DECK_DIR]\n"
                << "       " << argv[0] << " --scaling DATA_FILE [PARTICLE_STEPS] [--only N] [--threads T] [--kind spheres|disks] [--liggghts DECK_DIR] [--prefetch auto|on|off]\n"
                << "       " << argv[0] << " --make-bed OUT_FILE [N=8000] [SEED=12345] [STEPS=60000]\n";
      return 2;
    }
  try
    {
      if (bed)
        return make_bed(argv[2], argc > 3 ? std::stoul(argv[3]) : 8000, argc > 4 ? unsigned(std::stoul(argv[4])) : 12345u,
                        argc > 5 ? std::stoul(argv[5]) : 60000);
      const LammpsData data = read_lammps_data(argv[1 + int(scale)]);
      if (scale)
        {
          ScalingSelection selection;
          double           particle_steps = 4e6;
          for (int a = 3; a < argc; ++a)
            {
              const std::string arg = argv[a];
              if (arg == "--only" && a + 1 < argc)
                selection.only_particles = std::stoul(argv[++a]);
              else if (arg == "--threads" && a + 1 < argc)
                selection.only_threads = unsigned(std::stoul(argv[++a]));
              else if (arg == "--kind" && a + 1 < argc)
                selection.only_kind = argv[++a];
              else if (arg == "--liggghts" && a + 1 < argc)
                selection.liggghts_deck = std::filesystem::absolute(argv[++a]).string();
              else if (arg == "--prefetch" && a + 1 < argc)
                prefetch_mode = prefetch_from_name(argv[++a]);
              else
                particle_steps = std::stod(arg);
            }
          scaling(data, particle_steps, selection);
          return 0;
        }
      const std::size_t n_steps = argc > 2 ? std::stoul(argv[2]) : 2000;
      std::printf("DEM throughput, %zu spheres, %zu steps (dt = 1e-5 s), load average %s\n",
                  data.atoms.size(), n_steps, load_average().c_str());
      const Throughput one         = run_ours(data, 1, n_steps);
      const double     trip_before = line_round_trip_ns();
      const Throughput two         = run_ours(data, 2, n_steps);
      std::printf("  cache-line round trip between two threads: %.0f ns before, %.0f ns after the "
                  "2-thread run\n",
                  trip_before, line_round_trip_ns());
      const std::array<double, 2> twins = run_twins(data, n_steps);
      std::printf("  two independent 1-thread runs at once: %.3e and %.3e particle-steps/s\n", twins[0],
                  twins[1]);
      std::printf("particle-timesteps/s (wall): 1 thread %.3e, 2 threads %.3e (speed-up %.2f); "
                  "per CPU second: %.3e and %.3e\n",
                  one.wall, two.wall, two.wall / one.wall, one.cpu, two.cpu);
      std::printf("two independent runs together: %.3e particle-timesteps/s (%.2f x 1 thread: what two "
                  "cores give with nothing shared; 2 threads reach %.2f of it)\n",
                  twins[0] + twins[1], (twins[0] + twins[1]) / one.wall,
                  two.wall / (twins[0] + twins[1]));
      if (argc > 3)
        {
          const Throughput lig = run_liggghts(argv[3], argv[1], n_steps, data.atoms.size());
          if (lig.wall > 0)
            std::printf("LIGGGHTS 1 core %.3e/s wall, %.3e per CPU second: ratio ours/LIGGGHTS "
                        "(wall) 1 thread %.2f, 2 threads %.2f; per CPU second %.2f\n",
                        lig.wall, lig.cpu, one.wall / lig.wall, two.wall / lig.wall,
                        one.cpu / lig.cpu);
        }
    }
  catch (const std::exception &e)
    {
      std::cerr << "bench_dem_throughput: " << e.what() << "\n";
      return 3;
    }
}
