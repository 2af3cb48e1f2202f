// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the Hessian's fixed sparsity pattern and its assembly.
#include "linalg/HessianAssembly.h"

#include "springblend/energy/SpringEnergy.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <string>

namespace springblend
{

namespace
{
/// The place of an entry the lower triangle does not store.
constexpr int NotStored = -1;

/// The index of the corner pair (a, b), a != b, of a tet among its six pairs.
int TetPair(int a, int b)
{
  const int high = std::max(a, b), low = std::min(a, b);
  return high * (high - 1) / 2 + low; // (1,0) 0, (2,0) 1, (2,1) 2, (3,0) 3, (3,1) 4, (3,2) 5
}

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
  this->BuildTetPairSlots();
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

void HessianAssembly::BuildTetPairSlots()
{
  TetPairSlots.resize(Network.Tets.rows());
  TetPairTransposed.assign(Network.Tets.rows(), 0);
  for (Eigen::Index t = 0; t < Network.Tets.rows(); ++t)
  {
    TetPairSlots[t].fill(NotStored);
    for (int a = 1; a < 4; ++a)
    {
      for (int b = 0; b < a; ++b)
      {
        const int i = Network.Tets(t, a), j = Network.Tets(t, b);
        const int fi = Dofs.FreeIndex[i], fj = Dofs.FreeIndex[j];
        if (fi >= 0 && fj >= 0)
        {
          const std::array<int, 3> slots = BlockSlots(std::max(fi, fj), std::min(fi, fj), i, j);
          std::copy(slots.begin(), slots.end(), TetPairSlots[t].begin() + 3 * TetPair(a, b));
          if (fj > fi)
          {
            TetPairTransposed[t] |= static_cast<unsigned char>(1u << TetPair(a, b));
          }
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

bool HessianAssembly::FindBlockSlots(int row, int col, std::array<int, 3>& slots) const
{
  for (int c = 0; c < 3; ++c)
  {
    slots[c] = Slot(3 * row, 3 * col + c);
    if (slots[c] >= Hessian.outerIndexPtr()[3 * col + c + 1] ||
      Hessian.innerIndexPtr()[slots[c]] != 3 * row)
    {
      return false;
    }
  }
  return true;
}

std::array<int, 3> HessianAssembly::BlockSlots(int row, int col, int i, int j) const
{
  std::array<int, 3> slots;
  if (!FindBlockSlots(row, col, slots))
  {
    throw Error("a tet couples points " + std::to_string(i) + " and " + std::to_string(j) +
      ", which no spring couples");
  }
  return slots;
}

void HessianAssembly::AddLowerBlock(const int* slots, const Eigen::Matrix3d& lower)
{
  // In each of the block's three columns its rows are contiguous.
  double* values = Hessian.valuePtr();
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      values[slots[c] + r] += lower(r, c);
    }
  }
}

void HessianAssembly::Add(int i, int j, const Eigen::Matrix3d& block)
{
  const int a = Dofs.FreeIndex[i];
  const int b = Dofs.FreeIndex[j];
  if (a < 0 || b < 0)
  {
    return;
  }
  if (a == b)
  {
    this->AddPointBlock(a, block);
    return;
  }
  // The lower triangle holds the block of (row, col) = (larger, smaller) free index.
  const Eigen::Matrix3d lower = a > b ? block : Eigen::Matrix3d(block.transpose());
  std::array<int, 3> slots;
  if (FindBlockSlots(std::max(a, b), std::min(a, b), slots))
  {
    this->AddLowerBlock(slots.data(), lower);
  }
  else
  {
    Extra.push_back({ std::max(a, b), std::min(a, b), lower });
  }
}

void HessianAssembly::AddTetBlocks(Eigen::Index t, const std::array<Eigen::Matrix3d, 10>& lower)
{
  for (int a = 0; a < 4; ++a)
  {
    const int f = Dofs.FreeIndex[Network.Tets(t, a)];
    if (f >= 0)
    {
      this->AddPointBlock(f, lower[a * (a + 1) / 2 + a]);
    }
  }
  const int* slots = TetPairSlots[t].data();
  const unsigned transposed = TetPairTransposed[t];
  for (int a = 1, p = 0; a < 4; ++a)
  {
    for (int b = 0; b < a; ++b, ++p)
    {
      const int* column = slots + 3 * p;
      if (column[0] != NotStored)
      {
        const Eigen::Matrix3d& block = lower[a * (a + 1) / 2 + b];
        this->AddLowerBlock(
          column, transposed & (1u << p) ? Eigen::Matrix3d(block.transpose()) : block);
      }
    }
  }
}

void HessianAssembly::Assemble(const Eigen::VectorXd& restLengths, const Points& x, bool project,
  double shift, const std::vector<const EnergyTerm*>& terms)
{
  double* values = Hessian.valuePtr();
  std::fill(values, values + Hessian.nonZeros(), 0.0);
  Extra.clear();
  this->AddSprings(restLengths, x, project);
  for (int slot : DiagonalSlots)
  {
    values[slot] += shift;
  }
  for (const EnergyTerm* term : terms)
  {
    term->AddHessian(x, project, *this);
  }
}

Eigen::VectorXd HessianAssembly::Multiply(const Eigen::VectorXd& v) const
{
  Eigen::VectorXd product = Hessian.selfadjointView<Eigen::Lower>() * v;
  for (const OffPatternBlock& extra : Extra)
  {
    product.segment<3>(3 * extra.Row) += extra.Block * v.segment<3>(3 * extra.Col);
    product.segment<3>(3 * extra.Col) += extra.Block.transpose() * v.segment<3>(3 * extra.Row);
  }
  return product;
}

} // namespace springblend
