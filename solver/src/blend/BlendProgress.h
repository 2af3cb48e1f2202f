// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: a blend's progress, phase by phase (the free solve, self-contact,
// pressing against obstacles), for SpringBlender::Blend's ProgressCallback.
#pragma once

#include "springblend/Types.h"
#include "springblend/equilibrium/EquilibriumSolver.h"

#include <algorithm>
#include <memory>
#include <string>

namespace springblend
{

/// The phases of a blend share [0, 1] equally, in order; within a phase its solves share its
/// part equally, and a solve's iterations move it towards its end (it reaches it at
/// `IterationsPerSolve`, then waits there), never backwards. Each callback returns false where
/// the user asked to stop, which ends the solve (EquilibriumReport::Aborted).
class BlendProgress
{
public:
  BlendProgress(const ProgressCallback& progress, int phases)
    : Progress(progress)
    , Phases(std::max(phases, 1))
  {
  }

  /// For solve `solve` (0-based) of `solves` in phase `phase` (0-based), named `name`; empty
  /// without a progress callback.
  IterationCallback Solve(int phase, int solve, int solves, const std::string& name) const
  {
    if (!this->Progress)
    {
      return {};
    }
    const double begin = (phase + static_cast<double>(solve) / solves) / this->Phases;
    const double share = 1.0 / (static_cast<double>(solves) * this->Phases);
    const ProgressCallback& progress = this->Progress;
    // Never backwards: a solve that hands over (L-BFGS to truncated Newton) or is redone with
    // the inversion barrier counts its iterations from 0 again.
    auto furthest = std::make_shared<double>(begin);
    return [=, &progress](int iteration, double)
    {
      *furthest =
        std::max(*furthest, begin + share * std::min(1.0, iteration / IterationsPerSolve));
      return progress(*furthest, name);
    };
  }

  /// The iterations a phase's share of the bar is spread over (a typical solve's count).
  static constexpr double IterationsPerSolve = 20.0;

private:
  const ProgressCallback& Progress;
  int Phases;
};

} // namespace springblend
