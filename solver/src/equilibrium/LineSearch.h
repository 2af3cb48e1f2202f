// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the backtracking line search of the Newton iterations.
#pragma once

#include <functional>

namespace springblend
{

struct LineSearchResult
{
  bool Accepted = false; ///< a step length with enough decrease was found
  double Step = 0.0;     ///< the accepted fraction t of the full step
  double Energy = 0.0;   ///< the energy there (the last one tried when not accepted)
};

/// Backtracking (Armijo, sufficient decrease 1e-4): tries t = 1, 1/2, 1/4, ... (40 halvings)
/// of a step with directional derivative `slope` (< 0) from `energy`, where `energyAt(t)`
/// evaluates the energy at the trial point. With `acceptNoIncrease` (a step already below
/// the convergence tolerance) any t whose energy is not higher is taken: at that precision
/// the energy cannot show the Armijo decrease. The energy never increases. `firstStep` (<= 1)
/// is where the backtracking starts: the energy terms' StepBound.
LineSearchResult BacktrackingLineSearch(const std::function<double(double t)>& energyAt,
  double energy, double slope, bool acceptNoIncrease, double firstStep = 1.0);

} // namespace springblend
