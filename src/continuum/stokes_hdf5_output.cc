// StokesProblem::output_hdf5: the HDF5/XDMF alternative to the PVTU files
// of stokes_output.cc. One .h5 per cycle, written
// collectively through parallel HDF5 (DataOutBase::write_hdf5_parallel), so
// large runs make one file instead of one per rank, and an .xdmf that
// tells ParaView/VisIt how to read it (deal.II step-40-style DataOutFilter).
#include "stokes_data.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/numerics/data_out.h>

namespace granular::continuum
{
  using namespace dealii;

  template <int dim>
  void StokesProblem<dim>::output_hdf5(const std::filesystem::path &dir,
                                       const std::string           &base,
                                       unsigned int                 cycle) const
  {
    const auto names = Data::solution_names();
    const auto kinds = Data::solution_kinds();

    DataOut<dim> data_out;
    data_out.attach_dof_handler(d->dof_handler);
    data_out.add_data_vector(d->solution, names, DataOut<dim>::type_dof_data, kinds);
    data_out.build_patches(2); // as the PVTU output: Q2 shown on 2 subdivisions

    // Merging the vertices that neighbouring patches share makes the file
    // about 2^dim times smaller; the values there agree (continuous fields).
    DataOutBase::DataOutFilter filter(DataOutBase::DataOutFilterFlags(true, true));
    data_out.write_filtered_data(filter);

    if (Utilities::MPI::this_mpi_process(d->comm) == 0)
      std::filesystem::create_directories(dir);
    MPI_Barrier(d->comm);
    const std::string stem = base + "_" + Utilities::int_to_string(cycle, 4);
    const std::string h5   = stem + ".h5";
    data_out.write_hdf5_parallel(filter, (dir / h5).string(), d->comm);
    // The XDMF entry refers to the .h5 by its name relative to the .xdmf.
    const std::vector<XDMFEntry> entries = {data_out.create_xdmf_entry(filter, h5, cycle, d->comm)};
    data_out.write_xdmf_file(entries, (dir / (stem + ".xdmf")).string(), d->comm);
  }

  template void StokesProblem<2>::output_hdf5(const std::filesystem::path &, const std::string &, unsigned int) const;
  template void StokesProblem<3>::output_hdf5(const std::filesystem::path &, const std::string &, unsigned int) const;
} // namespace granular::continuum
