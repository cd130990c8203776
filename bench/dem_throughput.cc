// DEM throughput on the LIGGGHTS reference case (bench/liggghts-reference in
// the shared folder): 8000 Hertz spheres, d = 5 mm, periodic in x and y over
// a flat frictional wall at z = 0; Hertz + Mindlin + Coulomb, E = 5e7 Pa,
// nu = 0.3, e = 0.88, mu = 0.5, dt = 1e-5 s, skin 1 mm, gravity -z.
//
//   bench_dem_throughput DATA_FILE [N_STEPS=2000] [LIGGGHTS_DECK_DIR]
//
// Prints particle-timesteps per second on 1 and 2 threads. With a deck
// directory (lig_bench.in, lig_common.in) and `liggghts` on PATH it also runs
// LIGGGHTS on the same data file and prints our throughput as a ratio to it.
#include <filesystem>
#include <granular/dem/lammps_data.h>
#include <granular/dem/system.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/resource.h>

using namespace granular::dem;

namespace
{
  struct Throughput
  {
    double wall = 0, cpu = 0; ///< particle-timesteps per wall second and per CPU second
  };

  Throughput run_ours(const LammpsData &data, unsigned threads, std::size_t n_steps)
  {
    Domain box;
    box.lo       = data.lo;
    box.hi       = data.hi;
    box.periodic = {{true, true, false}};
    Material glass; // E = 5e7, nu = 0.3, e = 0.88, mu = 0.5, rho = 2500 (Material defaults)
    DemSettings set;
    set.time_step = 1e-5;
    set.skin      = 1e-3;
    set.threads   = threads;
    DemSystem sys(box, {glass}, SpringCoefficients{},
                  {"hertz/material", "hertz/liggghts", "mindlin", "coulomb"}, set);
    sys.add_wall(PlaneWall{});
    add_particles(sys, data);
    sys.run(0); // builds the neighbour list, like LIGGGHTS' setup before its loop
    const auto         start = std::chrono::steady_clock::now();
    const std::clock_t cpu0  = std::clock();
    sys.run(n_steps);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // CPU time of the process (all threads): shows when the machine was shared.
    const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    const Energy e = sys.energy();
    std::printf("  ours, %u thread(s): %zu steps in %.2f s wall (%.2f s CPU), %zu list builds, "
                "KE %.7e J, rotational KE %.7e J, %zu contacts, %zu lost\n",
                threads, n_steps, seconds, cpu, sys.n_neighbor_builds(), e.kinetic, e.rotational,
                sys.contacts().size(), sys.lost_particles().size());
    const double work = double(data.atoms.size()) * double(n_steps);
    return {work / seconds, work / cpu};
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
  if (argc < 2)
    {
      std::cerr << "usage: " << argv[0] << " DATA_FILE [N_STEPS] [LIGGGHTS_DECK_DIR]\n";
      return 2;
    }
  try
    {
      const LammpsData  data    = read_lammps_data(argv[1]);
      const std::size_t n_steps = argc > 2 ? std::stoul(argv[2]) : 2000;
      std::printf("DEM throughput, %zu spheres, %zu steps (dt = 1e-5 s)\n", data.atoms.size(), n_steps);
      const Throughput one = run_ours(data, 1, n_steps);
      const Throughput two = run_ours(data, 2, n_steps);
      std::printf("particle-timesteps/s (wall): 1 thread %.3e, 2 threads %.3e (speed-up %.2f); "
                  "per CPU second: %.3e and %.3e\n",
                  one.wall, two.wall, two.wall / one.wall, one.cpu, two.cpu);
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
