// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the part of a spring network that a solve moving only some of its points
// sees (the embedding's untangling rounds).
#pragma once

#include "springblend/energy/SpringNetwork.h"
#include "springblend/equilibrium/EquilibriumSolver.h"

#include <Eigen/Core>

#include <vector>

namespace springblend
{

/// The springs and tets of a network with a free end or corner, over the points they use (the
/// free points and the fixed ones beside them, in network order). The rest of the network's
/// energy does not change while only the free points move, so a solve over the part finds the
/// same equilibrium; where few points are free, its energies and assemblies cost what it
/// moves, not what the network holds (an untangling round of 3 tets in the 64k bent bar's
/// network of 137k points).
class Neighbourhood
{
public:
  /// The part of `network` that moves with the points not `fixed` (#P flags).
  Neighbourhood(const SpringNetwork& network, const std::vector<bool>& fixed);

  SpringNetwork Network;             ///< over the part's points (no surface triangles)
  std::vector<int> NetworkPoints;    ///< per point of the part, its network point
  std::vector<Eigen::Index> Springs; ///< per spring of the part, its network spring
  std::vector<Eigen::Index> Tets;    ///< per tet of the part, its network tet
  std::vector<bool> Fixed;           ///< per point of the part

  /// The part's rows of the network's `points` (#P by 3).
  Points PointsOf(const Points& points) const;
  /// Writes the part's free points (`part`, one row per point of the part) into the network's
  /// `points`.
  void ScatterFree(const Points& part, Points& points) const;
  /// The part's entries of per-item `values` (per spring or per tet of the network), in the
  /// order of `items` (Springs or Tets).
  template <class Values>
  static Values Of(const Values& values, const std::vector<Eigen::Index>& items)
  {
    Values part(items.size());
    for (size_t i = 0; i < items.size(); ++i)
    {
      part[static_cast<Eigen::Index>(i)] = values[static_cast<Eigen::Index>(items[i])];
    }
    return part;
  }

  /// `options` for a solve over the part (at `partPoints`, with `partRestLengths`) that stops
  /// where the same solve over the whole `network` (at `points`, with `restLengths`) would.
  /// Both tolerances are relative (EquilibriumOptions): the step to the points' bounding-box
  /// diagonal, the gradient to the largest stiffness times the mean rest length, and the part's
  /// diagonal and springs are its own. `termStiffness`: the largest ForceStiffness of the
  /// solve's terms.
  EquilibriumOptions OptionsFor(EquilibriumOptions options, const SpringNetwork& network,
    const Points& points, const Eigen::VectorXd& restLengths, const Points& partPoints,
    const Eigen::VectorXd& partRestLengths, double termStiffness) const;
};

} // namespace springblend
