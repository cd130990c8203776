// The Voronoi solid fraction: lattices whose cells are known exactly, the
// radical plane between unequal spheres, the cells filling the box, a large
// intruder among small particles, and the buoyancy from its measured φ_I.
#include <granular/core/errors.h>
#include <granular/segregation/buoyancy.h>
#include <granular/segregation/voronoi.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

using namespace granular::segregation;
using granular::InputError;
using Catch::Matchers::Contains;

namespace
{
  using Centres = std::vector<std::array<double, 3>>;

  double sphere_volume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

  /// `n`³ copies of the cubic cell of edge `a` (millimetre-sized, off the
  /// origin, so that the rescaling for voro++ is exercised), each holding
  /// the sites `basis` (in units of a); the box is periodic unless told.
  struct Lattice
  {
    VoronoiBox box;
    Centres    centres;
  };

  Lattice lattice(double a, int n, const Centres &basis, std::array<bool, 3> periodic = {{true, true, true}})
  {
    Lattice l;
    l.box.lower    = {{-0.01, 0.02, 0.003}};
    l.box.periodic = periodic;
    for (int d = 0; d < 3; ++d)
      l.box.upper[d] = l.box.lower[d] + n * a;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          for (const auto &b : basis)
            l.centres.push_back({{l.box.lower[0] + (i + b[0]) * a, l.box.lower[1] + (j + b[1]) * a,
                                  l.box.lower[2] + (k + b[2]) * a}});
    return l;
  }

  const Centres simple_cubic{{{0.5, 0.5, 0.5}}};
  const Centres face_centred_cubic{
    {{0.25, 0.25, 0.25}}, {{0.75, 0.75, 0.25}}, {{0.75, 0.25, 0.75}}, {{0.25, 0.75, 0.75}}};

  /// Expects `f` to throw an InputError whose message contains `entry`.
  template <class F>
  void check_input_error(F &&f, const std::string &entry)
  {
    try
      {
        f();
        FAIL("no InputError naming " << entry);
      }
    catch (const InputError &e)
      {
        CHECK_THAT(e.what(), Contains(entry));
      }
  }
} // namespace

TEST_CASE("Simple cubic lattice: every cell is the cube a^3 and phi = (4/3) pi r^3 / a^3")
{
  const double a = 2e-3, r = 0.8e-3;
  for (const auto weighting : {VoronoiWeighting::radical, VoronoiWeighting::plain})
    {
      const Lattice l = lattice(a, 4, simple_cubic);
      const auto    t = voronoi_tessellation(l.box, l.centres, std::vector<double>(l.centres.size(), r),
                                             weighting);
      REQUIRE(t.cells.size() == 64);
      // 4/3 π 0.8³/2³ = 4/3 π 0.064 = 0.26808257310632...
      const double phi = sphere_volume(r) / (a * a * a);
      CHECK(phi == Approx(0.2680825731063).epsilon(1e-12));
      for (std::size_t i = 0; i < t.cells.size(); ++i)
        {
          const VoronoiCell &c = t.cells[i];
          CHECK(c.volume == Approx(a * a * a).epsilon(1e-12));
          CHECK(c.solid_fraction == Approx(phi).epsilon(1e-12));
          // Six face neighbours; the edge and corner neighbours touch the
          // cube only along a line or at a point and share no face.
          CHECK(c.neighbours.size() == 6);
          CHECK(shell_solid_fraction(t, i) == Approx(phi).epsilon(1e-12));
        }
      CHECK(t.total_volume() == Approx(l.box.volume()).epsilon(1e-12));
      // The 6 nearest sites are at a, the next 12 at a√2 = 2.83 mm.
      CHECK(solid_fraction_within(t, 21, 1.5 * a) == Approx(phi).epsilon(1e-12));
    }
}

TEST_CASE("Face-centred cubic lattice of touching spheres: rhombic dodecahedra a^3/4, phi = pi/(3 sqrt 2)")
{
  const double  a = 3e-3, r = a * std::sqrt(2.0) / 4.0; // touching along the face diagonals
  const Lattice l = lattice(a, 3, face_centred_cubic);
  const auto    t = voronoi_tessellation(l.box, l.centres, std::vector<double>(l.centres.size(), r));
  REQUIRE(t.cells.size() == 108);
  // π/(3√2) = 0.74048048969306...
  const double phi = M_PI / (3.0 * std::sqrt(2.0));
  CHECK(phi == Approx(0.7404804896931).epsilon(1e-12));
  for (std::size_t i = 0; i < t.cells.size(); ++i)
    {
      CHECK(t.cells[i].volume == Approx(a * a * a / 4.0).epsilon(1e-12));
      CHECK(t.cells[i].solid_fraction == Approx(phi).epsilon(1e-12));
      CHECK(t.cells[i].neighbours.size() == 12); // the dodecahedron's 12 faces
    }
  CHECK(shell_solid_fraction(t, 40) == Approx(phi).epsilon(1e-12));
  CHECK(t.total_volume() == Approx(27.0 * a * a * a).epsilon(1e-12));
}

TEST_CASE("The radical plane between unequal spheres sits at (d^2 + r1^2 - r2^2)/(2d) from the first")
{
  // Square layers (spacing b in y and z) of large spheres r1 and small ones
  // r2 alternating along x at spacing d, each small sphere straight beside
  // a large one. The radical cells are then boxes b × b × 2 d_k with
  // d_1 = (d² + r1² − r2²)/(2d) = (1 + 0.36 − 0.09)/2 = 0.635 mm and
  // d_2 = d − d_1 = 0.365 mm; the plain cells are all b × b × d.
  const double d = 1e-3, b = 1.3e-3, r1 = 0.6e-3, r2 = 0.3e-3;
  VoronoiBox   box;
  box.upper    = {{6 * d, 3 * b, 3 * b}};
  box.periodic = {{true, true, true}};
  Centres             centres;
  std::vector<double> radii;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        {
          centres.push_back({{(i + 0.5) * d, (j + 0.5) * b, (k + 0.5) * b}});
          radii.push_back(i % 2 == 0 ? r1 : r2);
        }
  const auto radical = voronoi_tessellation(box, centres, radii);
  const auto plain   = voronoi_tessellation(box, centres, radii, VoronoiWeighting::plain);
  for (std::size_t n = 0; n < centres.size(); ++n)
    {
      const bool large = radii[n] == r1;
      // b² · 2d_1 = 1.69e-6 · 1.27e-3 = 2.1463e-9 m³, b² · 2d_2 = 1.2337e-9 m³.
      CHECK(radical.cells[n].volume == Approx(large ? 2.1463e-9 : 1.2337e-9).epsilon(1e-12));
      CHECK(plain.cells[n].volume == Approx(1.69e-9).epsilon(1e-12));
    }
  CHECK(radical.total_volume() == Approx(box.volume()).epsilon(1e-12));
}

TEST_CASE("The cells fill the box exactly, periodic, walled or mixed, with unequal radii")
{
  // 300 random centres and radii (0.2–0.5 mm) in a 10 × 8 × 12 mm box; the
  // spheres may overlap, which the tessellation tolerates.
  std::mt19937 random(26);
  const auto   uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(random()) / 4294967296.0;
  };
  VoronoiBox box;
  box.lower = {{0.1, -0.004, 0.0}};
  box.upper = {{0.11, 0.004, 0.012}};
  Centres             centres(300);
  std::vector<double> radii(300);
  for (std::size_t i = 0; i < centres.size(); ++i)
    {
      for (int a = 0; a < 3; ++a)
        centres[i][a] = uniform(box.lower[a], box.upper[a]);
      radii[i] = uniform(0.2e-3, 0.5e-3);
    }
  for (const std::array<bool, 3> periodic :
       {std::array<bool, 3>{{true, true, true}}, std::array<bool, 3>{{false, false, false}},
        std::array<bool, 3>{{true, true, false}}})
    for (const auto weighting : {VoronoiWeighting::radical, VoronoiWeighting::plain})
      {
        box.periodic = periodic;
        const auto t = voronoi_tessellation(box, centres, radii, weighting);
        CHECK(t.total_volume() == Approx(9.6e-7).epsilon(1e-12));
        for (const VoronoiCell &c : t.cells)
          CHECK(c.volume > 0.0);
      }
}

TEST_CASE("A large intruder among small spheres: its radical cell contains it, the plain one cuts it")
{
  // A 9³ periodic simple cubic lattice (a = 1 mm, r = 0.3 mm) with the sites
  // that the intruder (R = 1.6 mm, on the central site) would overlap
  // removed: those closer than R + r = 1.9 mm, i.e. the centre and its 6 + 12
  // + 8 neighbours at a, a√2, a√3 — 27 sites.
  const double                a = 1e-3, r = 0.3e-3, R = 1.6e-3;
  const Lattice               l = lattice(a, 9, simple_cubic);
  const std::array<double, 3> x = l.centres[4 * 81 + 4 * 9 + 4];
  Centres                     centres{x};
  std::vector<double>         radii{R};
  for (const auto &c : l.centres)
    if (std::hypot(c[0] - x[0], c[1] - x[1], c[2] - x[2]) >= R + r)
      {
        centres.push_back(c);
        radii.push_back(r);
      }
  REQUIRE(centres.size() == 1 + 729 - 27);

  const auto radical = voronoi_tessellation(l.box, centres, radii);
  const auto plain   = voronoi_tessellation(l.box, centres, radii, VoronoiWeighting::plain);
  const double V_I   = sphere_volume(R); // 17.157 mm³
  INFO("radical cell " << radical.cells[0].volume << " m^3, plain cell " << plain.cells[0].volume
                       << " m^3, intruder " << V_I << " m^3");
  CHECK(radical.cells[0].volume > V_I);
  CHECK(radical.cells[0].solid_fraction < 1.0);
  // The plain faces lie half-way to the nearest small centres, ≥ 0.95 mm
  // from the intruder's centre, well inside its 1.6 mm radius.
  CHECK(plain.cells[0].volume < V_I);
  // Without the 27 sites the hole is 27 a³ = 27 mm³; the intruder's radical
  // cell takes most of it, the plain one less.
  CHECK(radical.cells[0].volume < 27.0 * a * a * a);
  CHECK(plain.cells[0].volume < radical.cells[0].volume);
  for (const auto *t : {&radical, &plain})
    CHECK(t->total_volume() == Approx(l.box.volume()).epsilon(1e-12));
  // voro++ gives the radical cell 21.4169 mm³ (φ_I = 0.801; a regression
  // figure, not derived by hand) and 54 face neighbours. Every other cell
  // stays the cube a³, so the shell's cells take the rest of the hole,
  // 27 a³ − Ṽ_I, and φ over the shell is 54 V_s / (54 a³ + 27 a³ − Ṽ_I) =
  // 0.1025, below the lattice's 4/3 π 0.3³ = 0.1131: the shell's cells
  // reach into the hole. Over everything but the intruder it is
  // 702 V_s / (729 a³ − Ṽ_I).
  const VoronoiCell &cell = radical.cells[0];
  CHECK(cell.volume == Approx(2.14169e-8).epsilon(1e-5));
  CHECK(cell.neighbours.size() == 54);
  for (std::size_t j = 1; j < centres.size(); ++j)
    if (!std::binary_search(cell.neighbours.begin(), cell.neighbours.end(), j))
      CHECK(radical.cells[j].volume == Approx(a * a * a).epsilon(1e-12));
  const double a3 = a * a * a, V_s = sphere_volume(r);
  CHECK(shell_solid_fraction(radical, 0) == Approx(54 * V_s / (81 * a3 - cell.volume)).epsilon(1e-12));
  CHECK(shell_solid_fraction(radical, 0) == Approx(0.1025).epsilon(1e-3));
  // 10 a reaches every particle of the 9 a box (nearest image).
  CHECK(solid_fraction_within(radical, 0, 10.0 * a) ==
        Approx(702 * V_s / (729 * a3 - cell.volume)).epsilon(1e-12));
}

TEST_CASE("The generalised buoyancy with phi_I from the Voronoi cell")
{
  // A bed particle of the simple cubic lattice: Ṽ = a³, so
  // F_b = (φ/φ_I) ρ_p g V_I = φ ρ_p g a³ = 0.62 · 2500 · 9.81 · 8e-9 = 1.216440e-4 N.
  const double  a = 2e-3, r = 0.8e-3;
  const Lattice l = lattice(a, 4, simple_cubic);
  const auto    t = voronoi_tessellation(l.box, l.centres, std::vector<double>(l.centres.size(), r));
  const Bed     bed{0.62, 2500.0, 2.0 * r, 9.81};
  const Intruder intruder{2.0 * r, 2500.0};
  CHECK(generalised_archimedean_buoyancy(bed, intruder, t, 5) == Approx(1.21644e-4).epsilon(1e-12));
  // ... the same as buoyancy.h's from the measured volume.
  CHECK(generalised_archimedean_buoyancy(bed, intruder, t, 5) ==
        Approx(generalised_archimedean_buoyancy(bed, intruder,
                                                intruder_solid_fraction(intruder, t.cells[5].volume)))
          .epsilon(1e-15));
  // The wrong particle, or a plain cell smaller than the intruder, is refused.
  check_input_error([&] { generalised_archimedean_buoyancy(bed, {2.1 * r, 2500.0}, t, 5); },
                    "intruder diameter / diameter of particle 5");
  check_input_error([&] { generalised_archimedean_buoyancy(bed, intruder, t, 64); }, "particle index");
}

TEST_CASE("Voronoi: bad input throws InputError naming the entry")
{
  VoronoiBox          box; // the unit cube, walled
  Centres             centres{{{0.2, 0.2, 0.2}}, {{0.7, 0.6, 0.5}}};
  std::vector<double> radii{0.1, 0.1};
  REQUIRE_NOTHROW(voronoi_tessellation(box, centres, radii));

  check_input_error([&] { voronoi_tessellation(box, {}, {}); }, "no particles");
  check_input_error([&] { voronoi_tessellation(box, centres, {0.1}); }, "2 centres but 1 radii");
  for (const double bad : {0.0, -0.1, double(NAN), double(INFINITY)})
    check_input_error([&] { voronoi_tessellation(box, centres, {0.1, bad}); }, "radius of particle 1");
  for (const double bad : {-1e-9, 1.0 + 1e-9, double(NAN)})
    {
      Centres outside = centres;
      outside[1][2]   = bad;
      check_input_error([&] { voronoi_tessellation(box, outside, radii); }, "z of particle 1");
      box.periodic = {{true, true, true}}; // periodic axes do not wrap input round either
      check_input_error([&] { voronoi_tessellation(box, outside, radii); }, "z of particle 1");
      box.periodic = {{false, false, false}};
    }
  VoronoiBox flat = box;
  flat.upper[1]   = flat.lower[1];
  check_input_error([&] { voronoi_tessellation(flat, centres, radii); }, "box length along y");
  flat.upper[1] = NAN;
  check_input_error([&] { voronoi_tessellation(flat, centres, radii); }, "box upper bound along y");

  const auto t = voronoi_tessellation(box, centres, radii);
  check_input_error([&] { shell_solid_fraction(t, 2); }, "particle index");
  check_input_error([&] { solid_fraction_within(t, 2, 1.0); }, "particle index");
  check_input_error([&] { solid_fraction_within(t, 0, 0.0); }, "distance");
  check_input_error([&] { solid_fraction_within(t, 0, 0.5); }, "no other particle");
  const auto alone = voronoi_tessellation(box, {{{0.5, 0.5, 0.5}}}, {0.1});
  CHECK(alone.cells[0].volume == Approx(1.0).epsilon(1e-12));
  check_input_error([&] { shell_solid_fraction(alone, 0); }, "no neighbour");
}
