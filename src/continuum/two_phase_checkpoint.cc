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

#include <unistd.h>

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
    if (!all.emplace(frames_file, d->field_series.to_text()).second)
      throw InternalError("TwoPhaseFlow::save_checkpoint: the file name '" + std::string(frames_file) +
                          "' is the flow's own");

    checkpoint::write(dir, d->comm, [&](const fs::path &fresh) { d->save_mesh_and_fields(fresh / "mesh"); }, state,
                      all);
  }

  template <int dim>
  void TwoPhaseFlow<dim>::Data::save_mesh_and_fields(const std::filesystem::path &file) const
  {
    using BlockVector = typename StokesProblem<dim>::Data::BlockVector;
    using Vector      = typename PhaseField<dim>::Vector;
    auto       &P = *problem.d;
    const auto *S = stepper ? stepper->d.get() : nullptr;
    const std::vector<const BlockVector *> flow = S ? std::vector<const BlockVector *>{&S->current, &S->previous} :
                                                      std::vector<const BlockVector *>{&P.solution, &P.solution};
    parallel::distributed::SolutionTransfer<dim, BlockVector> flow_transfer(P.dof_handler);
    flow_transfer.prepare_for_serialization(flow);
    parallel::distributed::SolutionTransfer<dim, Vector> phase_transfer(phase->dofs());
    phase_transfer.prepare_for_serialization(std::vector<const Vector *>{&phase->current(), &phase->previous()});
    P.triangulation.save(file.string());
  }

  template <int dim>
  void TwoPhaseFlow<dim>::Data::load_mesh_and_fields(const std::filesystem::path &file,
                                                     const std::function<void()> &check_dofs)
  {
    using BlockVector = typename StokesProblem<dim>::Data::BlockVector;
    using Vector      = typename PhaseField<dim>::Vector;
    // The coarse mesh as at the start, then p4est restores the refinement.
    auto &P = *problem.d;
    P.triangulation.clear();
    P.make_grid(false);
    P.triangulation.load(file.string());
    P.setup_dofs();
    phase->setup_dofs();
    check_dofs();

    BlockVector current(P.owned_partitioning, P.comm), previous(P.owned_partitioning, P.comm);
    parallel::distributed::SolutionTransfer<dim, BlockVector> flow_transfer(P.dof_handler);
    std::vector<BlockVector *> flow{&current, &previous};
    flow_transfer.deserialize(flow);
    const IndexSet owned = phase->dofs().locally_owned_dofs();
    Vector         c_now(owned, comm), c_old(owned, comm);
    parallel::distributed::SolutionTransfer<dim, Vector> phase_transfer(phase->dofs());
    std::vector<Vector *> phase_out{&c_now, &c_old};
    phase_transfer.deserialize(phase_out);
    phase->current()  = c_now;
    phase->previous() = c_old;
    phase->finish_transfer();
    connect_phase_to_material();
    P.solution = current;
    if (stepper)
      {
        auto &S = *stepper->d;
        S.reinit_vectors();
        S.current  = current;
        S.previous = previous;
      }
  }

  template <int dim>
  void TwoPhaseFlow<dim>::Data::rebuild_mesh_in_canonical_order()
  {
    if (scratch_directory.empty())
      return;
    // One name for all ranks (rank 0's pid), in the hidden ".NAME.tmp.PID"
    // form that a resumed run removes if a kill left it behind.
    const long pid = Utilities::MPI::broadcast(comm, long(::getpid()), 0);
    const fs::path file = scratch_directory / (".mesh-order.tmp." + std::to_string(pid));
    save_mesh_and_fields(file);
    load_mesh_and_fields(file, [] {});
    MPI_Barrier(comm);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      for (const fs::path &f : {file, fs::path(file.string() + "_fixed.data"), fs::path(file.string() + ".info"),
                                fs::path(file.string() + "_variable.data")})
        {
          std::error_code ignored;
          fs::remove(f, ignored);
        }
  }

  template <int dim>
  std::map<std::string, double> TwoPhaseFlow<dim>::load_checkpoint(const std::filesystem::path        &dir,
                                                                   std::map<std::string, std::string> *files)
  {
    std::map<std::string, std::string> all;
    fs::path                           from;
    std::map<std::string, double>      state = read_two_phase(dir, all, from);
    if ((state.at("inertia") != 0) != bool(d->stepper))
      throw InputError("Resume from checkpoint: " + (from / "state").string() + " was written with Inertia = " +
                       (state.at("inertia") != 0 ? "true" : "false") + ", this run has the other");

    auto &P = *d->problem.d;
    d->load_mesh_and_fields(from / "mesh", [&] {
      if (double(P.dof_handler.n_dofs()) != state.at("n_flow_dofs") ||
          double(d->phase->n_dofs()) != state.at("n_phase_dofs"))
        throw InputError("Resume from checkpoint: " + (from / "state").string() + " has " +
                         std::to_string(state.at("n_flow_dofs")) + " + " + std::to_string(state.at("n_phase_dofs")) +
                         " DoFs, this set-up " + std::to_string(P.dof_handler.n_dofs()) + " + " +
                         std::to_string(d->phase->n_dofs()) + " (different geometry or refinement)");
    });
    if (d->stepper)
      {
        auto &S = *d->stepper->d;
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
    d->field_series = io::PvdCollection(std::filesystem::path(), io::PvdCollection::from_text(all.at(frames_file)));
    all.erase(frames_file);
    if (files)
      *files = std::move(all);
    for (const std::string &key : state_keys)
      state.erase(key);
    return state;
  }

#define GRANULAR_INSTANTIATE(dim)                                                                       \
  template void TwoPhaseFlow<dim>::Data::save_mesh_and_fields(const std::filesystem::path &) const;      \
  template void TwoPhaseFlow<dim>::Data::load_mesh_and_fields(const std::filesystem::path &,             \
                                                              const std::function<void()> &);           \
  template void TwoPhaseFlow<dim>::Data::rebuild_mesh_in_canonical_order();                             \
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
