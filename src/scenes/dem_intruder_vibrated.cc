// Scene `dem_intruder_vibrated`: the buoyancy on one intruder in a bed
// vibrated through its side walls (thesis ch. 4, Fig. 4.1): a box of
// (nearly) monodisperse spheres on a fixed floor, the four side walls
// vibrated sinusoidally in the horizontal plane (dem/vibrated_box.h:
// opposite walls in antiphase, adjacent ones out of phase), their friction
// with the bed an entry (0: the thesis' convection-free box; > 0: the
// walls drive convection). After the bed has filled the box under the
// vibration, the bed particle nearest the anchor is grown into the
// intruder (d_I, ρ_I) on a virtual spring (dem/intruder_spring.h); after a
// relaxation, the spring's mean extension over a window gives the lift
// F_lift = k ⟨z − z_0⟩ + m_I g (Eq. 4.8, 4.13) with its batch-means
// standard error, and a radical Voronoi tessellation of the packing every
// Voronoi interval gives the intruder's φ_I = V_I/Ṽ_I, the solid fraction
// around it and in the bulk (segregation/vibrated_box_voronoi.h), from which
// the models of segregation/buoyancy.h and slow_drag.h are evaluated;
// the coarse-grained pressure gradient of the bed before the intruder is
// made (the filling's second half, segregation/bed_pressure_gradient.h)
// times the intruder's Voronoi volume gives Eq. 4.12's hydrostatic
// buoyancy (docs/theory/segregation.md, "The vibrated-box scene").
#include <granular/analysis/series_statistics.h>
#include <granular/calibration/steady_state.h>
#include <granular/core/errors.h>
#include <granular/core/progress.h>
#include <granular/core/run_context.h>
#include <granular/core/scene.h>
#include <granular/dem/bed.h>
#include <granular/dem/chute.h>
#include <granular/dem/intruder_spring.h>
#include <granular/dem/parameters.h>
#include <granular/dem/particle_series.h>
#include <granular/dem/system.h>
#include <granular/dem/vibrated_box.h>
#include <granular/io/csv.h>
#include <granular/io/plot.h>
#include <granular/segregation/bed_mobility.h>
#include <granular/segregation/bed_pressure_gradient.h>
#include <granular/segregation/buoyancy.h>
#include <granular/segregation/slow_drag.h>
#include <granular/segregation/vibrated_box_voronoi.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

namespace granular
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;
    using dem::Vector3;

    const std::string section = "DEM intruder vibrated";
    const std::string entry   = section + "/";

    /// [d] The bed's centre, for its mean-square displacement: farther than
    /// this from every side wall at rest (the bulk φ's margin).
    constexpr double wall_margin = 2.0;
    /// [d²] The centre's horizontal MSD over the window at and above which
    /// the bed counts as fluidized: an rms displacement of a diameter, past
    /// the cage of its neighbours (docs/theory/segregation.md).
    constexpr double fluidized_msd = 1.0;

    std::string fmt(double x, int precision = 4)
    {
      std::ostringstream s;
      s << std::setprecision(precision) << x;
      return s.str();
    }

    void require_positive(double value, const std::string &name, const std::string &unit = "")
    {
      if (!(value > 0.0) || !std::isfinite(value))
        throw InputError(entry + name + " = " + fmt(value) + (unit.empty() ? "" : " " + unit) + ": must be > 0");
    }

    /// The box and its walls: sizes in bed diameters d_p.
    struct BoxEntries
    {
      double length = 10, width = 10, fill_height = 12; // [d]
      double solid_fraction = 0.6;                      // [-] for the particle count
      double amplitude = 1e-3, frequency = 0, gamma = 8, wall_friction = 0;

      static void declare(ParameterHandler &prm)
      {
        prm.declare_entry("Length", "10", Patterns::Double(), "[d] Container size along x, between the x walls at rest "
                          "(thesis: 107 mm = 30.6 d).");
        prm.declare_entry("Width", "10", Patterns::Double(), "[d] Container size along y (thesis: 30.6 d).");
        prm.declare_entry("Filling height", "12", Patterns::Double(), "[d] Nominal bed height: the particle count is "
                          "Initial solid fraction x Length x Width x Filling height / V_p (thesis: 95 mm = 27 d).");
        prm.declare_entry("Initial solid fraction", "0.6", Patterns::Double(0.1, 0.74),
                          "[-] Solid fraction the particle count is made for (the bed finds its own).");
        prm.declare_entry("Vibration amplitude", "1e-3", Patterns::Double(),
                          "[m] A of the side walls' x(t) = +-A sin(2 pi f t) (thesis: 1 mm). > 0.");
        prm.declare_entry("Vibration frequency", "0", Patterns::Double(),
                          "[Hz] f of the side walls; 0: from the Peak acceleration, f = sqrt(Gamma g / A) / 2 pi "
                          "(then Peak acceleration > 0; with f > 0 set Peak acceleration = 0). >= 0.");
        prm.declare_entry("Peak acceleration", "8", Patterns::Double(),
                          "[-] Gamma = A (2 pi f)^2 / g of the side walls (thesis: 2.51 to 60; Fig. 4.9 at 8), "
                          "used when Vibration frequency = 0.");
        prm.declare_entry("Wall friction", "0", Patterns::Double(0, 10),
                          "[-] Coulomb friction of every wall (floor and sides) with the spheres, replacing the "
                          "mean of the materials' (thesis: 0, convection-free; then on, with convection).");
      }
      void parse(ParameterHandler &prm)
      {
        length = prm.get_double("Length"), width = prm.get_double("Width");
        fill_height = prm.get_double("Filling height"), solid_fraction = prm.get_double("Initial solid fraction");
        amplitude = prm.get_double("Vibration amplitude"), frequency = prm.get_double("Vibration frequency");
        gamma = prm.get_double("Peak acceleration"), wall_friction = prm.get_double("Wall friction");
        require_positive(length, "Length", "d"), require_positive(width, "Width", "d");
        require_positive(fill_height, "Filling height", "d");
        require_positive(amplitude, "Vibration amplitude", "m");
        if (!(frequency >= 0.0) || !std::isfinite(frequency))
          throw InputError(entry + "Vibration frequency = " + fmt(frequency) + " Hz: must be > 0 (or 0: from the "
                           "Peak acceleration)");
        if (frequency == 0.0)
          require_positive(gamma, "Peak acceleration");
        else if (gamma != 0.0)
          throw InputError(entry + "Vibration frequency = " + fmt(frequency) + " Hz and " + entry +
                           "Peak acceleration = " + fmt(gamma) + " both set the vibration: set one of them to 0");
      }
      dem::SideVibration vibration(double g) const
      {
        return {amplitude, frequency > 0 ? frequency : dem::SideVibration::frequency_for(amplitude, gamma, g)};
      }
    };

    /// The intruder and its spring.
    struct IntruderEntries
    {
      double size_ratio = 2, density_ratio = 1, height = 6, stiffness = 80; // [-], [-], [d], [N/m]
      bool   all_axes = true, anchor_grown = false;

      static void declare(ParameterHandler &prm)
      {
        prm.declare_entry("Intruder diameter ratio", "2", Patterns::Double(),
                          "[-] d_I/d_p (thesis: 1.67 to 12). > 0; the intruder must fit in the box with a bed "
                          "diameter to spare on every side and 1 d below and above it in the Filling height.");
        prm.declare_entry("Intruder density ratio", "1", Patterns::Double(),
                          "[-] rho_I/rho_p, > 0. The intruder is a second species with the bed's restitution and friction.");
        prm.declare_entry("Intruder height", "6", Patterns::Double(),
                          "[d] Anchor z_0 of the spring above the floor, at the box's centre (thesis: 50 mm = 0.53 of the bed).");
        prm.declare_entry("Spring stiffness", "80", Patterns::Double(),
                          "[N/m] k of the virtual spring F_s = -k (x - x_0) (thesis: 80 N/m; the lift does not "
                          "depend on it for 5-200 N/m, Fig. 4.3). > 0.");
        prm.declare_entry("Spring axes", "all", Patterns::Selection("all|vertical"),
                          "all: the spring pulls the intruder back to its anchor along x, y and z (thesis: a spring "
                          "to the initial position); vertical: along z only, free across. The lift is the z part.");
        prm.declare_entry("Anchor", "seed", Patterns::Selection("seed|grown"),
                          "seed: the spring's anchor is where the bed sphere the intruder is grown from was (the "
                          "thesis' initial position); grown: it moves to the intruder's centre once grown (the "
                          "growth pushes the intruder up by 0.06-0.5 d for d_I = 1.5-4 d, which the bed at "
                          "Gamma = 8 takes longer than the window to undo: either anchor then biases the lift, "
                          "docs/validation/segregation.md).");
      }
      void parse(ParameterHandler &prm)
      {
        size_ratio = prm.get_double("Intruder diameter ratio"), density_ratio = prm.get_double("Intruder density ratio");
        height = prm.get_double("Intruder height"), stiffness = prm.get_double("Spring stiffness");
        all_axes = prm.get("Spring axes") == "all", anchor_grown = prm.get("Anchor") == "grown";
        require_positive(stiffness, "Spring stiffness", "N/m");
        require_positive(density_ratio, "Intruder density ratio");
        require_positive(size_ratio, "Intruder diameter ratio");
      }
      /// InputError naming the entry unless the intruder fits in the box.
      void check_fit(const BoxEntries &box, double amplitude_d) const
      {
        const double free = std::min(box.length, box.width) - 2 * amplitude_d - 2;
        if (!(size_ratio <= free))
          throw InputError(entry + "Intruder diameter ratio = " + fmt(size_ratio) + ": the intruder is larger than the box (" +
                           fmt(box.length) + " d x " + fmt(box.width) + " d less twice the amplitude and a bed diameter "
                           "on each side leaves " + fmt(free) + " d)");
        if (!(height - 0.5 * size_ratio >= 1 && height + 0.5 * size_ratio <= box.fill_height - 1))
          throw InputError(entry + "Intruder diameter ratio = " + fmt(size_ratio) + " at Intruder height = " + fmt(height) +
                           " d: the intruder must lie 1 d above the floor and 1 d below the Filling height (" +
                           fmt(box.fill_height) + " d)");
      }
    };

    /// The phases of the run and the sampling.
    struct ScheduleEntries
    {
      double   fill_time = 3, growth_time = 0.2, relaxation_time = 1, averaging_time = 5; // [s]
      double   voronoi_interval = 0.05, local_distance = 1.5;                              // [s], [d]
      unsigned samples_per_period = 8, sub_windows = 10, seed = 1;

      static void declare(ParameterHandler &prm)
      {
        prm.declare_entry("Filling time", "3", Patterns::Double(0, 1e4),
                          "[s] Vibration of the poured bed before the intruder is made (the loose lattice falls and "
                          "fluidizes).");
        prm.declare_entry("Growth time", "0.2", Patterns::Double(0, 1e4),
                          "[s] Time over which the bed particle nearest the anchor grows (in 50 steps of radius) into "
                          "the intruder (0: at once; a smaller intruder is always made at once).");
        prm.declare_entry("Relaxation time", "1", Patterns::Double(0, 1e4),
                          "[s] Time on the spring before the window (thesis: ~20 s to equilibrium, Fig. 4.2).");
        prm.declare_entry("Averaging time", "5", Patterns::Double(1e-3, 1e5),
                          "[s] Window over which the spring force and the Voronoi solid fractions are averaged "
                          "(thesis: ~180 s of a 200 s run).");
        prm.declare_entry("Samples per period", "8", Patterns::Integer(1, 1000),
                          "[-] Samples of the intruder's height per vibration period (the spring force series).");
        prm.declare_entry("Voronoi interval", "0.05", Patterns::Double(1e-4, 1e3),
                          "[s] Time between two Voronoi tessellations of the packing in the window.");
        prm.declare_entry("Local distance", "1.5", Patterns::Double(0.1, 100),
                          "[d] The local solid fraction is over the spheres whose centres lie within r_I + this "
                          "of the intruder's.");
        prm.declare_entry("Sub-windows", "10", Patterns::Integer(4, 1000),
                          "[-] Batches of the window for the standard errors (batch means).");
        prm.declare_entry("Seed", "1", Patterns::Integer(0, 1 << 30), "[-] Random seed.");
      }
      void parse(ParameterHandler &prm)
      {
        fill_time = prm.get_double("Filling time"), growth_time = prm.get_double("Growth time");
        relaxation_time = prm.get_double("Relaxation time"), averaging_time = prm.get_double("Averaging time");
        samples_per_period = unsigned(prm.get_integer("Samples per period"));
        voronoi_interval = prm.get_double("Voronoi interval"), local_distance = prm.get_double("Local distance");
        sub_windows = unsigned(prm.get_integer("Sub-windows")), seed = unsigned(prm.get_integer("Seed"));
        if (!(averaging_time / voronoi_interval >= sub_windows))
          throw InputError(entry + "Voronoi interval: the window needs at least Sub-windows (" +
                           std::to_string(sub_windows) + ") tessellations");
      }
    };

    /// Time means of the window's Voronoi measurements.
    struct VoronoiMeans
    {
      std::vector<double> phi_I, shell, local, bulk, fill_height, volume;
    };

    /// The state one run's phases share: the system, its records, the
    /// intruder's spring and the window's samples.
    struct VibratedRun
    {
      VibratedRun(RunContext &ctx, dem::DemSystem &&system, std::size_t spheres)
        : sys(std::move(system))
        , n_bed(spheres)
        , snapshots(ctx.output_dir(), "dem-intruder-vibrated.pvd", ctx.is_root())
      {}
      dem::DemSystem      sys;
      std::size_t         n_bed;
      dem::ParticleSeries snapshots;
      double              sample = 0; ///< [s] between two records of the series
      io::Table           series{{"time_s", "phase", "height_above_anchor_m", "spring_force_N", "x_m", "y_m", "z_m",
                                  "mean_velocity_m_per_s", "kinetic_energy_J_per_kg", "bed_mean_height_m",
                                  "bed_msd_horizontal_dp2", "bed_msd_horizontal_centre_dp2",
                                  "bed_msd_horizontal_wall_dp2", "bed_msd_vertical_dp2", "bed_rise_centre_dp",
                                  "bed_rise_wall_dp", "intruder_msd_horizontal_dp2"}};
      io::Table           voronoi{{"time_s", "voronoi_volume_m3", "intruder_solid_fraction", "shell_solid_fraction",
                                   "local_solid_fraction", "bulk_solid_fraction", "filling_height_m"}};
      dem::IntruderSpring spring;
      /// The bed's displacements from the window's start (zero before it).
      std::optional<dem::BedDisplacement> tracker;
      Vector3                             x_I0 = Vector3::Zero();
      std::vector<double>                 extension; ///< [m] the window's spring extensions
      VoronoiMeans                        vm;
      double                              t_window0 = 0;
      /// [Pa/m] ∂P/∂z of the reference bed (no intruder yet), a frame each
      /// chunk of the filling's second half.
      std::vector<double> pressure_gradient;

      bool has_intruder() const { return spring.particle < sys.particles().size(); }
      void snapshot() { snapshots.add(sys.time(), sys.particles()); }
    };

    class DemIntruderVibratedScene : public Scene
    {
    public:
      void declare_parameters(ParameterHandler &prm) const override;
      void parse_parameters(ParameterHandler &prm) override;
      void run(RunContext &ctx) override;

    private:
      BoxEntries         box;
      IntruderEntries    intruder;
      ScheduleEntries    schedule;
      dem::DemParameters dem_prm;

      double d() const { return dem_prm.sizes[0].diameter; }
      double g() const { return dem_prm.settings.gravity.norm(); }
      dem::DemSystem build(std::mt19937_64 &rng, std::size_t &n_bed) const;
      // The phases of run(), in order.
      std::unique_ptr<VibratedRun> setup(RunContext &ctx) const;
      void fill(RunContext &ctx, VibratedRun &r) const;
      void make_intruder(RunContext &ctx, VibratedRun &r) const;
      void relax(RunContext &ctx, VibratedRun &r) const;
      void run_window(RunContext &ctx, VibratedRun &r) const;
      void write(RunContext &ctx, VibratedRun &r) const;
      void report(RunContext &ctx, VibratedRun &r) const;
      void report_mobility(RunContext &ctx, const io::Table &series) const;
      // Their steps.
      double record(VibratedRun &r, double phase) const;
      void   samples(VibratedRun &r, double duration, double phase, const char *what,
                     std::vector<double> *extensions) const;
      void   advance(RunContext &ctx, VibratedRun &r, double duration, double phase, const char *what,
                     const std::function<void(double elapsed)> &after_chunk = {}) const;
      void   pressure_frame(VibratedRun &r) const;
      void   report_hydrostatic(RunContext &ctx, const VibratedRun &r, double weight) const;
      void   voronoi_frame(VibratedRun &r) const;
      void   plot_spring(RunContext &ctx, const VibratedRun &r, double weight, double classic, double voronoi,
                         double hydrostatic) const;
    };

    void DemIntruderVibratedScene::declare_parameters(ParameterHandler &prm) const
    {
      prm.enter_subsection(section);
      BoxEntries::declare(prm);
      IntruderEntries::declare(prm);
      ScheduleEntries::declare(prm);
      prm.leave_subsection();
      dem::DemParameters::declare_parameters(prm);
    }

    void DemIntruderVibratedScene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection(section);
      box.parse(prm);
      intruder.parse(prm);
      schedule.parse(prm);
      prm.leave_subsection();
      dem_prm.parse_parameters(prm);
      if (dem_prm.settings.dimension != 3)
        throw InputError("DEM/Dimension: dem_intruder_vibrated is a 3D scene (got " +
                         std::to_string(dem_prm.settings.dimension) + ")");
      if (dem_prm.species.size() != 1)
        throw InputError("DEM/Number of species: dem_intruder_vibrated takes one species, the bed's (the intruder "
                         "is made from it with the Intruder density ratio)");
      const Vector3 &gv = dem_prm.settings.gravity;
      if (!(gv.z() < 0.0 && gv.x() == 0.0 && gv.y() == 0.0))
        throw InputError("DEM/Gravity: dem_intruder_vibrated needs gravity along -z (the side walls vibrate in x-y)");
      if (dem_prm.settings.shear_rate != 0.0)
        throw InputError("DEM/Shear rate: dem_intruder_vibrated has no Lees-Edwards shear (set 0)");
      intruder.check_fit(box, box.amplitude / d());
    }

    /// The box, its walls (and a high lid) and the bed on a loose lattice; species 0 the bed,
    /// 1 the intruder's material, 2 the walls'.
    dem::DemSystem DemIntruderVibratedScene::build(std::mt19937_64 &rng, std::size_t &n_bed) const
    {
      const double D = d(), A = box.amplitude;
      std::vector<dem::Material> species = dem_prm.species;
      species.push_back(species[0]);
      species[1].density = intruder.density_ratio * species[0].density;
      species.push_back(species[0]);
      const Vector3 lo(0, 0, 0), hi(box.length * D, box.width * D, box.fill_height * D);
      dem::Domain   domain;
      domain.lo = Vector3(-A - 2 * D, -A - 2 * D, -2 * D);
      // A fixed lid at 4 Filling heights: a sphere the walls throw up
      // (a strong Gamma in a small box) falls back instead of leaving.
      const double lid = 4 * hi.z() + 10 * D;
      domain.hi = Vector3(hi.x() + A + 2 * D, hi.y() + A + 2 * D, lid + 2 * D);
      dem::DemSystem sys(domain, species, dem_prm.springs, dem_prm.model, dem_prm.settings);
      dem::add_side_vibrated_box(sys, lo, hi, box.vibration(g()), 2);
      sys.add_wall(dem::box_face_wall(2, 1, lo, Vector3(hi.x(), hi.y(), lid), 2));
      for (int s = 0; s < 2; ++s)
        sys.set_pair_friction(s, 2, box.wall_friction);
      dem::LayeredBed bed;
      bed.lo = Vector3(A, A, 0), bed.hi = Vector3(hi.x() - A, hi.y() - A, hi.z());
      bed.speed = 0.01;
      n_bed     = dem::layer_count(box.solid_fraction, hi.x() * hi.y(), hi.z(), dem_prm.sizes[0], 3);
      bed.layers = {dem::BedLayer{0, dem_prm.sizes[0], n_bed}};
      dem::insert_layered_bed(sys, bed, rng);
      return sys;
    }

    /// One tessellation of the packing (segregation/vibrated_box_voronoi.h)
    /// into the window's means and table.
    void DemIntruderVibratedScene::voronoi_frame(VibratedRun &r) const
    {
      const double D = d();
      const segregation::VibratedBoxVoronoiFrame v = segregation::vibrated_box_voronoi(
        r.sys, r.spring.particle, {D, box.fill_height * D, schedule.local_distance * D});
      VoronoiMeans &m = r.vm;
      m.phi_I.push_back(v.intruder_fraction), m.shell.push_back(v.shell_fraction), m.local.push_back(v.local_fraction);
      m.bulk.push_back(v.bulk_fraction), m.fill_height.push_back(v.filling_height), m.volume.push_back(v.voronoi_volume);
      r.voronoi.add_row({r.sys.time(), v.voronoi_volume, v.intruder_fraction, v.shell_fraction, v.local_fraction,
                         v.bulk_fraction, v.filling_height});
    }

    void DemIntruderVibratedScene::run(RunContext &ctx)
    {
      const auto                   t_wall0 = std::chrono::steady_clock::now();
      std::unique_ptr<VibratedRun> r       = setup(ctx);
      fill(ctx, *r);
      make_intruder(ctx, *r);
      relax(ctx, *r);
      run_window(ctx, *r);
      write(ctx, *r);
      report(ctx, *r);
      report_mobility(ctx, r->series);
      ctx.summary()["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();
    }

    /// The box and its bed, the records' cadence, and the run's first log line.
    std::unique_ptr<VibratedRun> DemIntruderVibratedScene::setup(RunContext &ctx) const
    {
      std::mt19937_64 rng(schedule.seed);
      std::size_t     n_bed = 0;
      dem::DemSystem  sys   = build(rng, n_bed);
      const dem::SideVibration vib = box.vibration(g());
      ctx.log() << "dem_intruder_vibrated: " << n_bed << " spheres in " << box.length << " d x " << box.width
                << " d, side walls A = " << vib.amplitude << " m, f = " << fmt(vib.frequency) << " Hz (Gamma = "
                << fmt(vib.peak_acceleration(g())) << "), wall friction " << box.wall_friction << "; intruder d_I/d_p = "
                << intruder.size_ratio << ", rho_I/rho_p = " << intruder.density_ratio << ", k = " << intruder.stiffness
                << " N/m at " << intruder.height << " d\n";
      auto r = std::make_unique<VibratedRun>(ctx, std::move(sys), n_bed);
      r->sample          = 1.0 / vib.frequency / schedule.samples_per_period;
      r->spring.particle = r->sys.particles().size(); // none yet
      return r;
    }

    /// One row of the series; returns the spring's extension (0 before the intruder).
    double DemIntruderVibratedScene::record(VibratedRun &r, double phase) const
    {
      const auto          &p = r.sys.particles();
      const double         D = d();
      const dem::FlowState f = dem::mean_flow_state(p);
      const bool           on = r.has_intruder();
      const double         e  = on ? r.spring.extension(p) : 0.0;
      const Vector3        x  = on ? Vector3(p.x[r.spring.particle]) : Vector3::Zero();
      const dem::BedDisplacement::Sample b = r.tracker ? r.tracker->measure(p) : dem::BedDisplacement::Sample{};
      const double z_bed = segregation::mean_height_without(p, r.spring.particle);
      const double D2 = D * D, dI = r.tracker ? (x - r.x_I0).head<2>().squaredNorm() / D2 : 0.0;
      r.series.add_row({r.sys.time(), phase, e, -intruder.stiffness * e, x.x(), x.y(), x.z(), f.mean_velocity,
                        f.kinetic_energy, z_bed, b.all.horizontal / D2, b.centre.horizontal / D2,
                        b.wall.horizontal / D2, b.all.vertical / D2, b.centre.rise / D, b.wall.rise / D, dI});
      return e;
    }

    /// Runs `duration` [s] in samples, recording each (and the extension
    /// into `extensions`); throws if a sphere left the box.
    void DemIntruderVibratedScene::samples(VibratedRun &r, double duration, double phase, const char *what,
                                           std::vector<double> *extensions) const
    {
      dem::DemSystem &sys = r.sys;
      for (std::size_t k = 0, n = std::size_t(std::round(duration / r.sample)); k < n; ++k)
        {
          dem::run_interruptibly(sys, std::max<std::size_t>(1, std::size_t(std::round(r.sample / sys.time_step()))));
          const double e = record(r, phase);
          if (extensions)
            extensions->push_back(e);
        }
      if (sys.lost_particles().empty())
        return;
      const auto        &p  = sys.particles();
      const std::int64_t id = sys.lost_particles().front();
      std::size_t        i  = 0;
      while (i + 1 < p.size() && p.id[i] != id)
        ++i;
      throw NumericalFailure("dem_intruder_vibrated: particle " + std::to_string(id) + " left the box during the " +
                             what + " at t = " + fmt(sys.time()) + " s, last at (" + fmt(p.x[i].x()) + ", " +
                             fmt(p.x[i].y()) + ", " + fmt(p.x[i].z()) + ") m");
    }

    /// samples() in chunks of 0.05 s with a progress line; `after_chunk`
    /// (if any) is called after each with the time run so far.
    void DemIntruderVibratedScene::advance(RunContext &ctx, VibratedRun &r, double duration, double phase,
                                           const char *what, const std::function<void(double)> &after_chunk) const
    {
      const std::size_t n = std::size_t(std::ceil(duration / 0.05 - 1e-9));
      Progress          progress(std::string("dem_intruder_vibrated ") + what, duration, ctx.is_root());
      for (std::size_t k = 0; k < n; ++k)
        {
          samples(r, std::min(0.05, duration - 0.05 * double(k)), phase, what, nullptr);
          if (after_chunk)
            after_chunk(std::min(duration, 0.05 * double(k + 1)));
          progress.update(std::min(duration, 0.05 * double(k + 1)), "t = " + fmt(r.sys.time()) + " s");
        }
      progress.finish();
    }

    /// The poured bed under the vibration before the intruder is made. Its
    /// second half is the reference bed of Eq. 4.12: the bed as it will be
    /// around the intruder, without it (docs/theory/segregation.md).
    void DemIntruderVibratedScene::fill(RunContext &ctx, VibratedRun &r) const
    {
      r.snapshot();
      advance(ctx, r, schedule.fill_time, 0, "filling", [&](double elapsed) {
        if (elapsed > 0.5 * schedule.fill_time)
          pressure_frame(r);
      });
      r.snapshot();
    }

    /// ∂P/∂z of the bed now over the intruder's height ± (r_I + d_p), within
    /// a diameter of the floor and of the filling height: the gradient
    /// across the cell Eq. 4.12 integrates over (segregation/bed_pressure_gradient.h).
    void DemIntruderVibratedScene::pressure_frame(VibratedRun &r) const
    {
      const double D = d(), half = 0.5 * intruder.size_ratio * D + D, z_0 = intruder.height * D;
      segregation::BedPressureGradientOptions o;
      o.kernel_width = 0.5 * D, o.spacing = 0.25 * D;
      o.lower = std::max(D, z_0 - half), o.upper = std::min((box.fill_height - 1) * D, z_0 + half);
      r.pressure_gradient.push_back(segregation::pressure_profile_fit(r.sys, o).slope);
    }

    /// The intruder: the bed sphere nearest the box's centre at the Intruder
    /// height, anchored where it is (the thesis' spring to its initial
    /// position) while it grows; with Anchor = grown, then where the growth left it.
    void DemIntruderVibratedScene::make_intruder(RunContext &ctx, VibratedRun &r) const
    {
      const double         D = d(), d_I = intruder.size_ratio * D;
      const auto          &p = r.sys.particles();
      dem::IntruderSpring &spring = r.spring;
      double               dist   = 0;
      const Vector3        target = Vector3(0.5 * box.length * D, 0.5 * box.width * D, intruder.height * D);
      spring.particle  = dem::nearest_moving_particle(r.sys, target, &dist);
      spring.anchor    = p.x[spring.particle];
      spring.stiffness = intruder.stiffness;
      spring.all_axes  = intruder.all_axes;
      dem::attach_spring(r.sys, spring);
      const unsigned stages = schedule.growth_time > 0 ? 50 : 1;
      dem::grow_particle(r.sys, spring.particle, 1, 0.5 * d_I, stages,
                         [&] { samples(r, schedule.growth_time / stages, 1, "growth", nullptr); });
      const double grown_rise = p.x[spring.particle].z() - spring.anchor.z();
      if (intruder.anchor_grown)
        {
          spring.anchor = p.x[spring.particle];
          dem::attach_spring(r.sys, spring);
        }
      ctx.summary()["growth_rise_d"] = grown_rise / D;
      ctx.log() << "  intruder made from sphere " << spring.particle << " (" << fmt(dist / D, 3)
                << " d from the target), grown " << fmt(grown_rise / D, 3) << " d above its seed; dt = "
                << r.sys.time_step() << " s\n";
    }

    void DemIntruderVibratedScene::relax(RunContext &ctx, VibratedRun &r) const
    {
      advance(ctx, r, schedule.relaxation_time, 2, "relaxation");
      r.snapshot();
    }

    /// The window: spring samples, and a tessellation every Voronoi interval.
    void DemIntruderVibratedScene::run_window(RunContext &ctx, VibratedRun &r) const
    {
      const auto &p = r.sys.particles();
      const double D = d();
      r.t_window0 = r.sys.time();
      r.tracker.emplace(p, r.spring.particle, Vector3::Zero(), Vector3(box.length * D, box.width * D, 0),
                        wall_margin * D);
      r.x_I0 = p.x[r.spring.particle];
      const std::size_t n_frames = std::size_t(std::round(schedule.averaging_time / schedule.voronoi_interval));
      Progress          progress("dem_intruder_vibrated window", double(n_frames), ctx.is_root());
      for (std::size_t k = 0; k < n_frames; ++k)
        {
          samples(r, schedule.voronoi_interval, 3, "window", &r.extension);
          voronoi_frame(r);
          progress.update(double(k + 1), "t = " + fmt(r.sys.time()) + " s, height " +
                                           fmt(r.extension.back() / D, 3) + " d, phi_I " + fmt(r.vm.phi_I.back(), 3));
        }
      progress.finish();
      r.snapshot();
    }

    /// The series' files and the run's counts.
    void DemIntruderVibratedScene::write(RunContext &ctx, VibratedRun &r) const
    {
      if (ctx.is_root())
        {
          r.series.write_csv(ctx.path("dem-intruder-vibrated-series.csv"));
          r.voronoi.write_csv(ctx.path("dem-intruder-vibrated-voronoi.csv"));
        }
      ctx.summary()["snapshots"] = double(r.snapshots.count());
      ctx.summary()["spheres"]   = double(r.n_bed);
    }

    /// The lift from the spring, the Voronoi figures and the models, over m_I g.
    void DemIntruderVibratedScene::report(RunContext &ctx, VibratedRun &r) const
    {
      dem::DemSystem               &sys = r.sys; // time_step() is not const
      const VoronoiMeans           &m   = r.vm;
      const calibration::BatchMeans ext = calibration::batch_means(r.extension, 0, r.extension.size(), schedule.sub_windows);
      const double D = d(), rho_p = dem_prm.species[0].density, k = intruder.stiffness, anchor_z = r.spring.anchor.z();
      const segregation::Intruder sphere{intruder.size_ratio * D, intruder.density_ratio * rho_p};
      segregation::Bed bed;
      bed.solid_fraction = analysis::mean(m.bulk), bed.particle_density = rho_p, bed.particle_diameter = D;
      bed.gravity = g();
      const double weight = sphere.weight(bed);
      const double F_s = -k * ext.mean, F_s_se = k * ext.standard_error, F_lift = -F_s + weight;
      const double phi_I = analysis::mean(m.phi_I), z = anchor_z + ext.mean, y_b = analysis::mean(m.fill_height);
      const calibration::BatchMeans phi_I_bm = calibration::batch_means(m.phi_I, 0, m.phi_I.size(), schedule.sub_windows);
      io::Json &s = ctx.summary();
      s["size_ratio"] = intruder.size_ratio, s["density_ratio"] = intruder.density_ratio;
      s["spring_stiffness_N_per_m"] = k, s["wall_friction"] = box.wall_friction;
      s["vibration_amplitude_m"] = box.amplitude, s["vibration_frequency_Hz"] = box.vibration(g()).frequency;
      s["peak_acceleration_Gamma"] = box.vibration(g()).peak_acceleration(g());
      s["time_step_s"] = sys.time_step(), s["window_s"] = sys.time() - r.t_window0;
      s["spring_samples"] = double(ext.n_batches * ext.batch_size), s["sub_windows"] = double(ext.n_batches);
      s["extension_mean_d"] = ext.mean / D, s["extension_standard_error_d"] = ext.standard_error / D;
      s["spring_force_N"] = F_s, s["spring_force_standard_error_N"] = F_s_se, s["spring_force_batch_lag1"] = ext.lag1_correlation;
      s["intruder_weight_N"] = weight, s["lift_force_N"] = F_lift;
      s["lift_normalised"] = F_lift / weight, s["lift_normalised_standard_error"] = F_s_se / weight;
      s["lift_over_rho_p_g_V"] = F_lift / (rho_p * g() * sphere.volume());
      s["voronoi_frames"] = double(m.phi_I.size());
      s["intruder_solid_fraction_voronoi"] = phi_I, s["intruder_solid_fraction_standard_error"] = phi_I_bm.standard_error;
      s["shell_solid_fraction"] = analysis::mean(m.shell), s["local_solid_fraction"] = analysis::mean(m.local);
      s["bulk_solid_fraction"] = bed.solid_fraction, s["filling_height_d"] = y_b / D, s["anchor_height_d"] = anchor_z / D;
      // The models, over m_I g; φ is the bulk's.
      const double classic = segregation::classic_archimedean_buoyancy(bed, sphere) / weight;
      const double voronoi = segregation::generalised_archimedean_buoyancy(bed, sphere, std::min(phi_I, 1.0)) / weight;
      s["lift_normalised_classic_archimedes"] = classic, s["lift_normalised_generalised_voronoi"] = voronoi;
      std::optional<double> fit;
      if (intruder.size_ratio >= 1.0)
        {
          const double phi_fit = segregation::intruder_solid_fraction(bed, sphere, segregation::SolidFractionFit::vibrated());
          fit = segregation::generalised_archimedean_buoyancy(bed, sphere, phi_fit) / weight;
          s["intruder_solid_fraction_fit"] = phi_fit, s["lift_normalised_generalised_fit"] = *fit;
          if (box.wall_friction > 0 && z <= y_b) // the drag of Eq. 4.14 needs the walls' convection
            s["lift_normalised_convective_model"] = segregation::convective_lift(
              bed, sphere, phi_fit, segregation::slow_drag_coefficient_thesis, y_b, z) / weight;
        }
      report_hydrostatic(ctx, r, weight);
      const double hydrostatic = s.contains("buoyancy_hydrostatic_over_weight") ?
                                   s["buoyancy_hydrostatic_over_weight"].as_number() : std::nan("");
      if (ctx.is_root())
        plot_spring(ctx, r, weight, classic, voronoi, hydrostatic);
      ctx.log() << "  spring force " << fmt(F_s) << " +- " << fmt(F_s_se, 2) << " N; F_lift/(m_I g) = " << fmt(F_lift / weight)
                << " +- " << fmt(F_s_se / weight, 2) << "\n  phi bulk " << fmt(bed.solid_fraction) << ", local "
                << fmt(analysis::mean(m.local)) << ", phi_I (Voronoi) " << fmt(phi_I) << "; models: classic "
                << fmt(classic) << ", Eq. 4.4 Voronoi " << fmt(voronoi) << (fit ? ", Eq. 4.4 c = -1.2 " + fmt(*fit) : "")
                << ", Eq. 4.12 " << fmt(hydrostatic) << "\n";
    }

    /**
     * Eq. 4.12: F_b = −(∂P/∂z) Ṽ_I, the reference bed's mean gradient times
     * the window's mean Voronoi volume. Its standard error: the two means'
     * batch-means errors in quadrature, relative (they come from different
     * times of the run, so independent). Nothing without reference frames
     * (a Filling time under 0.1 s).
     */
    void DemIntruderVibratedScene::report_hydrostatic(RunContext &ctx, const VibratedRun &r, double weight) const
    {
      const std::vector<double> &G = r.pressure_gradient, &V = r.vm.volume;
      if (G.size() < 2)
        return;
      const std::size_t             batches = std::min<std::size_t>(schedule.sub_windows, G.size());
      const calibration::BatchMeans dP      = calibration::batch_means(G, 0, G.size(), batches);
      const calibration::BatchMeans Vm      = calibration::batch_means(V, 0, V.size(), schedule.sub_windows);
      const double F = segregation::hydrostatic_buoyancy(dP.mean, Vm.mean);
      const double relative = std::hypot(dP.standard_error / dP.mean, Vm.standard_error / Vm.mean);
      io::Json    &s = ctx.summary();
      s["pressure_gradient_Pa_per_m"] = dP.mean, s["pressure_gradient_standard_error_Pa_per_m"] = dP.standard_error;
      s["pressure_gradient_over_rho_p_g"] = -dP.mean / (dem_prm.species[0].density * g());
      s["pressure_reference_frames"] = double(G.size());
      s["intruder_voronoi_volume_m3"] = Vm.mean;
      s["buoyancy_hydrostatic_N"] = F, s["buoyancy_hydrostatic_over_weight"] = F / weight;
      s["buoyancy_hydrostatic_over_weight_standard_error"] = std::abs(F / weight) * relative;
    }

    /// dem-intruder-vibrated-spring.png: the spring force over m_I g from the
    /// growth on, its window mean and the models' 1 − F_b/(m_I g).
    void DemIntruderVibratedScene::plot_spring(RunContext &ctx, const VibratedRun &r, double weight, double classic,
                                               double voronoi, double hydrostatic) const
    {
      const calibration::BatchMeans ext = calibration::batch_means(r.extension, 0, r.extension.size(), schedule.sub_windows);
      const double              F_s = -intruder.stiffness * ext.mean, F_s_se = intruder.stiffness * ext.standard_error;
      std::vector<double>       t, f;
      const auto tc = r.series.column("time_s"), fc = r.series.column("spring_force_N"), ph = r.series.column("phase");
      for (std::size_t i = 0; i < tc.size(); ++i)
        if (ph[i] >= 1)
          t.push_back(tc[i]), f.push_back(fc[i] / weight);
      const std::vector<double> tl = {r.t_window0, r.sys.time()};
      io::Plot plot("Vibrated box: d_I/d_p = " + fmt(intruder.size_ratio, 3) + ", rho_I/rho_p = " +
                      fmt(intruder.density_ratio, 3) + ", Gamma = " + fmt(box.vibration(g()).peak_acceleration(g()), 3),
                    "t [s]", "spring force / (m_I g)");
      plot.add({"spring force -k (z - z_0)", t, f, "-"})
        .add({"window mean " + fmt(F_s / weight, 3) + " +- " + fmt(F_s_se / weight, 2), tl, {F_s / weight, F_s / weight}, "--"})
        .add({"classic phi rho_p/rho_I: 1 - F_b/(m_I g)", tl, {1 - classic, 1 - classic}, ":"})
        .add({"Eq. 4.4, Voronoi phi_I", tl, {1 - voronoi, 1 - voronoi}, "-."});
      if (std::isfinite(hydrostatic))
        plot.add({"Eq. 4.12, -dP/dz V_Voronoi", tl, {1 - hydrostatic, 1 - hydrostatic}, "-"});
      plot.write_png(ctx.path("dem-intruder-vibrated-spring.png"));
    }

    /// The bed's fluidization and compaction over the window (phase 3 of
    /// the series): the MSDs at its end (the mean over its last period, so
    /// that the walls' periodic push averages out), the centre's horizontal
    /// diffusion coefficient from the MSD's slope over the window's second
    /// half (⟨Δx² + Δy²⟩ = 4 D_h t), the mean rise of the centre and of the
    /// near-wall ring (a convection roll), and the drift of the bed's mean
    /// height between the first and the last sub-window (compaction);
    /// segregation/bed_mobility.h.
    void DemIntruderVibratedScene::report_mobility(RunContext &ctx, const io::Table &series) const
    {
      const double D = d();
      const auto   phase = series.column("phase");
      std::size_t  first = 0;
      while (first < phase.size() && phase[first] < 3)
        ++first;
      const std::size_t n = phase.size() - first, last_period = std::min<std::size_t>(n, schedule.samples_per_period);
      auto window = [&](const std::string &name) {
        const auto c = series.column(name);
        return std::vector<double>(c.begin() + std::ptrdiff_t(first), c.end());
      };
      io::Json &s = ctx.summary();
      for (const char *name : {"bed_msd_horizontal_dp2", "bed_msd_horizontal_centre_dp2", "bed_msd_horizontal_wall_dp2",
                               "bed_msd_vertical_dp2", "bed_rise_centre_dp", "bed_rise_wall_dp",
                               "intruder_msd_horizontal_dp2"})
        s[name] = segregation::mean_of_last(window(name), last_period);
      const double D_h    = segregation::horizontal_diffusion(window("time_s"), window("bed_msd_horizontal_centre_dp2"));
      const double centre = s["bed_msd_horizontal_centre_dp2"].as_number();
      s["bed_diffusion_horizontal_centre_dp2_per_s"] = D_h;
      s["bed_fluidized"] = centre >= fluidized_msd;
      s["bed_fluidized_threshold_dp2"] = fluidized_msd;
      s["bed_height_drift_dp"] = segregation::batch_drift(window("bed_mean_height_m"), schedule.sub_windows) / D;
      ctx.log() << "  bed over the window: horizontal MSD " << fmt(s["bed_msd_horizontal_dp2"].as_number(), 3)
                << " d^2 (centre " << fmt(centre, 3) << ", near the walls "
                << fmt(s["bed_msd_horizontal_wall_dp2"].as_number(), 3) << "), D_h centre " << fmt(D_h, 3)
                << " d^2/s: " << (centre >= fluidized_msd ? "fluidized" : "caged") << "; mean height drift "
                << fmt(s["bed_height_drift_dp"].as_number(), 3) << " d, rise centre "
                << fmt(s["bed_rise_centre_dp"].as_number(), 3) << " d, near the walls "
                << fmt(s["bed_rise_wall_dp"].as_number(), 3) << " d\n";
    }
  } // namespace

  std::unique_ptr<Scene> make_dem_intruder_vibrated_scene() { return std::make_unique<DemIntruderVibratedScene>(); }
} // namespace granular
