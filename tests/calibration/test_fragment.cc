// The calibration round trip (docs/theory/calibration.md): calibration.prm written from a fit, parsed by
// the rheology module (directly and through `include` from a scene file),
// gives laws that reproduce the fit; and the summary, CSV and plots.

#include "synthetic.h"

#include <granular/calibration/report.h>
#include <granular/core/errors.h>
#include <granular/io/plot.h>
#include <granular/rheology/rheology_factory.h>

#include <deal.II/base/parameter_handler.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace granular;
using namespace granular::calibration;
using namespace granular::calibration::testing;
namespace fs = std::filesystem;

namespace
{
  /// A fresh directory under the system temp dir, removed at the end.
  struct TempDir
  {
    TempDir()
    {
      std::string templ = (fs::temp_directory_path() / "granular-calibration-XXXXXX").string();
      if (!mkdtemp(templ.data()))
        throw std::runtime_error("mkdtemp failed");
      path = templ;
    }
    ~TempDir() { fs::remove_all(path); }
    fs::path path;
  };

  CalibrationResult noisy_glass_beads()
  {
    std::mt19937_64 rng(42);
    return calibrate(samples(glass_beads, log_spaced(12), 0.005, 0.002, rng), {0.5e-3, 2450.0},
                     "synthetic glass beads (Jop et al. 2006 law + noise), test_fragment.cc");
  }

  /// Writes a scene file that includes the fragment, then `body`, and parses it.
  void parse_scene(const fs::path &dir, const std::string &body, dealii::ParameterHandler &prm)
  {
    std::ofstream(dir / "scene.prm") << "include " << (dir / "calibration.prm").string() << "\n" << body;
    rheology::declare_rheology_parameters(prm);
    prm.parse_input((dir / "scene.prm").string());
  }

  /// A calibration of noisy glass beads with a reference state, written to a fresh directory.
  struct WrittenCalibration
  {
    WrittenCalibration()
      : r(noisy_glass_beads())
    {
      o.reference = ReferenceState{20.0, 500.0};
      files       = write_calibration_outputs(dir.path, r, o);
    }
    const CalibrationResult r;
    TempDir                 dir;
    FragmentOptions         o;
    CalibrationFiles        files;
  };

  std::string read(const fs::path &p)
  {
    std::ifstream     in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
} // namespace

TEST_CASE("calibration.prm parsed by the rheology module reproduces the fit", "[calibration][fragment]")
{
  const WrittenCalibration w;
  const CalibrationResult &r = w.r;
  const CalibrationFiles  &files = w.files;
  REQUIRE(fs::exists(files.fragment));

  dealii::ParameterHandler prm;
  rheology::declare_rheology_parameters(prm);
  prm.parse_input(files.fragment.string());
  const auto  law = rheology::create_viscosity_law(prm);
  const auto *mu  = dynamic_cast<const rheology::MuOfI *>(law.get());
  REQUIRE(mu != nullptr);
  // Over and beyond the sampled range: the same μ(I) to round-off.
  for (double I = 1e-5; I < 3.0; I *= 1.5)
    CHECK(std::abs(mu->friction(I) - r.mu_of_i.friction(I)) <= 1e-12);
  const rheology::MuOfIParameters p = rheology::parse_mu_of_i_parameters(prm);
  CHECK(p.mu_s == Approx(r.mu_of_i.mu_s.value).epsilon(1e-15));
  CHECK(p.mu_2 == Approx(r.mu_of_i.mu_2.value).epsilon(1e-15));
  CHECK(p.I_0 == Approx(r.mu_of_i.I_0.value).epsilon(1e-15));
  CHECK(p.grain_diameter == 0.5e-3);
  CHECK(p.grain_density == 2450.0);
  // The viscosity the continuum solver sees equals μ(I) P/γ̇ of the fit
  // (below the default cap η_max = 1e5 Pa s).
  const double rate = 20.0, P = 500.0;
  CHECK(law->evaluate({rate, P}).eta ==
        Approx(effective_viscosity(r.mu_of_i, r.grains, {rate, P}).value).epsilon(1e-12));

  const rheology::LinearDilatancy phi = rheology::create_dilatancy_law(prm);
  CHECK(phi.maximum_solid_fraction() == Approx(r.dilatancy.phi_max.value).epsilon(1e-15));
  CHECK(phi.slope() == Approx(r.dilatancy.slope.value).epsilon(1e-15));
  // φ_min defaults to φ at the largest sampled I (0.3).
  CHECK(phi.minimum_solid_fraction() == Approx(r.dilatancy.solid_fraction(0.3)).epsilon(1e-14));
  for (double I : {1e-3, 0.05, 0.2})
    CHECK(std::abs(phi.solid_fraction(I) - r.dilatancy.solid_fraction(I)) <= 1e-12);

  // The comments carry the intervals and the source.
  const std::string text = read(files.fragment);
  if (std::getenv("GRANULAR_SHOW_FRAGMENT"))
    std::cout << text;
  CHECK(text.find("95 % CI") != std::string::npos);
  CHECK(text.find("Source: synthetic glass beads") != std::string::npos);
}

TEST_CASE("a scene file includes calibration.prm and may override it", "[calibration][fragment]")
{
  const WrittenCalibration w;
  const CalibrationResult &r = w.r;
  const FragmentOptions   &o = w.o;
  const TempDir           &dir = w.dir;
  const double eta_ref = effective_viscosity(r.mu_of_i, r.grains, *o.reference).value;

  SECTION("Newtonian scene takes the effective viscosity at the reference state")
  {
    dealii::ParameterHandler prm;
    parse_scene(dir.path,
                "subsection Rheology\n  set Law = newtonian\nend\n",
                prm);
    CHECK(rheology::create_viscosity_law(prm)->evaluate({3.0, 100.0}).eta == Approx(eta_ref).epsilon(1e-14));
  }
  SECTION("Bingham scene: tau_y = mu_s P and the secant through the reference state")
  {
    dealii::ParameterHandler prm;
    parse_scene(dir.path,
                "subsection Rheology\n  set Law = bingham\n"
                "  set Regularization = viscosity cap\nend\n",
                prm);
    // At the reference shear rate the Bingham stress equals the μ(I) stress.
    const double tau = rheology::create_viscosity_law(prm)->evaluate({20.0, 500.0}).eta * 20.0;
    CHECK(tau == Approx(eta_ref * 20.0).epsilon(1e-12));
    prm.enter_subsection("Rheology");
    prm.enter_subsection("Bingham");
    CHECK(prm.get_double("Yield stress") == Approx(r.mu_of_i.mu_s.value * 500.0).epsilon(1e-15));
    prm.leave_subsection();
    prm.leave_subsection();
  }
  SECTION("a later set overrides the fragment")
  {
    dealii::ParameterHandler prm;
    parse_scene(dir.path,
                "subsection Rheology\n subsection mu(I)\n"
                "  set Grain density = 2500\n end\nend\n",
                prm);
    const rheology::MuOfIParameters p = rheology::parse_mu_of_i_parameters(prm);
    CHECK(p.grain_density == 2500.0);
    CHECK(p.mu_s == Approx(r.mu_of_i.mu_s.value).epsilon(1e-15));
  }
}

TEST_CASE("a fit without dilatancy writes no fragment and keeps the old one", "[calibration][fragment]")
{
  CalibrationResult r = noisy_glass_beads();
  TempDir           dir;
  const fs::path    file = dir.path / "calibration.prm";
  write_calibration_fragment(file, r);
  const std::string before = read(file);
  r.dilatancy.slope.value = -0.01;
  CHECK_THROWS_WITH(write_calibration_fragment(file, r), Catch::Matchers::Contains("no valid dilatancy law"));
  CHECK(read(file) == before);
  CHECK_THROWS_AS(write_calibration_outputs(dir.path / "missing", noisy_glass_beads()), InputError);
}

TEST_CASE("summary, CSV tables and plots of a calibration", "[calibration][report]")
{
  const WrittenCalibration w;
  const CalibrationResult &r = w.r;
  const FragmentOptions   &o = w.o;
  const CalibrationFiles  &files = w.files;

  const io::Json j = io::Json::parse(calibration_summary(r, o).dump());
  for (const char *key : {"mu_s", "mu_2", "I_0", "phi_max"})
    {
      INFO(key);
      const double v = j.at(key).as_number();
      CHECK(j.at(std::string(key) + "_ci")[0].as_number() < v);
      CHECK(j.at(std::string(key) + "_ci")[1].as_number() > v);
      CHECK(j.at(std::string(key) + "_standard_error").as_number() > 0.0);
    }
  CHECK(j.at("mu_s").as_number() == r.mu_of_i.mu_s.value);
  CHECK(j.at("mu_fit").at("dof").as_number() == 9);
  CHECK(j.at("mu_fit").at("residual_rms").as_number() == r.mu_of_i.residual_rms);
  CHECK(j.at("reference").at("yield_stress_Pa").as_number() == Approx(r.mu_of_i.mu_s.value * 500.0));

  const io::Table samples = io::Table::read_csv(files.samples_csv);
  CHECK(samples.n_rows() == 12);
  const auto I = samples.column("I"), mu = samples.column("mu"), fit = samples.column("mu_fit");
  for (std::size_t k = 0; k < I.size(); ++k)
    CHECK(fit[k] == Approx(r.mu_of_i.friction(I[k])).epsilon(1e-14));
  const io::Table curve = io::Table::read_csv(files.fit_csv);
  CHECK(curve.n_rows() == 200);
  CHECK(curve.column("I").front() == Approx(1e-3).epsilon(1e-12));
  CHECK(curve.column("I").back() == Approx(0.3).epsilon(1e-12));

  // PNGs need matplotlib; without it they are skipped with a warning.
  CHECK(files.plots_written == io::plotting_available());
  CHECK(fs::exists(files.mu_png) == files.plots_written);
}
