// Scene `dem_fingering`: the particle model of the granular Rayleigh–Taylor
// instability (thesis ch. 6): a layer of heavy-small grains over light-large
// ones in a vertically vibrated container, fluidized by an upward gas flow
// (mean-field gas, dem/gas_mean_field.h, instead of the thesis' CFD). At
// every output time the species are coarse grained on a grid in the
// container's frame; the fraction of the upper medium gives the interface
// z(x), its spectrum and the granular pressure on it (calibration/fingering_sample.h),
// and the run ends in the same fingering report as the continuum
// rayleigh_taylor scene (fingering_report.h): k_c, n(k), onset, Y.
// Mode `dump` reads a species-tagged LIGGGHTS/LAMMPS dump series instead
// of simulating, so an external run enters the same analysis
// A simulated run writes a restart checkpoint (dem-fingering-state.ckp)
// at its end, on SIGINT/SIGTERM and every Checkpoint interval; Resume from
// checkpoint continues it bit for bit (docs/theory/dem_fingering.md).
#include "dem_fingering_record.h"
#include "fingering_report.h"
#include "scene_checkpoint.h"

#include <granular/analysis/series_statistics.h>
#include <granular/analysis/interface.h>
#include <granular/analysis/interface_measures.h>
#include <granular/calibration/dem_snapshot.h>
#include <granular/calibration/fingering_sample.h>
#include <granular/cg/lammps_dump.h>
#include <granular/core/errors.h>
#include <granular/core/fnv1a.h>
#include <granular/core/interrupt.h>
#include <granular/core/progress.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/dem/bed.h>
#include <granular/dem/fingering_container.h>
#include <granular/analysis/fingering_parameters.h>
#include <granular/core/moved_entries.h>
#include <granular/dem/gas_mean_field.h>
#include <granular/fluidization/fluidization_model.h>
#include <granular/fluidization/gas_parameters.h>
#include <granular/dem/parameters.h>
#include <granular/dem/snapshot_writers.h>
#include <granular/dem/system.h>
#include <granular/dem/time_step.h>
#include <granular/io/atomic_file.h>
#include <granular/io/csv.h>
#include <granular/io/json.h>
#include <granular/io/plot.h>
#include <granular/io/pvd.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <random>
#include <sstream>
#include <type_traits>

namespace granular
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;
    using dem::Vector3;
    using calibration::FingeringGrid;
    using calibration::FingeringSampleResult;

    struct DemFingeringParameters
    {
      bool   dump_mode = false;
      double width = 0.2, depth = 0.01, light_height = 0.1, heavy_height = 0.1, fill_fraction = 0;
      bool   heavy_on_top = true;
      fluidization::GasParameters bed; ///< the gas and the vibration, as the continuum reads them
      double gas_cell = 5e-3, gas_update = 1e-3;
      bool   pressure_gradient_force = true;
      double settling_time = 2, end_time = 5, output_interval = 0.1, snapshot_interval = 1;
      double checkpoint_interval = 0;
      bool   resume = false;
      double cg_width = 0, grid_spacing = 0, wall_margin = 0;
      bool   spectrum_from_contour = false;
      unsigned snapshots = 6, seed = 1;
      analysis::FingeringFitParameters fit;
      double yield_mu_s = 0.38, yield_critical = 15.7;
      std::vector<std::string> dump_files, contact_files;
      double dump_timestep = 0;
      int    dump_upper_type = 2;
    };

    using Record = DemFingeringRecord;

    /// Entries a resumed run may set otherwise than the run that wrote the
    /// checkpoint: how long it runs, how often it writes snapshots and
    /// checkpoints, on how many threads and whether it prefetches (the same
    /// bits either way) — not what it computes up to the checkpoint.
    const std::vector<std::string> resumable_entries = {
      "DEM fingering/End time", "DEM fingering/Resume from checkpoint", "DEM fingering/Checkpoint interval",
      "DEM fingering/Snapshot interval", "DEM fingering/Snapshots", "DEM/Threads", "DEM/Prefetch",
      "Output directory"};

    const char *state_file      = "dem-fingering-state.ckp";
    const char *parameters_file = "dem-fingering-state-parameters.txt";

    /// The FNV-1a checksum of the parameters file's text as the state's
    /// extras hold it (two exact 32-bit halves).
    const char         *parameters_checksum_key = "parameters/fnv1a";
    std::vector<double> checksum_of(const std::string &text)
    {
      const std::uint64_t h = fnv1a(text.data(), text.size());
      return {double(h >> 32), double(h & 0xffffffffu)};
    }

    std::string fmt(double x, int precision = 4)
    {
      std::ostringstream s;
      s << std::setprecision(precision) << x;
      return s.str();
    }

    /// The settled, agitated run's own numbers that a checkpoint carries besides the DEM state.
    struct RunState
    {
      double      t0 = 0;            ///< [s] system time at which the agitation started
      double      phi_bulk = 0;      ///< settled bulk solid fraction of the gas model
      double      time_step = 0;     ///< [s] the automatic step, before fitting it to the samples
      bool        settled = false;
      double      settling_time = 0; ///< [s]
      std::size_t per_sample = 1;    ///< steps per output interval
      std::size_t next_sample = 1;   ///< the sample being computed (1 = the first after t0)
      std::size_t done = 0;          ///< its steps already done
      int         n_snap = 0;
      double      next_snapshot = 0, next_checkpoint = 0; ///< [s] agitated time
      double      wall_before = 0;   ///< [s] wall time of the runs before a resume

      /// Every field once, with its checkpoint key: save and restore walk the same list.
      template <class State, class Visit>
      static void for_each_field(State &s, Visit &&visit)
      {
        visit("t0", s.t0), visit("phi_bulk", s.phi_bulk), visit("time_step", s.time_step);
        visit("settled", s.settled), visit("settling_time", s.settling_time);
        visit("per_sample", s.per_sample), visit("next_sample", s.next_sample), visit("done", s.done);
        visit("n_snap", s.n_snap), visit("next_snapshot", s.next_snapshot);
        visit("next_checkpoint", s.next_checkpoint), visit("wall_before", s.wall_before);
      }
      void save(dem::CheckpointExtras &x) const
      {
        for_each_field(*this, [&](const char *key, const auto &value) {
          x[std::string("run/") + key] = {double(value)};
        });
      }
      void restore(const dem::CheckpointExtras &x, const std::filesystem::path &file)
      {
        for_each_field(*this, [&](const char *key, auto &value) {
          const auto it = x.find(std::string("run/") + key);
          if (it == x.end() || it->second.size() != 1 || !std::isfinite(it->second[0]))
            throw InputError("Resume from checkpoint: " + file.string() + " lacks 'run/" + key +
                             "': not a checkpoint of this version of dem_fingering");
          using T = std::decay_t<decltype(value)>;
          if constexpr (std::is_same_v<T, bool>)
            value = it->second[0] != 0;
          else
            value = T(it->second[0]);
        });
      }
    };

    class DemFingeringScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      DemFingeringParameters  c;
      dem::DemParameters dem_prm;
      std::map<std::string, std::string> parameters; ///< result_parameters() of this run

      int    up() const { return dem_prm.settings.dimension == 2 ? 1 : 2; }
      double light_diameter() const { return dem_prm.sizes[0].diameter; }
      double largest_diameter() const
      {
        return std::max(dem_prm.sizes[0].largest(), dem_prm.sizes[1].largest());
      }
      /// [m] Minimum wavelength, or 8 diameters of the larger medium (the
      /// resolution of the particle interface).
      double minimum_wavelength() const
      {
        return c.fit.minimum_wavelength > 0 ? c.fit.minimum_wavelength : 8 * largest_diameter();
      }
      /// Fill solid fraction, or its default for disks or spheres.
      double fill_fraction() const
      {
        return c.fill_fraction > 0 ? c.fill_fraction : dem_prm.settings.dimension == 2 ? 0.82 : 0.6;
      }
      /// [m or m^2] The floor's extent: the width, times the depth in 3D.
      double floor_extent() const { return dem_prm.settings.dimension == 2 ? c.width : c.width * c.depth; }
      void          check_container_holds_grains() const;
      FingeringGrid grid(double x_lo, double x_hi, double z_lo, double z_hi, int upper_type) const;
      void          add_sample(Record &r, const cg::Snapshot &frame, const FingeringGrid &g, double t, double offset,
                               std::uint64_t step, double kinetic, double pressure_drop, double weight, std::size_t lost,
                               double wall) const;
      void          write_all(RunContext &ctx, const Record &r) const;

      // Mode dump.
      void analyse_dumps(RunContext &ctx, Record &r);

      // Mode simulate, in its phases.
      void simulate(RunContext &ctx, Record &r);
      void setup(RunContext &ctx, Record &r);
      void resume(RunContext &ctx, Record &r);
      void settle(RunContext &ctx);
      void start_gas(RunContext &ctx);
      void start_series(RunContext &ctx, Record &r);
      void agitate(RunContext &ctx, Record &r);
      void advance_one_sample(Progress &progress);
      void finish(RunContext &ctx, const Record &r);
      // What the phases share.
      double          wall() const;
      dem::DemSystem &sys() { return container->system; }
      void            record(Record &r, const cg::Snapshot &frame);
      void            snapshot(RunContext &ctx, const cg::Snapshot &frame, double t);
      void            write_checkpoint(RunContext &ctx, const Record &r, RunState now);
      void            write_checkpoint_and_series(RunContext &ctx, const Record &r, const RunState &now);

      // The state of a simulated state.
      std::chrono::steady_clock::time_point  start;
      RunState                               state;
      std::optional<dem::FingeringContainer> container;
      /// The text of the parameters file beside the state: this run's, or
      /// on a resume the checkpoint's (kept as it is, its checksum in the state).
      std::string                            parameters_text;
      bool                                   parameters_written = false;
      dem::GasMeanFieldOptions              gs;
      std::optional<dem::GasMeanField>       gas;
      double                                 U_mf_light = 0, U_mf_heavy = 0;
      FingeringGrid                          sample_grid;
      std::optional<io::PvdCollection>       pvd;
      std::size_t                            per_gas = 1, n_samples = 0;
    };

    // The gas' entries were dem_fingering's own until the continuum shared them.
    const std::vector<MovedEntry> &moved_gas_entries()
    {
      static const std::vector<MovedEntry> moved = [] {
        std::vector<MovedEntry> m;
        for (const char *e : {"Vibration amplitude", "Vibration frequency", "Superficial velocity",
                              "Superficial velocity over U_mf", "Gas density", "Gas viscosity", "Gas flow"})
          m.push_back({std::string("DEM fingering/") + e, std::string("Fluidization/") + e});
        return m;
      }();
      return moved;
    }

    void DemFingeringScene::declare_parameters(ParameterHandler &prm) const
    {
      using Patterns::Bool;
      using Patterns::Double;
      using Patterns::Integer;
      using Patterns::Selection;
      prm.enter_subsection("DEM fingering");
      prm.declare_entry("Mode", "simulate", Selection("simulate|dump"),
                        "[-] simulate: run our DEM; dump: analyse a species-tagged LIGGGHTS/LAMMPS atom dump series "
                        "(Dump files) with the same analysis instead.");
      prm.declare_entry("Width", "0.2", Double(1e-4, 100),
                        "[m] Container width l_x between the side walls (thesis: 200 mm).");
      prm.declare_entry("Depth", "0.01", Double(1e-5, 100),
                        "[m] With DEM/Dimension = 3: the slab's thickness l_y between front and back walls (thesis: "
                        "10 mm). 2D disks take DEM/Disk thickness instead.");
      prm.declare_entry("Light layer height", "0.1", Double(1e-4, 100),
                        "[m] Settled thickness of the light-large layer (DEM/Species 1); the particle count is Fill "
                        "solid fraction x area x height / mean particle volume (thesis: 100 mm each).");
      prm.declare_entry("Heavy layer height", "0.1", Double(1e-4, 100),
                        "[m] Settled thickness of the heavy-small layer (DEM/Species 2).");
      prm.declare_entry("Layering", "heavy over light", Selection("heavy over light|light over heavy"),
                        "[-] Which medium is inserted on top (light over heavy is the stable control).");
      prm.declare_entry("Fill solid fraction", "0", Double(0, 0.95),
                        "[-] Solid fraction that turns the layer heights into particle counts; 0: 0.82 for disks, "
                        "0.6 for spheres.");
      prm.declare_entry("Gas cell size", "5e-3", Double(1e-5, 10),
                        "[m] Edge of the mean-field gas cells (thesis' CFD cells: 5 mm).");
      prm.declare_entry("Gas update interval", "1e-3", Double(1e-7, 10),
                        "[s] The void fractions and pressures of the gas cells are recomputed this often.");
      prm.declare_entry("Pressure gradient force", "true", Bool(),
                        "[-] The gas force on a particle is its Koch-Hill drag plus -V grad p (thesis Eq. 6.6); "
                        "false: drag only.");
      prm.declare_entry("Settling time", "2", Double(0.01, 1e4),
                        "[s] Longest settling of the inserted layers (damped, no gas, no vibration).");
      prm.declare_entry("End time", "5", Double(1e-6, 1e6), "[s] Agitated time simulated after settling.");
      prm.declare_entry("Output interval", "0.1", Double(1e-6, 1e6),
                        "[s] The interface, spectrum and pressure are sampled every this long; a multiple of the "
                        "vibration period samples every time at the same phase.");
      prm.declare_entry("Snapshot interval", "1", Double(0, 1e6),
                        "[s] VTU particle snapshots (dem-fingering.pvd) and species-coloured PNGs every this long "
                        "(0: first and last only).");
      prm.declare_entry("CG width", "0", Double(0, 1),
                        "[m] Standard deviation of the Gaussian CG kernel; 0: half the light diameter.");
      prm.declare_entry("Grid spacing", "0", Double(0, 1),
                        "[m] Cell edge of the CG grid of the heavy-fraction field; 0: the light diameter.");
      prm.declare_entry("Spectrum from", "equivalent height", Selection("equivalent height|contour"),
                        "[-] What the spectrum transforms: the equivalent height z_top - integral of c dz of every "
                        "column (robust to a smeared, noisy interface), or the 0.5 contour.");
      prm.declare_entry("Wall margin", "0", Double(0, 100),
                        "[m] Columns closer than this to a side wall are left out of the interface analysis.");
      prm.declare_entry("Snapshots", "6", Integer(1, 100),
                        "[-] Interface snapshots in dem-fingering-interface.png.");
      prm.declare_entry("Checkpoint interval", "0", Double(0, 1e6),
                        "[s] Agitated time between restart checkpoints (dem-fingering-state.ckp, at the next output "
                        "time), and one of the settled bed before the agitation starts; 0: only at the end and when "
                        "stopped by SIGINT/SIGTERM, which always write one.");
      prm.declare_entry("Resume from checkpoint", "false", Bool(),
                        "[-] Continue the run whose checkpoint is in the output directory, to a later End time; "
                        "the result equals the uninterrupted run's. Only End time, the snapshot and checkpoint "
                        "intervals, DEM/Threads and DEM/Prefetch may differ from the run that wrote it.");
      declare_fingering_fit_parameters(prm);
      prm.declare_entry("Seed", "1", Integer(0, 1 << 30), "[-] Random seed of the insertion.");
      prm.declare_entry("Dump files", "", Patterns::Anything(),
                        "[-] Mode dump: comma-separated LIGGGHTS/LAMMPS atom dumps (dump custom with id type x y z "
                        "radius and mass; any number of frames each), in time order.");
      prm.declare_entry("Contact dump files", "", Patterns::Anything(),
                        "[-] Mode dump: optional local contact dumps (id1 id2 fx fy fz ...) of the same steps; "
                        "without them the interface pressure is the kinetic part only.");
      prm.declare_entry("Dump timestep", "0", Double(0, 1),
                        "[s] Mode dump: time per step for dumps without ITEM: TIME.");
      prm.declare_entry("Dump upper type", "2", Integer(1, 1000),
                        "[-] Mode dump: the particle type of the medium that starts on top (its fraction is the "
                        "field whose 0.5 contour is the interface).");
      prm.leave_subsection();
      declare_yield_criterion_parameters(prm);
      fluidization::GasParameters::declare_parameters(prm);
      declare_moved_entries(prm, moved_gas_entries());
      dem::DemParameters::declare_parameters(prm);
    }

    std::vector<std::string> file_list(const std::string &s)
    {
      std::vector<std::string> out;
      for (const std::string &f : dealii::Utilities::split_string_list(s))
        if (!f.empty())
          out.push_back(f);
      return out;
    }

    void DemFingeringScene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("DEM fingering");
      c.dump_mode               = prm.get("Mode") == "dump";
      c.width                   = prm.get_double("Width");
      c.depth                   = prm.get_double("Depth");
      c.light_height            = prm.get_double("Light layer height");
      c.heavy_height            = prm.get_double("Heavy layer height");
      c.heavy_on_top            = prm.get("Layering") == "heavy over light";
      c.fill_fraction           = prm.get_double("Fill solid fraction");
      c.gas_cell                = prm.get_double("Gas cell size");
      c.gas_update              = prm.get_double("Gas update interval");
      c.pressure_gradient_force = prm.get_bool("Pressure gradient force");
      c.settling_time           = prm.get_double("Settling time");
      c.end_time                = prm.get_double("End time");
      c.output_interval         = prm.get_double("Output interval");
      c.snapshot_interval       = prm.get_double("Snapshot interval");
      c.cg_width                = prm.get_double("CG width");
      c.grid_spacing            = prm.get_double("Grid spacing");
      c.spectrum_from_contour   = prm.get("Spectrum from") == "contour";
      c.wall_margin             = prm.get_double("Wall margin");
      c.snapshots               = unsigned(prm.get_integer("Snapshots"));
      c.checkpoint_interval     = prm.get_double("Checkpoint interval");
      c.resume                  = prm.get_bool("Resume from checkpoint");
      c.fit                     = parse_fingering_fit_parameters(prm);
      c.seed                    = unsigned(prm.get_integer("Seed"));
      c.dump_files              = file_list(prm.get("Dump files"));
      c.contact_files           = file_list(prm.get("Contact dump files"));
      c.dump_timestep           = prm.get_double("Dump timestep");
      c.dump_upper_type         = prm.get_integer("Dump upper type");
      prm.leave_subsection();
      apply_moved_entries(prm, moved_gas_entries());
      c.bed.parse_parameters(prm);
      const YieldCriterionParameters yield = parse_yield_criterion_parameters(prm);
      c.yield_mu_s     = yield.static_friction_or(thesis_static_friction); // no mu(I) law in the DEM
      c.yield_critical = yield.critical_value;
      dem_prm.parse_parameters(prm);
      parameters = scene_checkpoint::result_parameters(prm, resumable_entries);

      if (c.resume && c.dump_mode)
        throw InputError("DEM fingering/Resume from checkpoint: Mode = dump has nothing to resume (it reads "
                         "finished dumps)");
      if (dem_prm.species.size() != 2)
        throw InputError("DEM/Number of species: dem_fingering takes 2 (Species 1 the light-large medium, "
                         "Species 2 the heavy-small one), got " + std::to_string(dem_prm.species.size()));
      const int    dim = dem_prm.settings.dimension;
      const Vector3 gv = dem_prm.settings.gravity;
      if (!(gv[up()] < 0) || std::abs(gv[up()]) < 0.999 * gv.norm())
        throw InputError(std::string("DEM/Gravity: dem_fingering needs gravity along -") + (dim == 2 ? "y" : "z") +
                         " (the up axis of a " + std::to_string(dim) + "D run)");
      if (dim == 2 && !dem_prm.settings.disks)
        throw InputError("DEM/Two-dimensional particles: dem_fingering's 2D runs take disks (the gas cell volumes "
                         "use their thickness)");
      if (c.output_interval > c.end_time)
        throw InputError("DEM fingering/Output interval (" + fmt(c.output_interval) + " s) must not exceed End time (" +
                         fmt(c.end_time) + " s)");
      if (!c.dump_mode)
        check_container_holds_grains();
      if (2 * c.wall_margin >= c.width)
        throw InputError("DEM fingering/Wall margin: must be < Width/2 (" + fmt(c.width / 2) + " m)");
      if (c.dump_mode)
        {
          if (c.dump_files.empty())
            throw InputError("DEM fingering/Dump files: Mode = dump needs at least one atom dump");
          for (const auto *list : {&c.dump_files, &c.contact_files})
            for (const std::string &f : *list)
              if (!std::filesystem::is_regular_file(f))
                throw InputError("DEM fingering/" + std::string(list == &c.dump_files ? "Dump files" : "Contact dump files") +
                                 ": no such file '" + f + "'");
        }
    }

    // A container narrower than a grain failed as numerically (exit 3, a
    // grain overlapping both side walls), one without a grain at the
    // time-step estimate: both are bad input, refused before the run.
    void DemFingeringScene::check_container_holds_grains() const
    {
      const double d = largest_diameter();
      const auto   two_grains = [&](const char *entry, double size) {
        if (size < 2 * d)
          throw InputError(std::string("DEM fingering/") + entry + " = " + fmt(size) + " m: the container must hold "
                           "at least two grain diameters of the largest species, 2 x " + fmt(d) + " m = " +
                           fmt(2 * d) + " m (DEM/Species i/Diameter x (1 + Polydispersity))");
      };
      two_grains("Width", c.width);
      if (dem_prm.settings.dimension == 3)
        two_grains("Depth", c.depth);
      const char  *entry[2]  = {"Light layer height", "Heavy layer height"};
      const double height[2] = {c.light_height, c.heavy_height};
      for (int s = 0; s < 2; ++s)
        if (dem::layer_count(fill_fraction(), floor_extent(), height[s], dem_prm.sizes[s], dem_prm.settings.dimension) == 0)
          throw InputError("DEM fingering/" + std::string(entry[s]) + " = " + fmt(height[s]) + " m holds no grain of "
                           "DEM/Species " + std::to_string(s + 1) + " (diameter " + fmt(dem_prm.sizes[s].diameter) +
                           " m) at the Fill solid fraction " + fmt(fill_fraction()) +
                           ": make the layer or the Fill solid fraction larger");
    }

    FingeringGrid DemFingeringScene::grid(double x_lo, double x_hi, double z_lo, double z_hi, int upper_type) const
    {
      FingeringGrid g;
      g.dimension             = dem_prm.settings.dimension;
      g.x_lo                  = x_lo, g.x_hi = x_hi, g.z_lo = z_lo, g.z_hi = z_hi;
      g.y_lo                  = 0, g.y_hi = c.depth;
      g.spacing               = c.grid_spacing > 0 ? c.grid_spacing : light_diameter();
      g.width                 = c.cg_width > 0 ? c.cg_width : 0.5 * light_diameter();
      g.upper_type            = upper_type;
      g.disk_thickness        = dem_prm.settings.disk_thickness;
      g.spectrum_from_contour = c.spectrum_from_contour;
      g.wall_margin           = c.wall_margin;
      return g;
    }

    void DemFingeringScene::add_sample(Record &r, const cg::Snapshot &frame, const FingeringGrid &g, double t,
                                       double offset, std::uint64_t step, double kinetic, double pressure_drop,
                                       double weight, std::size_t lost, double wall) const
    {
      const FingeringSampleResult s = calibration::sample_fingering(frame, g, offset);
      if (r.times.empty())
        r.solid_fraction0 = s.solid_fraction;
      const double amplitude = analysis::interface_amplitude(s.profile);
      // The linear-regime cut of the analysis compares the peak-to-peak
      // height with the dominant wavelength; a particle interface's raw
      // peak-to-peak is grain-scale noise (about a diameter at rest), so
      // the cut sees the interface averaged over half the shortest
      // wavelength the analysis resolves.
      const double smoothed = analysis::smoothed_peak_to_peak(s.profile, 0.25 * minimum_wavelength());
      const double mean     = analysis::mean_height(s.profile);
      // Y now, with the wavelength of the largest mode now.
      stability::YieldInput yi;
      yi.rho_H = dem_prm.species[1].density, yi.rho_L = dem_prm.species[0].density;
      yi.phi = s.solid_fraction, yi.g = dem_prm.settings.gravity.norm(), yi.mu_s = c.yield_mu_s;
      yi.Y_c      = c.yield_critical;
      yi.lambda_c = analysis::dominant_wavelength(s.spectrum);
      const double Y = stability::yield_parameter(yi, s.pressure);
      r.times.push_back(t);
      r.spectra.push_back(s.spectrum);
      r.profiles.push_back(s.profile);
      r.pressure.push_back(s.pressure);
      r.amplitude.push_back(smoothed);
      r.raw_amplitude.push_back(amplitude);
      r.statistics.add_row({t, double(step), offset, mean, amplitude, smoothed, s.mean_height_upper, s.mean_height_lower,
                            s.solid_fraction, kinetic, pressure_drop, weight, s.pressure, s.kinetic_pressure_upper,
                            s.kinetic_pressure_lower, std::isfinite(Y) ? Y : -1.0,
                            double(lost), wall});
      for (std::size_t i = 0; i < s.profile.x.size(); ++i)
        r.interface.add_row({t, s.profile.x[i], s.profile.z[i]});
      for (std::size_t m = 0; m < s.spectrum.k.size(); ++m)
        r.spectrum.add_row({t, s.spectrum.k[m], s.spectrum.amplitude[m]});
    }

    void DemFingeringScene::write_all(RunContext &ctx, const Record &r) const
    {
      io::Json &s = ctx.summary();
      if (ctx.is_root())
        r.write_series(ctx.output_dir());
      s["samples"] = r.times.size();
      if (r.times.empty())
        return;
      s["interface_amplitude_initial_m"] = r.raw_amplitude.front();
      s["interface_amplitude_final_m"]   = r.raw_amplitude.back();
      s["interface_amplitude_smoothed_initial_m"] = r.amplitude.front();
      s["interface_amplitude_smoothed_final_m"]   = r.amplitude.back();
      s["bulk_solid_fraction"]           = r.solid_fraction0;
      const std::vector<double> hu = r.statistics.column("mean_height_upper_m"),
                                hl = r.statistics.column("mean_height_lower_m");
      s["mean_height_difference_initial_m"] = hu.front() - hl.front();
      s["mean_height_difference_final_m"]   = hu.back() - hl.back();
      // The agitation of the grains against the continuum's closure for it
      // (the upper medium's kinetic pressure φ ρ_p (A ω)²/2 at this bed's φ).
      s["kinetic_pressure_upper_mean_Pa"] = analysis::mean(r.statistics.column("kinetic_pressure_upper_Pa"));
      s["kinetic_pressure_lower_mean_Pa"] = analysis::mean(r.statistics.column("kinetic_pressure_lower_Pa"));
      fluidization::Grains upper;
      upper.particle_density = dem_prm.species[1].density;
      upper.solid_fraction   = r.solid_fraction0;
      s["agitation_pressure_closure_Pa"] =
        fluidization::vibration_agitation_pressure(upper, c.bed.vibration_amplitude, c.bed.vibration_frequency);
      if (r.times.size() < 2)
        {
          s["fit"] = "one sample: nothing to fit";
          return;
        }
      FingeringReportOptions o;
      o.fit = c.fit;
      // Default: 8 particle diameters (of the larger medium), the
      // resolution of the particle interface.
      o.fit.minimum_wavelength = minimum_wavelength();
      o.plot_prefix            = "dem-fingering";
      o.snapshots              = c.snapshots;
      o.yield.rho_H            = dem_prm.species[1].density;
      o.yield.rho_L            = dem_prm.species[0].density;
      o.yield.phi              = r.solid_fraction0;
      o.yield.g                = dem_prm.settings.gravity.norm();
      o.yield.mu_s             = c.yield_mu_s;
      o.yield.Y_c              = c.yield_critical;
      const FingeringReport rep =
        write_fingering_report(ctx, {r.times, r.spectra, r.profiles, r.pressure, r.amplitude}, FingeringTheory{}, o);
      const auto &fa = rep.analysis;
      ctx.log() << "dem_fingering: " << r.times.size() << " samples; interface peak-to-peak "
                << fmt(1e3 * r.raw_amplitude.front()) << " -> " << fmt(1e3 * r.raw_amplitude.back()) << " mm ("
                << fmt(1e3 * r.amplitude.front()) << " -> " << fmt(1e3 * r.amplitude.back()) << " mm smoothed); "
                << (fa.growing ? "fastest growing lambda = " + fmt(1e3 / fa.k[fa.mode_c]) + " mm, n = " +
                                   fmt(fa.fits[fa.mode_c].growth_rate) + " 1/s, onset " +
                                   fmt(fa.fits[fa.mode_c].onset_time) + " s" :
                                 std::string("no growing mode") + (fa.why_not.empty() ? "" : " (" + fa.why_not + ")"))
                << "\n";
    }

    /// Particles coloured by species (heavy dark, light pale), container frame.
    void particle_png(const std::filesystem::path &file, const cg::Snapshot &frame, int heavy_type, int up,
                      double offset, double t)
    {
      std::vector<double> xh, zh, xl, zl;
      for (const cg::Particle &q : frame.particles)
        {
          const double x = 1e3 * q.position[0], z = 1e3 * (q.position[up] - offset);
          if (q.type == heavy_type)
            xh.push_back(x), zh.push_back(z);
          else
            xl.push_back(x), zl.push_back(z);
        }
      std::ostringstream title;
      title << "Particles at t = " << t << " s";
      io::Plot p(title.str(), "x [mm]", "z [mm]");
      p.add({"heavy", xh, zh, "k."});
      p.add({"light", xl, zl, "y."});
      p.write_png(file);
    }

    double DemFingeringScene::wall() const
    {
      return state.wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    void DemFingeringScene::simulate(RunContext &ctx, Record &r)
    {
      start = std::chrono::steady_clock::now();
      setup(ctx, r);
      if (c.resume)
        ctx.log() << "dem_fingering: resumed from " << state_file << " at t = " << fmt(sys().time() - state.t0)
                  << " s, step " << sys().step_count() << ", " << sys().particles().size() << " particles\n";
      else
        settle(ctx);
      start_gas(ctx);
      start_series(ctx, r);
      agitate(ctx, r);
    }

    /// The container and its bed (inserted, or loaded from the checkpoint
    /// on a resume), the summary of the setup and the gas grid's settings.
    void DemFingeringScene::setup(RunContext &ctx, Record &r)
    {
      const int                      dim = dem_prm.settings.dimension, ua = up();
      dem::FingeringContainerGeometry geometry;
      geometry.width               = c.width;
      geometry.depth               = c.depth;
      geometry.light_height        = c.light_height;
      geometry.heavy_height        = c.heavy_height;
      geometry.fill_fraction       = fill_fraction();
      geometry.heavy_on_top        = c.heavy_on_top;
      geometry.vibration_amplitude = c.bed.vibration_amplitude;
      container.emplace(dem::build_fingering_container(geometry, dem_prm));
      parameters_text    = scene_checkpoint::as_lines(parameters);
      parameters_written = c.resume; // a resumed run keeps the checkpoint's file
      if (c.resume)
        resume(ctx, r);
      else
        {
          std::mt19937_64 rng(c.seed);
          dem::insert_layered_bed(sys(), container->bed, rng);
          state.time_step = sys().time_step();
        }
      io::Json &s            = ctx.summary();
      s["dimension"]         = dim;
      s["particles_light"]   = container->light.count;
      s["particles_heavy"]   = container->heavy.count;
      s["layering"]          = c.heavy_on_top ? "heavy over light" : "light over heavy";
      s["time_step_s"]       = state.time_step;
      s["friction_light"]    = dem_prm.species[0].friction;
      s["friction_heavy"]    = dem_prm.species[1].friction;
      s["peak_acceleration_Gamma"] = c.bed.vibration_amplitude * std::pow(2 * M_PI * c.bed.vibration_frequency, 2) / dem_prm.settings.gravity.norm();
      gs.gas                     = c.bed.gas;
      gs.cell_size               = c.gas_cell;
      gs.lo                      = container->lo;
      gs.hi                      = container->hi;
      gs.hi[ua]                  = std::min(container->top, 2 * geometry.bed_height() + 20 * largest_diameter());
      gs.pressure_gradient_force = c.pressure_gradient_force;
      gs.flow                    = c.bed.flow;
      if (dim == 2)
        gs.lo[2] = 0, gs.hi[2] = 0;
    }

    /// Before anything is written: a checkpoint of this scene, written with
    /// the same result-relevant parameters, and time left to run; then the
    /// DEM state, the run's numbers and the record from it.
    void DemFingeringScene::resume(RunContext &ctx, Record &r)
    {
      const std::filesystem::path state_path = ctx.path(state_file);
      if (const std::size_t n = io::remove_stale_temporaries(ctx.output_dir()))
        ctx.log() << "dem_fingering: removed " << n << " temporary file(s) of the interrupted run\n";
      const std::filesystem::path prm_path = ctx.path(parameters_file);
      std::ifstream               in(prm_path);
      if (!in)
        throw InputError("DEM fingering/Resume from checkpoint: no " + prm_path.string() +
                         " (a simulated dem_fingering run writes it with its checkpoint)");
      const std::string then((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      scene_checkpoint::require_same_parameters(parameters, then, prm_path, resumable_entries);
      // The state holds the time step fitted to the output interval.
      const dem::CheckpointExtras x = sys().load_checkpoint(state_path);
      // The state's own checksum covers the parameters file's: an
      // edited file (a Seed changed there and on the command line)
      // would resume the old state as if made with the new value.
      if (const auto it = x.find(parameters_checksum_key); it == x.end() || it->second != checksum_of(then))
        throw InputError("DEM fingering/Resume from checkpoint: " + prm_path.string() + " is not the parameters "
                         "file the checkpoint " + state_path.string() + " was written with (its checksum differs: "
                         "edited or replaced?); a checkpoint resumes only with the parameters that made it");
      parameters_text = then;
      state.restore(x, state_path);
      r.restore(x, state_path);
      if (!(sys().time() - state.t0 < c.end_time * (1 - 1e-12)))
        throw InputError("DEM fingering/End time = " + fmt(c.end_time) + " s is not after the time of the "
                         "checkpoint " + state_path.string() + " (t = " + fmt(sys().time() - state.t0) +
                         " s): nothing is left to compute; set a later End time");
    }

    /// The inserted layers settle (damped, no gas, no vibration), the
    /// vibration starts, the gas model's bulk solid fraction of the settled
    /// bed, and the time step is fitted to the output interval.
    void DemFingeringScene::settle(RunContext &ctx)
    {
      const int dim = dem_prm.settings.dimension;
      ctx.log() << "dem_fingering: " << dim << "D, " << container->light.count << " light + "
                << container->heavy.count << " heavy " << (dim == 2 ? "disks" : "spheres")
                << ", dt = " << fmt(state.time_step) << " s; settling\n";
      dem::SettleOptions so;
      so.maximum_time      = c.settling_time;
      so.minimum_time      = std::min(0.1, 0.5 * c.settling_time);
      so.kinetic_threshold = 1e-8;
      // Settling a 3D slab takes minutes: show it (the longest it may take).
      Progress settling("dem_fingering settling", c.settling_time, ctx.is_root());
      so.on_check = [&](double t, double ratio) {
        settling.update(t, "t = " + fmt(t) + " s, kinetic ratio " + fmt(ratio) + " (at rest below " +
                             fmt(so.kinetic_threshold) + ")");
      };
      const dem::SettleResult sr = dem::settle(sys(), so);
      settling.finish();
      state.settled = sr.settled, state.settling_time = sr.time;
      dem::start_vibration(sys(), c.bed.vibration_amplitude, c.bed.vibration_frequency, up());
      state.t0 = sys().time();
      dem::GasMeanField probe(sys(), gs);
      probe.update(sys());
      state.phi_bulk = dem::bulk_solid_fraction(sys(), probe);
      // Samples land on multiples of the output interval: the DEM shortens its step to fit.
      state.per_sample      = dem::fit_time_step(sys(), c.output_interval);
      state.next_snapshot   = c.snapshot_interval;
      state.next_checkpoint = c.checkpoint_interval;
    }

    /// The gas at its superficial velocity (a multiple of the heavy
    /// medium's U_mf at the settled bulk solid fraction, or as given), its
    /// force on the particles, and its figures in the summary.
    void DemFingeringScene::start_gas(RunContext &ctx)
    {
      io::Json &s          = ctx.summary();
      s["settled"]         = state.settled;
      s["settling_time_s"] = state.settling_time;
      const double phi_bulk = state.phi_bulk;
      const double gn       = dem_prm.settings.gravity.norm();
      const double grav     = c.pressure_gradient_force ? gn * (1 - phi_bulk) : gn;
      U_mf_light = dem::minimum_fluidization_velocity(light_diameter(), dem_prm.species[0].density, phi_bulk, grav,
                                                      c.bed.gas);
      U_mf_heavy = dem::minimum_fluidization_velocity(dem_prm.sizes[1].diameter, dem_prm.species[1].density,
                                                      phi_bulk, grav, c.bed.gas);
      gs.superficial_velocity =
        c.bed.velocity_over_umf > 0 ? c.bed.velocity_over_umf * U_mf_heavy : c.bed.superficial_velocity;
      s["gas_solid_fraction"]           = phi_bulk;
      s["U_mf_light_m_per_s"]           = U_mf_light;
      s["U_mf_heavy_m_per_s"]           = U_mf_heavy;
      s["superficial_velocity_m_per_s"] = gs.superficial_velocity;
      s["U_over_U_mf_light"]            = gs.superficial_velocity / U_mf_light;
      s["U_over_U_mf_heavy"]            = gs.superficial_velocity / U_mf_heavy;
      gas.emplace(sys(), gs);
      gas->update(sys());
      if (gs.superficial_velocity > 0 && c.resume)
        sys().restore_external_force(gas->external_force());
      else if (gs.superficial_velocity > 0)
        sys().set_external_force(gas->external_force());
    }

    /// The analysis grid, the snapshot series (continued on a resume) and,
    /// on a fresh run, the first sample and snapshot of the settled bed.
    void DemFingeringScene::start_series(RunContext &ctx, Record &r)
    {
      const double bed = c.light_height + c.heavy_height;
      sample_grid      = grid(0, c.width, 0, bed * 1.6 + 10 * largest_diameter(), c.heavy_on_top ? 2 : 1);
      per_gas   = std::max<std::size_t>(1, std::size_t(std::lround(c.gas_update / sys().time_step())));
      n_samples = std::size_t(std::llround(c.end_time / c.output_interval));
      std::filesystem::create_directories(ctx.path("snapshots"));
      // A resumed run continues the series up to its checkpoint's snapshots.
      pvd.emplace(io::PvdCollection::resume(ctx.path("dem-fingering.pvd"), c.resume ? state.n_snap : 0));
      if (c.resume)
        return;
      const cg::Snapshot first = calibration::dem_snapshot(sys());
      record(r, first);
      snapshot(ctx, first, 0.0);
      ctx.log() << "  settled in " << fmt(state.settling_time) << " s (" << (state.settled ? "at rest" : "time limit")
                << "), bulk solid fraction " << fmt(state.phi_bulk, 3)
                << (dem_prm.settings.dimension == 2 ? " (3D-equivalent)" : "") << "; U = "
                << fmt(gs.superficial_velocity, 3) << " m/s, U_mf light " << fmt(U_mf_light, 3) << ", heavy "
                << fmt(U_mf_heavy, 3) << " m/s\n";
      // The settled bed is the first checkpoint of a run that keeps
      // them: the thesis' slab takes ~40 min to settle, which a run
      // stopped before its first periodic checkpoint would repeat.
      if (c.checkpoint_interval > 0)
        write_checkpoint_and_series(ctx, r, state);
    }

    /// The agitated run: a sample every output interval, snapshots and
    /// checkpoints at their intervals, the end state checkpointed.
    void DemFingeringScene::agitate(RunContext &ctx, Record &r)
    {
      Progress progress("dem_fingering", c.end_time, ctx.is_root());
      try
        {
          for (; state.next_sample <= n_samples; ++state.next_sample, state.done = 0)
            {
              advance_one_sample(progress);
              const cg::Snapshot frame = calibration::dem_snapshot(sys());
              record(r, frame);
              const double t = sys().time() - state.t0;
              if ((c.snapshot_interval > 0 && t >= state.next_snapshot * (1 - 1e-9)) || state.next_sample == n_samples)
                {
                  snapshot(ctx, frame, t);
                  while (state.next_snapshot <= t * (1 + 1e-9) && c.snapshot_interval > 0)
                    state.next_snapshot += c.snapshot_interval;
                }
              if (c.checkpoint_interval > 0 && t >= state.next_checkpoint * (1 - 1e-9) && state.next_sample < n_samples)
                {
                  while (state.next_checkpoint <= t * (1 + 1e-9))
                    state.next_checkpoint += c.checkpoint_interval;
                  // The sample is complete: the resumed run starts the next one.
                  RunState next = state;
                  ++next.next_sample, next.done = 0;
                  write_checkpoint_and_series(ctx, r, next);
                }
            }
        }
      catch (const NumericalFailure &)
        {
          // The last good checkpoint stays (the state now is not good).
          ctx.summary()["steps"]       = sys().step_count();
          ctx.summary()["wall_time_s"] = wall();
          write_all(ctx, r);
          throw;
        }
      catch (const Interrupted &)
        {
          // Mid-sample: the checkpoint holds how far the sample got.
          finish(ctx, r);
          throw;
        }
      progress.finish();
      ctx.summary()["lost_particles"] = sys().lost_particles().size();
      // The end state too, so that the run can be extended to a later End time.
      finish(ctx, r);
    }

    /// The steps of the sample state.next_sample from state.done on, the gas
    /// updated every Gas update interval.
    void DemFingeringScene::advance_one_sample(Progress &progress)
    {
      while (state.done < state.per_sample)
        {
          const std::size_t n = std::min(per_gas, state.per_sample - state.done);
          gas->update(sys());
          sys().run(n);
          state.done += n;
          std::ostringstream detail;
          detail << "t = " << fmt(sys().time() - state.t0) << " s, " << sys().step_count() << " steps, dP/weight "
                 << fmt(gas->pressure_drop() / gas->weight_per_area(), 3);
          progress.update(sys().time() - state.t0, detail.str());
        }
    }

    void DemFingeringScene::finish(RunContext &ctx, const Record &r)
    {
      io::Json &s           = ctx.summary();
      s["steps"]            = sys().step_count();
      s["wall_time_s"]      = wall();
      s["state_checkpoint"] = state_file;
      write_checkpoint(ctx, r, state);
      write_all(ctx, r);
    }

    void DemFingeringScene::record(Record &r, const cg::Snapshot &frame)
    {
      const double t = sys().time() - state.t0;
      add_sample(r, frame, sample_grid, t, sys().wall_motion().offset(sys().time())[up()], sys().step_count(),
                 sys().energy().kinetic, gas->pressure_drop(), gas->weight_per_area(), sys().lost_particles().size(),
                 wall());
    }

    void DemFingeringScene::snapshot(RunContext &ctx, const cg::Snapshot &frame, double t)
    {
      if (!ctx.is_root())
        return;
      const std::string name = "snapshots/particles_" + std::to_string(state.n_snap) + ".vtu";
      dem::write_vtu(ctx.path(name), sys().particles());
      pvd->add(t, name);
      particle_png(ctx.path("dem-fingering-particles-" + std::to_string(state.n_snap) + ".png"), frame, 2, up(),
                   sys().wall_motion().offset(sys().time())[up()], t);
      ++state.n_snap;
    }

    /// The parameters beside the state (both written atomically), once per
    /// run before its first state: they are the same all run long. A
    /// resumed run keeps the checkpoint's file.
    void DemFingeringScene::write_checkpoint(RunContext &ctx, const Record &r, RunState now)
    {
      if (!ctx.is_root())
        return;
      if (!parameters_written)
        {
          io::AtomicFile out(ctx.path(parameters_file));
          out.stream() << parameters_text;
          out.commit();
          parameters_written = true;
        }
      dem::CheckpointExtras x;
      x[parameters_checksum_key] = checksum_of(parameters_text);
      now.wall_before            = wall();
      now.save(x);
      r.save(x);
      sys().save_checkpoint(ctx.path(state_file), x);
    }

    /// A periodic checkpoint writes the series with it: a run killed
    /// without warning keeps them up to there.
    void DemFingeringScene::write_checkpoint_and_series(RunContext &ctx, const Record &r, const RunState &now)
    {
      write_checkpoint(ctx, r, now);
      if (ctx.is_root())
        r.write_series(ctx.output_dir());
    }

    void DemFingeringScene::analyse_dumps(RunContext &ctx, Record &r)
    {
      const auto start = std::chrono::steady_clock::now();
      const int  dim = dem_prm.settings.dimension, ua = up();
      cg::AtomDumpOptions o;
      o.dimension        = dim;
      o.timestep         = c.dump_timestep;
      o.particle_density = dem_prm.species[1].density;
      std::vector<cg::Snapshot> frames;
      for (const std::string &f : c.dump_files)
        for (cg::Snapshot &s : cg::read_atom_dump(f, o))
          frames.push_back(std::move(s));
      if (!c.contact_files.empty())
        {
          std::vector<cg::ContactFrame> contacts;
          for (const std::string &f : c.contact_files)
            for (cg::ContactFrame &cf : cg::read_contact_dump(f))
              contacts.push_back(std::move(cf));
          cg::attach_contacts(frames, contacts);
        }
      if (frames.empty())
        throw InputError("DEM fingering/Dump files: no frame in " + c.dump_files.front());
      const cg::Box &b   = frames.front().box;
      double         top = b.lo[ua];
      for (const cg::Particle &q : frames.front().particles)
        top = std::max(top, q.position[ua] + q.radius);
      FingeringGrid g = grid(b.lo[0], b.hi[0], b.lo[ua], b.lo[ua] + 1.3 * (top - b.lo[ua]), c.dump_upper_type);
      if (dim == 3)
        g.y_lo = b.lo[1], g.y_hi = b.hi[1];
      io::Json &s         = ctx.summary();
      s["dimension"]      = dim;
      s["dump_frames"]    = frames.size();
      s["particles"]      = frames.front().particles.size();
      ctx.log() << "dem_fingering: " << frames.size() << " dump frames of " << frames.front().particles.size()
                << " particles\n";
      Progress progress("dem_fingering", double(frames.size()), ctx.is_root());
      const double t0 = frames.front().time;
      try
        {
          for (std::size_t k = 0; k < frames.size(); ++k)
            {
              const cg::Snapshot &f = frames[k];
              if (k > 0 && !(f.time > frames[k - 1].time))
                throw InputError("DEM fingering/Dump files: frame times must increase (step " + std::to_string(f.step) +
                                 " at t = " + fmt(f.time) + " s follows t = " + fmt(frames[k - 1].time) +
                                 " s; set Dump timestep for dumps without ITEM: TIME)");
              add_sample(r, f, g, f.time - t0, 0.0, std::uint64_t(f.step), calibration::kinetic_energy(f), 0.0, 0.0, 0,
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
              if (ctx.is_root() && (k == 0 || k + 1 == frames.size()))
                particle_png(ctx.path("dem-fingering-particles-" + std::string(k == 0 ? "first" : "last") + ".png"), f,
                             c.dump_upper_type, ua, 0.0, f.time - t0);
              progress.update(double(k + 1));
            }
        }
      catch (const Interrupted &)
        {
          write_all(ctx, r);
          throw;
        }
      progress.finish();
      s["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      write_all(ctx, r);
    }

    void DemFingeringScene::run(RunContext &ctx)
    {
      Record r;
      ctx.summary()["mode"] = c.dump_mode ? "dump" : "simulate";
      if (c.dump_mode)
        analyse_dumps(ctx, r);
      else
        simulate(ctx, r);
    }
  } // namespace

  std::unique_ptr<Scene> make_dem_fingering_scene()
  {
    return std::make_unique<DemFingeringScene>();
  }
} // namespace granular
