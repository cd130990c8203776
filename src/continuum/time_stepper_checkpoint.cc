// TimeStepper: checkpoint and restart (the on-disk form and its checks:
// checkpoint_directory.h; here the stepper's vectors and state).
#include "checkpoint_directory.h"
#include "time_stepper_data.h"

#include <granular/core/errors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/solution_transfer.h>

#include <cmath>

namespace granular::continuum
{
  using namespace dealii;

  namespace
  {
    namespace fs = std::filesystem;

    const std::vector<std::string> state_keys = {"time",           "time_step", "previous_step", "step_number",
                                                 "pressure_known", "n_dofs",    "scheme"};

    /// Each stepper entry of a checkpoint's state in its range.
    void check_state(const fs::path &file, const std::map<std::string, double> &values)
    {
      using checkpoint::refuse;
      auto require = [&](const char *key, bool ok, const std::string &range) {
        if (!ok)
          refuse(file, std::string(key) + " = " + std::to_string(values.at(key)) + " is outside " + range);
      };
      auto whole = [&](const char *key, double lo, double hi) { return checkpoint::whole(values, key, lo, hi); };
      require("time", values.at("time") >= 0, "[0, inf) s");
      require("time_step", values.at("time_step") > 0, "(0, inf) s");
      require("previous_step", values.at("previous_step") >= 0, "[0, inf) s");
      require("step_number", whole("step_number", 0, 4e9), "the whole numbers 0..4e9");
      require("pressure_known", whole("pressure_known", 0, 1), "{0, 1}");
      require("n_dofs", whole("n_dofs", 1, 1e15), "the whole numbers >= 1");
      require("scheme", whole("scheme", 0, 1), "{0 (bdf1), 1 (bdf2)}");
    }
  } // namespace

  template <int dim>
  std::map<std::string, double> TimeStepper<dim>::read_checkpoint(const std::filesystem::path        &dir,
                                                                  std::map<std::string, std::string> *files)
  {
    return checkpoint::read(dir, state_keys, check_state, files);
  }

  template <int dim>
  bool TimeStepper<dim>::has_checkpoint(const std::filesystem::path &dir)
  {
    return !checkpoint::complete(dir).empty();
  }

  template <int dim>
  void TimeStepper<dim>::save_checkpoint(const std::filesystem::path              &dir,
                                         const std::map<std::string, double>      &extra,
                                         const std::map<std::string, std::string> &files) const
  {
    const Data &D = *d;
    auto       &P = D.operator_data();
    std::map<std::string, double> state = {
      {"time", D.time},
      {"time_step", D.time_step},
      {"previous_step", D.previous_step},
      {"step_number", double(D.step_number)},
      {"pressure_known", double(D.pressure_known)},
      {"n_dofs", double(P.dof_handler.n_dofs())},
      {"scheme", double(D.settings.scheme == TimeScheme::bdf2)}};
    for (const auto &[key, value] : extra)
      if (!state.emplace(key, value).second)
        throw InternalError("TimeStepper::save_checkpoint: the extra entry '" + key + "' is a stepper entry");
    checkpoint::write(dir, P.comm, [&](const fs::path &fresh) {
      parallel::distributed::SolutionTransfer<dim, typename Data::BlockVector> transfer(P.dof_handler);
      transfer.prepare_for_serialization(std::vector<const typename Data::BlockVector *>{&D.current, &D.previous});
      P.triangulation.save((fresh / "mesh").string());
    }, state, files);
  }

  template <int dim>
  std::map<std::string, double> TimeStepper<dim>::load_checkpoint(const std::filesystem::path        &dir,
                                                                  std::map<std::string, std::string> *files)
  {
    Data                         &D     = *d;
    auto                         &P     = D.operator_data();
    std::map<std::string, double> state = read_checkpoint(dir, files);
    const fs::path                from  = checkpoint::complete(dir);
    if (state.at("scheme") != double(D.settings.scheme == TimeScheme::bdf2))
      throw InputError("Resume from checkpoint: " + (from / "state").string() +
                       " was written with another Time stepping/Scheme");

    // The coarse mesh and its periodicity as at the start, then p4est
    // restores the refinement from the file.
    P.triangulation.clear();
    P.make_grid(false);
    P.triangulation.load((from / "mesh").string());
    P.setup_dofs();
    if (double(P.dof_handler.n_dofs()) != state.at("n_dofs"))
      throw InputError("Resume from checkpoint: " + (from / "state").string() + " has " +
                       std::to_string(state.at("n_dofs")) +
                       " DoFs, this set-up " + std::to_string(P.dof_handler.n_dofs()) +
                       " (different geometry or refinement)");

    D.reinit_vectors();
    typename Data::BlockVector current(P.owned_partitioning, P.comm), previous(P.owned_partitioning, P.comm);
    std::vector<typename Data::BlockVector *> vectors{&current, &previous};
    parallel::distributed::SolutionTransfer<dim, typename Data::BlockVector> transfer(P.dof_handler);
    transfer.deserialize(vectors);
    D.current  = current;
    D.previous = previous;
    P.solution = current;

    D.time           = state.at("time");
    D.time_step      = state.at("time_step");
    D.previous_step  = state.at("previous_step");
    D.step_number    = static_cast<unsigned int>(state.at("step_number"));
    D.pressure_known = state.at("pressure_known") != 0;
    D.started        = true;
    for (const std::string &key : state_keys)
      state.erase(key);
    return state;
  }

#define GRANULAR_INSTANTIATE(dim)                                                                  \
  template bool TimeStepper<dim>::has_checkpoint(const std::filesystem::path &);                   \
  template void TimeStepper<dim>::save_checkpoint(const std::filesystem::path &,                   \
                                                  const std::map<std::string, double> &,           \
                                                  const std::map<std::string, std::string> &) const; \
  template std::map<std::string, double> TimeStepper<dim>::load_checkpoint(                         \
    const std::filesystem::path &, std::map<std::string, std::string> *);                          \
  template std::map<std::string, double> TimeStepper<dim>::read_checkpoint(                         \
    const std::filesystem::path &, std::map<std::string, std::string> *);
  GRANULAR_INSTANTIATE(2)
  GRANULAR_INSTANTIATE(3)
#undef GRANULAR_INSTANTIATE
} // namespace granular::continuum
