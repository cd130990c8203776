// The small parameter set the core tests parse: the global entries and a
// "Media" section with a bounded double, a list of doubles and free text.
#ifndef granular_tests_core_test_parameters_h
#define granular_tests_core_test_parameters_h

#include <granular/core/parameter_file.h>

namespace granular::testing
{
  inline void declare_test_parameters(dealii::ParameterHandler &prm)
  {
    declare_global_parameters(prm);
    prm.enter_subsection("Media");
    prm.declare_entry("Solid fraction", "0.6", dealii::Patterns::Double(0, 1), "[-] phi");
    prm.declare_entry("Gravity", "0, 0, -9.81", dealii::Patterns::List(dealii::Patterns::Double(), 3, 3), "[m/s^2] g");
    prm.declare_entry("Label", "glass", dealii::Patterns::Anything(), "[-] a name");
    prm.leave_subsection();
  }
} // namespace granular::testing

#endif
