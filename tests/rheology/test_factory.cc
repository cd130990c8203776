// declare → parse a parameter string → create each law → evaluate, with the
// expected η computed by hand from the law's formula.

#include <granular/core/errors.h>
#include <granular/rheology/rheology_factory.h>

#include <deal.II/base/parameter_handler.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

using namespace granular;
using namespace granular::rheology;
using Catch::Matchers::Contains;

namespace
{
  std::unique_ptr<ViscosityLaw> law_from(const std::string &text, dealii::ParameterHandler &prm)
  {
    declare_rheology_parameters(prm);
    prm.parse_input_from_string(text);
    return create_viscosity_law(prm);
  }
} // namespace

TEST_CASE("factory builds every law from a parameter string", "[rheology][factory]")
{
  SECTION("newtonian")
  {
    dealii::ParameterHandler prm;
    auto law = law_from("subsection Rheology\n set Law = newtonian\n"
                        " subsection Newtonian\n  set Viscosity = 3.5\n end\nend\n", prm);
    CHECK(law->name() == "newtonian");
    CHECK(law->evaluate({7.0, 1e3}).eta == 3.5);
  }
  SECTION("bingham with bercovier-engelman")
  {
    dealii::ParameterHandler prm;
    auto law = law_from("subsection Rheology\n set Law = bingham\n set Regularization = bercovier-engelman\n"
                        " set Regularization shear rate = 0.01\n"
                        " subsection Bingham\n  set Yield stress = 4\n  set Plastic viscosity = 0.5\n end\nend\n",
                        prm);
    CHECK(law->name() == "bingham");
    CHECK(law->evaluate({2.0, 0.0}).eta == Approx(4.0 / std::sqrt(4.0 + 1e-4) + 0.5).epsilon(1e-15));
  }
  SECTION("herschel_bulkley with papanastasiou")
  {
    dealii::ParameterHandler prm;
    auto law = law_from("subsection Rheology\n set Law = herschel_bulkley\n set Regularization = papanastasiou\n"
                        " set Regularization shear rate = 0.1\n subsection Herschel-Bulkley\n"
                        "  set Yield stress = 2\n  set Consistency = 3\n  set Flow index = 1.5\n end\nend\n",
                        prm);
    const double s = 0.2;
    CHECK(law->evaluate({s, 0.0}).eta == Approx(2.0 * (1 - std::exp(-s / 0.1)) / s + 3.0 * std::sqrt(s)).epsilon(1e-14));
  }
  SECTION("mu(I) with the calibration entry names and a viscosity cap")
  {
    dealii::ParameterHandler prm;
    auto law = law_from("subsection Rheology\n set Law = mu(I)\n set Regularization = viscosity cap\n"
                        " set Maximum viscosity = 50\n subsection mu(I)\n"
                        "  set Static friction coefficient = 0.4\n  set Limiting friction coefficient = 0.7\n"
                        "  set Reference inertial number = 0.3\n  set Grain diameter = 0.001\n"
                        "  set Grain density = 2500\n  set Pressure floor = 0.1\n end\nend\n",
                        prm);
    CHECK(law->name() == "mu(I)");
    const double s = 5.0, P = 200.0, I = s * 0.001 / std::sqrt(P / 2500.0);
    CHECK(law->evaluate({s, P}).eta == Approx((0.4 + 0.3 / (0.3 / I + 1)) * P / s).epsilon(1e-14));
    CHECK(law->evaluate({1e-3, P}).eta == 50.0);
    // A scene reads the same constants for its exact solution.
    const MuOfIParameters c = parse_mu_of_i_parameters(prm);
    CHECK(c.mu_2 == 0.7);
    CHECK(c.pressure_floor == 0.1);
  }
  SECTION("defaults are the glass beads of Jop et al. (2006)")
  {
    dealii::ParameterHandler prm;
    auto law = law_from("", prm);
    CHECK(law->name() == "mu(I)");
    const MuOfIParameters c = parse_mu_of_i_parameters(prm);
    CHECK(c.mu_s == 0.38);
    CHECK(c.mu_2 == 0.64);
    CHECK(c.I_0 == 0.279);
    const LinearDilatancy phi = create_dilatancy_law(prm);
    CHECK(phi.solid_fraction(0.0) == 0.6);
  }
}

TEST_CASE("factory rejects bad and inconsistent input", "[rheology][factory]")
{
  dealii::ParameterHandler prm;
  declare_rheology_parameters(prm);
  // Out of the pattern's range: the parser refuses it.
  CHECK_THROWS(prm.parse_input_from_string("subsection Rheology\n subsection mu(I)\n"
                                           "  set Grain diameter = -1\n end\nend\n"));
  CHECK_THROWS(prm.parse_input_from_string("subsection Rheology\n set Law = bingam\nend\n"));
  // In range but inconsistent: μ_2 ≤ μ_s.
  prm.parse_input_from_string("subsection Rheology\n subsection mu(I)\n"
                              "  set Limiting friction coefficient = 0.2\n end\nend\n");
  CHECK_THROWS_WITH(create_viscosity_law(prm), Contains("Limiting friction coefficient"));
  // The handler is back at top level after the exception.
  prm.parse_input_from_string("subsection Rheology\n set Law = bingham\n set Regularization = barker-gray\nend\n");
  CHECK_THROWS_AS(create_viscosity_law(prm), InputError);
  prm.parse_input_from_string("subsection Rheology\n set Regularization = none\nend\n");
  CHECK_THROWS_AS(create_viscosity_law(prm), InputError);
  prm.parse_input_from_string("subsection Rheology\n subsection Dilatancy\n set Minimum solid fraction = 0.65\n"
                              " end\nend\n");
  CHECK_THROWS_WITH(create_dilatancy_law(prm), Contains("Minimum solid fraction"));
}

TEST_CASE("rheology parameters survive print and re-parse in PRM and JSON", "[rheology][factory]")
{
  // The lead's --print-parameters and the calibration fragment both go
  // through these formats; the "mu(I)" subsection name has characters that
  // JSON/XML output mangles, so check the round trip explicitly.
  dealii::ParameterHandler source;
  declare_rheology_parameters(source);
  source.parse_input_from_string("subsection Rheology\n set Regularization = papanastasiou\n"
                                 " subsection mu(I)\n  set Static friction coefficient = 0.41\n end\n"
                                 " subsection Dilatancy\n  set Dilatancy slope = 0.31\n end\nend\n");
  for (auto style : {dealii::ParameterHandler::ShortPRM, dealii::ParameterHandler::ShortJSON})
    {
      std::stringstream text;
      source.print_parameters(text, style);
      dealii::ParameterHandler copy;
      declare_rheology_parameters(copy);
      if (style == dealii::ParameterHandler::ShortJSON)
        copy.parse_input_from_json(text);
      else
        copy.parse_input_from_string(text.str());
      CHECK(parse_mu_of_i_parameters(copy).mu_s == 0.41);
      CHECK(create_dilatancy_law(copy).slope() == 0.31);
      copy.enter_subsection("Rheology");
      CHECK(copy.get("Regularization") == "papanastasiou");
      copy.leave_subsection();
    }
}

TEST_CASE("create_rheology returns the law with the constants it parsed", "[rheology][factory]")
{
  SECTION("bingham: keyword, yield stress, plastic viscosity, regularisation")
  {
    dealii::ParameterHandler prm;
    declare_rheology_parameters(prm);
    prm.parse_input_from_string("subsection Rheology\n set Law = bingham\n set Regularization = papanastasiou\n"
                                " set Regularization shear rate = 0.02\n"
                                " subsection Bingham\n  set Yield stress = 4\n  set Plastic viscosity = 0.5\n end\nend\n");
    const Rheology r = create_rheology(prm);
    CHECK(r.parameters.law_name == "bingham");
    CHECK(r.law->name() == "bingham");
    CHECK(r.parameters.yield_stress_law.yield_stress == 4.0);
    CHECK(r.parameters.yield_stress_law.consistency == 0.5);
    REQUIRE(r.parameters.regularization);
    CHECK(r.parameters.regularization->type == RegularizationType::papanastasiou);
    CHECK(r.parameters.regularization->epsilon == 0.02);
    CHECK_FALSE(r.parameters.mu_of_i);
    // The same law as the old entry point builds.
    CHECK(r.law->evaluate({0.3, 0.0}).eta == create_viscosity_law(prm)->evaluate({0.3, 0.0}).eta);
  }
  SECTION("mu(I): the constants parse_mu_of_i_parameters reads; newtonian has no regularisation")
  {
    dealii::ParameterHandler prm;
    declare_rheology_parameters(prm);
    prm.parse_input_from_string("subsection Rheology\n subsection mu(I)\n  set Static friction coefficient = 0.41\n"
                                " end\nend\n");
    const RheologyParameters p = parse_rheology_parameters(prm);
    CHECK(p.law_name == "mu(I)");
    REQUIRE(p.mu_of_i);
    CHECK(p.mu_of_i->mu_s == parse_mu_of_i_parameters(prm).mu_s);
    CHECK(p.mu_of_i->mu_s == 0.41);
    CHECK(p.create_law()->name() == "mu(I)");
    prm.parse_input_from_string("subsection Rheology\n set Law = newtonian\nend\n");
    const RheologyParameters n = parse_rheology_parameters(prm);
    CHECK(n.viscosity == 1.95);
    CHECK_FALSE(n.regularization);
  }
  SECTION("Rheology/Law offers the keywords of the table")
  {
    dealii::ParameterHandler prm;
    declare_rheology_parameters(prm);
    CHECK_THROWS(prm.parse_input_from_string("subsection Rheology\n set Law = bingam\nend\n"));
    for (const char *law : {"newtonian", "bingham", "herschel_bulkley", "mu(I)"})
      CHECK_NOTHROW(prm.parse_input_from_string("subsection Rheology\n set Law = " + std::string(law) + "\nend\n"));
  }
}
