// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the Hessian's fixed sparsity pattern and its assembly.
#include "HessianAssembly.h"

#include "springblend/SpringEnergy.h"

#include <Eigen/SparseCore>

#include <algorithm>

namespace springblend
{

namespace
{
constexpr int NotStored = -1;

/// Lower-triangle entries of a diagonal 3x3 block: (r, c) with r >= c.
constexpr int DiagonalEntries[6][2] = { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 1, 1 }, { 2, 1 },
  { 2, 2 } };
} // namespace

DegreesOfFreedom::DegreesOfFreedom(int pointCount, const std::vector<bool>& fixed)
{
  FreeIndex.assign(pointCount, -1);
  for (int p = 0; p < pointCount; ++p)
  {
    if (fixed.empty() || !fixed[p])
    {
      FreeIndex[p] = FreePoints++;
    }
  }
}

Eigen::VectorXd DegreesOfFreedom::Restrict(const Eigen::VectorXd& full) const
{
  Eigen::VectorXd free(3 * FreePoints);
  for (size_t p = 0; p < FreeIndex.size(); ++p)
  {
    if (FreeIndex[p] >= 0)
    {
      free.segment<3>(3 * FreeIndex[p]) = full.segment<3>(3 * p);
    }
  }
  return free;
}

void DegreesOfFreedom::AddStep(
  Points& x, const Points& from, const Eigen::VectorXd& step, double t) const
{
  for (size_t p = 0; p < FreeIndex.size(); ++p)
  {
    const int f = FreeIndex[p];
    if (f >= 0)
    {
      x.row(p) = from.row(p) + t * step.segment<3>(3 * f).transpose();
    }
  }
}

HessianAssembly::HessianAssembly(const SpringNetwork& network, const DegreesOfFreedom& dofs)
  : Network(network)
  , Dofs(dofs)
{
  this->BuildPattern();
}

int HessianAssembly::Slot(int row, int col) const
{
  const int* begin = Hessian.innerIndexPtr() + Hessian.outerIndexPtr()[col];
  const int* end = Hessian.innerIndexPtr() + Hessian.outerIndexPtr()[col + 1];
  return static_cast<int>(std::lower_bound(begin, end, row) - Hessian.innerIndexPtr());
}

void HessianAssembly::BuildPattern()
{
  const int n = 3 * Dofs.FreePoints;
  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(static_cast<size_t>(Network.NumberOfSprings()) * 21 + n);
  auto addBlockPattern = [&](int a, int b)
  {
    if (a == b)
    {
      for (const auto& e : DiagonalEntries)
      {
        triplets.emplace_back(3 * a + e[0], 3 * a + e[1], 0.0);
      }
      return;
    }
    const int row = std::max(a, b);
    const int col = std::min(a, b);
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        triplets.emplace_back(3 * row + r, 3 * col + c, 0.0);
      }
    }
  };
  for (int p = 0; p < Dofs.FreePoints; ++p)
  {
    addBlockPattern(p, p); // every free point's block: contact adds to it
  }
  for (Eigen::Index s = 0; s < Network.NumberOfSprings(); ++s)
  {
    const int a = Dofs.FreeIndex[Network.Ends(s, 0)];
    const int b = Dofs.FreeIndex[Network.Ends(s, 1)];
    if (a >= 0 && b >= 0)
    {
      addBlockPattern(a, b);
    }
  }
  Hessian.resize(n, n);
  Hessian.setFromTriplets(triplets.begin(), triplets.end());
  Hessian.makeCompressed();

  DiagonalSlots.resize(n);
  for (int d = 0; d < n; ++d)
  {
    DiagonalSlots[d] = Slot(d, d);
  }
  PointSlots.resize(Dofs.FreePoints);
  for (int p = 0; p < Dofs.FreePoints; ++p)
  {
    for (int e = 0; e < 6; ++e)
    {
      PointSlots[p][e] = Slot(3 * p + DiagonalEntries[e][0], 3 * p + DiagonalEntries[e][1]);
    }
  }
  SpringSlots.resize(Network.NumberOfSprings());
  for (Eigen::Index s = 0; s < Network.NumberOfSprings(); ++s)
  {
    std::array<int, 21>& slots = SpringSlots[s];
    slots.fill(NotStored);
    const int a = Dofs.FreeIndex[Network.Ends(s, 0)];
    const int b = Dofs.FreeIndex[Network.Ends(s, 1)];
    for (int e = 0; e < 6; ++e)
    {
      if (a >= 0)
      {
        slots[e] = PointSlots[a][e];
      }
      if (b >= 0)
      {
        slots[6 + e] = PointSlots[b][e];
      }
    }
    if (a >= 0 && b >= 0)
    {
      const int row = std::max(a, b);
      const int col = std::min(a, b);
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          slots[12 + 3 * r + c] = Slot(3 * row + r, 3 * col + c);
        }
      }
    }
  }
}

void HessianAssembly::AddSprings(const Eigen::VectorXd& restLengths, const Points& x, bool project)
{
  double* values = Hessian.valuePtr();
  for (Eigen::Index s = 0; s < Network.NumberOfSprings(); ++s)
  {
    const Eigen::Vector3d d = x.row(Network.Ends(s, 0)) - x.row(Network.Ends(s, 1));
    const Eigen::Matrix3d K = SpringHessianBlock(d, restLengths[s], Network.Stiffness[s], project);
    const std::array<int, 21>& slots = SpringSlots[s];
    for (int e = 0; e < 6; ++e)
    {
      const double v = K(DiagonalEntries[e][0], DiagonalEntries[e][1]);
      if (slots[e] != NotStored)
      {
        values[slots[e]] += v;
      }
      if (slots[6 + e] != NotStored)
      {
        values[slots[6 + e]] += v;
      }
    }
    if (slots[12] != NotStored)
    {
      for (int e = 0; e < 9; ++e)
      {
        values[slots[12 + e]] -= K(e / 3, e % 3);
      }
    }
  }
}

void HessianAssembly::AddPointBlock(int freePoint, const Eigen::Matrix3d& block)
{
  double* values = Hessian.valuePtr();
  for (int e = 0; e < 6; ++e)
  {
    values[PointSlots[freePoint][e]] += block(DiagonalEntries[e][0], DiagonalEntries[e][1]);
  }
}

void HessianAssembly::Assemble(const Eigen::VectorXd& restLengths, const Points& x, bool project,
  double shift, const ContactPenalty* contact)
{
  double* values = Hessian.valuePtr();
  std::fill(values, values + Hessian.nonZeros(), 0.0);
  this->AddSprings(restLengths, x, project);
  for (int slot : DiagonalSlots)
  {
    values[slot] += shift;
  }
  if (contact)
  {
    contact->ForEachHessianBlock(x,
      [this](int point, const Eigen::Matrix3d& block)
      {
        const int f = Dofs.FreeIndex[point];
        if (f >= 0)
        {
          this->AddPointBlock(f, block);
        }
      });
  }
}

Eigen::VectorXd HessianAssembly::Multiply(const Eigen::VectorXd& v) const
{
  return Hessian.selfadjointView<Eigen::Lower>() * v;
}

} // namespace springblend
