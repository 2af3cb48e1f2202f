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

/// A thread of SumOnThreads takes at least this many items: its own gradient costs a pass of
/// writes to zero it and one of reads to add it, about what some thousands of springs cost
/// (a network has about 12 springs per point), so fewer items per thread gain nothing.
constexpr Eigen::Index ItemsPerThread = 50000;

/// The sum over i in [0, count) of item(i, g): the item's energy, its gradient added into g
/// (a null g: the energy alone). On OpenMP's threads from 2 x ItemsPerThread items up: each
/// thread takes a contiguous share of the items, the first adds into `gradient`, the others
/// into gradients of their own, which are then added in the threads' order, as are their
/// energies. The result depends on the number of threads only by rounding, and is the same on
/// every call with the same number.
template <typename Item>
double SumOnThreads(Eigen::Index count, Eigen::VectorXd* gradient, const Item& item)
{
  const int threads = static_cast<int>(
    std::clamp<Eigen::Index>(count / ItemsPerThread, 1, omp_get_max_threads()));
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
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    Eigen::VectorXd* g = nullptr;
    if (gradient)
    {
      g = t == 0 ? gradient : &gradients[t - 1];
      if (t > 0)
      {
        g->setZero(gradient->size());
      }
    }
    double energy = 0.0;
    for (Eigen::Index i = count * t / threads; i < count * (t + 1) / threads; ++i)
    {
      energy += item(i, g);
    }
    energies[t] = energy;
  }
  double energy = 0.0;
  for (int t = 0; t < threads; ++t)
  {
    energy += energies[t];
  }
  for (const Eigen::VectorXd& g : gradients)
  {
    *gradient += g;
  }
  return energy;
}

} // namespace springblend
