// TwoPhaseFlow: checkpoint and restart. The on-disk form and its checks are
// the TimeStepper's (checkpoint_directory.h); here the flow's and the phase
// field's vectors travel with the mesh (two SolutionTransfers attached to
// one p4est save, deserialised in the same order), and the state holds what
// a step reads: the time, the last two step lengths (the phase's BDF2 and
// extrapolation), the quasi-static next step, the step number (adaptation
// every Interval steps) and, with inertia, the stepper's own state.
#include "checkpoint_directory.h"
#include "two_phase_flow_data.h"

#include <granular/core/errors.h>

#include <deal.II/distributed/solution_transfer.h>

#include <sstream>

namespace granular::continuum
{
  using namespace dealii;

  namespace
  {
    namespace fs = std::filesystem;

    const std::vector<std::string> state_keys = {
      "time",          "previous_step", "next_step",         "step_number",           "solved_once",
      "inertia",       "n_flow_dofs",   "n_phase_dofs",      "stepper_time_step",     "stepper_previous_step",
      "stepper_step_number", "stepper_pressure_known"};

    constexpr const char *frames_file = "field-frames.txt";

    void check_state(const fs::path &file, const std::map<std::string, double> &s)
    {
      auto require = [&](const char *key, bool ok, const std::string &range) {
        if (!ok)
          checkpoint::refuse(file, std::string(key) + " = " + std::to_string(s.at(key)) + " is outside " + range);
      };
      for (const char *key : {"time", "previous_step", "next_step", "stepper_time_step", "stepper_previous_step"})
        require(key, s.at(key) >= 0, "[0, inf) s");
      for (const char *key : {"step_number", "stepper_step_number"})
        require(key, checkpoint::whole(s, key, 0, 4e9), "the whole numbers 0..4e9");
      for (const char *key : {"solved_once", "inertia", "stepper_pressure_known"})
        require(key, checkpoint::whole(s, key, 0, 1), "{0, 1}");
      for (const char *key : {"n_flow_dofs", "n_phase_dofs"})
        require(key, checkpoint::whole(s, key, 1, 1e15), "the whole numbers >= 1");
    }

    /// The checked state and files of dir's newest complete checkpoint
    /// (where), which must be a two-phase flow's: it lists the field frames.
    std::map<std::string, double> read_two_phase(const fs::path &dir, std::map<std::string, std::string> &all,
                                                 fs::path &where)
    {
      std::map<std::string, double> state = checkpoint::read(dir, state_keys, check_state, &all);
      where                               = checkpoint::complete(dir);
      if (all.count(frames_file) == 0)
        checkpoint::refuse(where / frames_file, "missing: not a checkpoint of a two-phase flow");
      return state;
    }
  } // namespace

  template <int dim>
  std::map<std::string, double> TwoPhaseFlow<dim>::read_checkpoint(const std::filesystem::path        &dir,
                                                                   std::map<std::string, std::string> *files)
  {
    std::map<std::string, std::string> all;
    fs::path                           where;
    std::map<std::string, double>      state = read_two_phase(dir, all, where);
    if (files)
      {
        all.erase(frames_file);
        *files = std::move(all);
      }
    return state;
  }

  template <int dim>
  void TwoPhaseFlow<dim>::save_checkpoint(const std::filesystem::path              &dir,
                                          const std::map<std::string, double>      &extra,
                                          const std::map<std::string, std::string> &files) const
  {
    using BlockVector = typename StokesProblem<dim>::Data::BlockVector;
    using Vector      = typename PhaseField<dim>::Vector;
    auto                         &P = *d->problem.d;
    const auto                   *S = d->stepper ? d->stepper->d.get() : nullptr;
    std::map<std::string, double> state = {{"time", d->time},
                                           {"previous_step", d->previous_step},
                                           {"next_step", d->next_step},
                                           {"step_number", double(d->step_number)},
                                           {"solved_once", double(d->solved_once)},
                                           {"inertia", double(S != nullptr)},
                                           {"n_flow_dofs", double(P.dof_handler.n_dofs())},
                                           {"n_phase_dofs", double(d->phase->n_dofs())},
                                           {"stepper_time_step", S ? S->time_step : 0.0},
                                           {"stepper_previous_step", S ? S->previous_step : 0.0},
                                           {"stepper_step_number", S ? double(S->step_number) : 0.0},
                                           {"stepper_pressure_known", S ? double(S->pressure_known) : 0.0}};
    for (const auto &[key, value] : extra)
      if (!state.emplace(key, value).second)
        throw InternalError("TwoPhaseFlow::save_checkpoint: the extra entry '" + key + "' is the flow's own");
    std::map<std::string, std::string> all = files;
    std::ostringstream                 frames;
    frames << std::hexfloat;
    for (const auto &[t, name] : d->pvd_records)
      frames << t << " " << name << "\n";
    if (!all.emplace(frames_file, frames.str()).second)
      throw InternalError("TwoPhaseFlow::save_checkpoint: the file name '" + std::string(frames_file) +
                          "' is the flow's own");

    checkpoint::write(dir, d->comm, [&](const fs::path &fresh) {
      const std::vector<const BlockVector *> flow = S ? std::vector<const BlockVector *>{&S->current, &S->previous} :
                                                        std::vector<const BlockVector *>{&P.solution, &P.solution};
      parallel::distributed::SolutionTransfer<dim, BlockVector> flow_transfer(P.dof_handler);
      flow_transfer.prepare_for_serialization(flow);
      parallel::distributed::SolutionTransfer<dim, Vector> phase_transfer(d->phase->dofs());
      phase_transfer.prepare_for_serialization(
        std::vector<const Vector *>{&d->phase->current(), &d->phase->previous()});
      P.triangulation.save((fresh / "mesh").string());
    }, state, all);
  }

  template <int dim>
  std::map<std::string, double> TwoPhaseFlow<dim>::load_checkpoint(const std::filesystem::path        &dir,
                                                                   std::map<std::string, std::string> *files)
  {
    using BlockVector = typename StokesProblem<dim>::Data::BlockVector;
    using Vector      = typename PhaseField<dim>::Vector;
    std::map<std::string, std::string> all;
    fs::path                           from;
    std::map<std::string, double>      state = read_two_phase(dir, all, from);
    if ((state.at("inertia") != 0) != bool(d->stepper))
      throw InputError("Resume from checkpoint: " + (from / "state").string() + " was written with Inertia = " +
                       (state.at("inertia") != 0 ? "true" : "false") + ", this run has the other");

    // The coarse mesh as at the start, then p4est restores the refinement.
    auto &P = *d->problem.d;
    P.triangulation.clear();
    P.make_grid(false);
    P.triangulation.load((from / "mesh").string());
    P.setup_dofs();
    d->phase->setup_dofs();
    if (double(P.dof_handler.n_dofs()) != state.at("n_flow_dofs") ||
        double(d->phase->n_dofs()) != state.at("n_phase_dofs"))
      throw InputError("Resume from checkpoint: " + (from / "state").string() + " has " +
                       std::to_string(state.at("n_flow_dofs")) + " + " + std::to_string(state.at("n_phase_dofs")) +
                       " DoFs, this set-up " + std::to_string(P.dof_handler.n_dofs()) + " + " +
                       std::to_string(d->phase->n_dofs()) + " (different geometry or refinement)");

    BlockVector current(P.owned_partitioning, P.comm), previous(P.owned_partitioning, P.comm);
    parallel::distributed::SolutionTransfer<dim, BlockVector> flow_transfer(P.dof_handler);
    std::vector<BlockVector *> flow{&current, &previous};
    flow_transfer.deserialize(flow);
    const IndexSet owned = d->phase->dofs().locally_owned_dofs();
    Vector         c_now(owned, d->comm), c_old(owned, d->comm);
    parallel::distributed::SolutionTransfer<dim, Vector> phase_transfer(d->phase->dofs());
    std::vector<Vector *> phase{&c_now, &c_old};
    phase_transfer.deserialize(phase);
    d->phase->current()  = c_now;
    d->phase->previous() = c_old;
    d->phase->finish_transfer();
    d->connect_phase_to_material();
    P.solution = current;
    if (d->stepper)
      {
        auto &S = *d->stepper->d;
        S.reinit_vectors();
        S.current        = current;
        S.previous       = previous;
        S.time           = state.at("time");
        S.time_step      = state.at("stepper_time_step");
        S.previous_step  = state.at("stepper_previous_step");
        S.step_number    = static_cast<unsigned int>(state.at("stepper_step_number"));
        S.pressure_known = state.at("stepper_pressure_known") != 0;
        S.started        = true;
      }
    d->time          = state.at("time");
    d->previous_step = state.at("previous_step");
    d->next_step     = state.at("next_step");
    d->step_number   = static_cast<unsigned int>(state.at("step_number"));
    d->solved_once   = state.at("solved_once") != 0;
    d->pvd_records.clear();
    std::istringstream frames(all.at(frames_file));
    std::string        t, name;
    while (frames >> t >> name)
      d->pvd_records.push_back({std::strtod(t.c_str(), nullptr), name});
    all.erase(frames_file);
    if (files)
      *files = std::move(all);
    for (const std::string &key : state_keys)
      state.erase(key);
    return state;
  }

#define GRANULAR_INSTANTIATE(dim)                                                                       \
  template void TwoPhaseFlow<dim>::save_checkpoint(const std::filesystem::path &,                       \
                                                   const std::map<std::string, double> &,               \
                                                   const std::map<std::string, std::string> &) const;   \
  template std::map<std::string, double> TwoPhaseFlow<dim>::load_checkpoint(                             \
    const std::filesystem::path &, std::map<std::string, std::string> *);                               \
  template std::map<std::string, double> TwoPhaseFlow<dim>::read_checkpoint(                             \
    const std::filesystem::path &, std::map<std::string, std::string> *);
  GRANULAR_INSTANTIATE(2)
  GRANULAR_INSTANTIATE(3)
#undef GRANULAR_INSTANTIATE
} // namespace granular::continuum
