// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: an energy that is a sum over items (springs, tets, triangles), with its
// gradient, on OpenMP's threads.
#pragma once

#include <Eigen/Core>

#include <omp.h>

#include <algorithm>
#include <vector>

namespace springblend
{

/// A thread of SumOnThreads takes at least this many items: each share past the first costs a
/// gradient of its own (a pass to zero it, one to add it, 3 entries a point), about what some
/// thousands of springs cost (a network has about 12 springs per point), so fewer items a
/// share gain nothing (the 16k bar's 416k springs and the ICT face's 208k: bench/README.md,
/// twenty-seventh round).
constexpr Eigen::Index ItemsPerThread = 50000;

/// The sum over i in [0, count) of item(i, g): the item's energy, its gradient added into g
/// (a null g: the energy alone). From 2 x ItemsPerThread items up the items are cut into
/// contiguous shares, one per OpenMP thread asked for: the first adds into `gradient`, the
/// others into gradients of their own, which are then added in the shares' order, as are their
/// energies. The shares do not depend on how many threads run them (fewer where the call is
/// inside a parallel region), so the result depends on the number of threads asked for only by
/// rounding, and is the same on every call with the same number.
template <typename Item>
double SumOnThreads(Eigen::Index count, Eigen::VectorXd* gradient, const Item& item)
{
  const int threads =
    static_cast<int>(std::clamp<Eigen::Index>(count / ItemsPerThread, 1, omp_get_max_threads()));
  if (threads == 1)
  {
    double energy = 0.0;
    for (Eigen::Index i = 0; i < count; ++i)
    {
      energy += item(i, gradient);
    }
    return energy;
  }
  std::vector<double> energies(threads, 0.0);
  std::vector<Eigen::VectorXd> gradients(gradient ? threads - 1 : 0);
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int share = 0; share < threads; ++share)
  {
    Eigen::VectorXd* g = nullptr;
    if (gradient)
    {
      g = share == 0 ? gradient : &gradients[share - 1];
      if (share > 0)
      {
        g->setZero(gradient->size());
      }
    }
    double energy = 0.0;
    for (Eigen::Index i = count * share / threads; i < count * (share + 1) / threads; ++i)
    {
      energy += item(i, g);
    }
    energies[share] = energy;
  }
  double energy = 0.0;
  for (const double e : energies)
  {
    energy += e;
  }
  for (const Eigen::VectorXd& g : gradients)
  {
    *gradient += g;
  }
  return energy;
}

} // namespace springblend
