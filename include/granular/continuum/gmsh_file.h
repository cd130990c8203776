#ifndef granular_continuum_gmsh_file_h
#define granular_continuum_gmsh_file_h

/**
 * @file
 * The check a Gmsh mesh file passes before deal.II's GridIn::read_msh sees
 * it. read_msh trusts its input: an element of a type it cannot place (a
 * triangle among quadrilaterals) crashes it, a negative tag count makes it
 * loop for ever, and a tangled cell reaches the solver, which then fails
 * (exit 3) for what is a broken input file. No deal.II here.
 */

#include <filesystem>

namespace granular::continuum
{
  /**
   * Checks that `file` is an ASCII Gmsh 2.2 mesh that read_msh can turn
   * into a mesh of `dim`-dimensional cells: a $MeshFormat 2.x ASCII header;
   * $Nodes with as many lines as announced, distinct positive ids and
   * finite coordinates; $Elements with as many lines as announced, each
   * "id type n_tags tags... nodes..." with a type granular reads (points
   * 15, lines 1, quadrilaterals 3 in 2D, hexahedra 5 in 3D; no cells of the
   * other dimension), 0..64 tags, exactly the type's number of nodes and
   * only declared node ids; at least one cell; and every cell untangled: at
   * each corner the Jacobian of the bilinear (trilinear) map has one strict
   * sign, the same for all cells (a convex, consistently oriented mesh).
   * Throws InputError naming the file, the line and what is wrong.
   */
  void check_gmsh_file(const std::filesystem::path &file, unsigned int dim);
} // namespace granular::continuum

#endif
