// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: pressing a blend against obstacles by penalty continuation, resumed
// from the last pressed equilibrium when the next blend is near it (a dragged obstacle).
#pragma once

#include "blend/WarmStarts.h"

#include "springblend/blend/SpringBlender.h"
#include "springblend/equilibrium/EquilibriumSolver.h"

#include <Eigen/Core>

#include <vector>

namespace springblend
{

/// Adds the blend's last solve (`result.Report`) to its totals over every solve of the blend:
/// the free substeps, the self-contact substeps and the pressing rounds.
inline void AddToTotals(BlendResult& result)
{
  result.TotalIterations += result.Report.Iterations;
  result.TotalFactorizations += result.Report.Factorizations;
  result.TotalTimings += result.Report.Timings;
  result.InversionRedos += result.Report.InversionRedos;
}

class ContactContinuation
{
public:
  /// Forget the last pressed equilibrium.
  void Forget() { this->Valid = false; }

  /// Whether to press from the last pressed equilibrium (a dragged obstacle or slider). Not
  /// when the free blend already solved at these weights touches no obstacle: a pressed shape
  /// can have more than one equilibrium once released (a dent that stays), and a released
  /// obstacle must give the free blend back.
  bool CanResume(const std::vector<double>& weights, const ContactOptions& contact,
    const WarmStarts& solved, int surfacePoints) const;

  /// Press the free equilibrium in `result.Coordinates` (or, when `resumed`, the last pressed
  /// one) against the obstacles: the penalty stiffness starts soft and grows tenfold per
  /// round until no surface point is deeper than the tolerance. Fills the contact fields of
  /// `result` and keeps the pressed equilibrium for the next blend. `others` are the
  /// other terms of the blend (volume term, self-contact); `callback` sees every round's
  /// iterations (its false stops the round, and the pressing). Throws Error when the obstacles
  /// contain every surface point.
  void Press(EquilibriumSolver& solver, const SpringNetwork& network,
    const std::vector<double>& weights, bool resumed, const Eigen::VectorXd& restLengths,
    const std::vector<const EnergyTerm*>& others, const ContactOptions& contact,
    const EquilibriumOptions& options, const IterationCallback& callback, BlendResult& result);

private:
  /// Start from the last pressed equilibrium; a point a moved obstacle now reaches deeper
  /// than it held the point before is moved out along the normal to its depth of then.
  void Resume(const ContactOptions& contact, int surfacePoints, Points& coordinates) const;

  bool Valid = false;
  std::vector<double> Weights;
  Points Coordinates;
  double Stiffness = 0.0;
  Eigen::VectorXd Depth; ///< per surface point
};

} // namespace springblend
