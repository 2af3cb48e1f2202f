// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the backtracking (Armijo) line search.
#include "equilibrium/LineSearch.h"

#include <algorithm>

namespace springblend
{

LineSearchResult BacktrackingLineSearch(const std::function<double(double t)>& energyAt,
  double energy, double slope, bool acceptNoIncrease, double firstStep)
{
  LineSearchResult result;
  result.Energy = energy;
  double t = std::min(1.0, firstStep);
  for (int halving = 0; halving < 40; ++halving, t *= 0.5)
  {
    result.Energy = energyAt(t);
    if (result.Energy <= energy + 1e-4 * t * slope || (acceptNoIncrease && result.Energy <= energy))
    {
      result.Accepted = true;
      result.Step = t;
      return result;
    }
  }
  return result;
}

} // namespace springblend
