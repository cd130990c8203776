// Entries at their old place, forwarded to their new one (moved_entries.h).
#include <granular/core/errors.h>
#include <granular/core/moved_entries.h>
#include <granular/core/parameter_file.h>

#include <deal.II/base/parameter_handler.h>

#include <iostream>

namespace granular
{
  namespace
  {
    // Runs `f` inside the subsections of `path`, leaving them whatever happens.
    template <typename F>
    auto inside(dealii::ParameterHandler &prm, const Assignment &path, F &&f)
    {
      unsigned entered = 0;
      try
        {
          for (const auto &s : path.sections)
            prm.enter_subsection(s), ++entered;
          auto result = f();
          for (; entered > 0; --entered)
            prm.leave_subsection();
          return result;
        }
      catch (...)
        {
          for (; entered > 0; --entered)
            prm.leave_subsection();
          throw;
        }
    }
  } // namespace

  void declare_moved_entries(dealii::ParameterHandler &prm, const std::vector<MovedEntry> &moved)
  {
    for (const MovedEntry &m : moved)
      inside(prm, parse_assignment(m.from + "="), [&] {
        prm.declare_entry(parse_assignment(m.from + "=").entry, "", dealii::Patterns::Anything(),
                          "[-] Deprecated: moved to " + m.to + ". A value set here is used there, with a warning.");
        return 0;
      });
  }

  void apply_moved_entries(dealii::ParameterHandler &prm, const std::vector<MovedEntry> &moved)
  {
    for (const MovedEntry &m : moved)
      {
        const Assignment  from  = parse_assignment(m.from + "=");
        const std::string value = inside(prm, from, [&] { return prm.get(from.entry); });
        if (value.empty())
          continue;
        std::cerr << "granular: warning: '" << m.from << "' has moved to '" << m.to
                  << "'; it is still read in this release and will be removed in the next" << std::endl;
        try
          {
            apply_override(prm, m.to + "=" + value);
          }
        catch (const std::exception &e)
          {
            throw InputError(m.from + " (now " + m.to + "): " + clean_exception_message(e));
          }
      }
  }
} // namespace granular
