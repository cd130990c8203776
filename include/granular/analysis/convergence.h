#ifndef granular_analysis_convergence_h
#define granular_analysis_convergence_h

/**
 * @file
 * Observed orders of convergence of a refinement study: for errors e_k at
 * resolutions h_k (mesh size, time step, regularisation ε),
 *
 *     p_k = ln(e_{k−1}/e_k) / ln(h_{k−1}/h_k),   k ≥ 1,
 *
 * the one formula of every study table (chute_flow, bingham_poiseuille,
 * chute_startup; docs/validation.md). For h halved at each step it is
 * log2(e_{k−1}/e_k).
 */

#include <vector>

namespace granular::analysis
{
  /// p_k for k = 0 … n−1; p_0 = 0, and p_k = 0 where it is undefined (an
  /// error that is not positive, or h_{k−1} = h_k). InputError for h and e
  /// of different sizes.
  std::vector<double> observed_orders(const std::vector<double> &h, const std::vector<double> &error);
} // namespace granular::analysis

#endif
