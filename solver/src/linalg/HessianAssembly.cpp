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

namespace
{
/// Per free point p, the free points of larger index that a spring couples it to (the blocks
/// below its diagonal block), in order and once each: Below[Start[p]] .. Below[Start[p + 1] - 1].
struct BlocksBelow
{
  std::vector<int> Start, Below;
  BlocksBelow(const SpringNetwork& network, const DegreesOfFreedom& dofs)
    : Start(static_cast<size_t>(dofs.FreePoints) + 1, 0)
  {
    const int points = dofs.FreePoints;
    const auto coupled = [&](Eigen::Index s, int& low, int& high)
    {
      const int a = dofs.FreeIndex[network.Ends(s, 0)];
      const int b = dofs.FreeIndex[network.Ends(s, 1)];
      low = std::min(a, b);
      high = std::max(a, b);
      return low >= 0 && low != high;
    };
    int low = 0, high = 0;
    for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
    {
      if (coupled(s, low, high))
      {
        ++Start[low + 1];
      }
    }
    for (int p = 0; p < points; ++p)
    {
      Start[p + 1] += Start[p];
    }
    Below.resize(static_cast<size_t>(Start[points]));
    std::vector<int> next(Start.begin(), Start.end() - 1);
    for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
    {
      if (coupled(s, low, high))
      {
        Below[next[low]++] = high;
      }
    }
    int kept = 0; // sorted, then moved down without repeats (two springs on one pair)
    for (int p = 0; p < points; ++p)
    {
      const int begin = Start[p], end = Start[p + 1];
      std::sort(Below.begin() + begin, Below.begin() + end);
      Start[p] = kept;
      for (int k = begin; k < end; ++k)
      {
        if (k == begin || Below[k] != Below[k - 1])
        {
          Below[kept++] = Below[k];
        }
      }
    }
    Start[points] = kept;
    Below.resize(static_cast<size_t>(kept));
  }
};
} // namespace

void HessianAssembly::BuildPattern()
{
  const BlocksBelow blocks(Network, Dofs);
  const int points = Dofs.FreePoints;
  // Column 3p + c: rows 3p + c .. 3p + 2 (the lower triangle of the diagonal block: every
  // free point has one, contact adds to it), then the three rows of each block below.
  const int n = 3 * points;
  std::vector<int> outer(static_cast<size_t>(n) + 1, 0);
  for (int p = 0; p < points; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      outer[3 * p + c + 1] =
        outer[3 * p + c] + (3 - c) + 3 * (blocks.Start[p + 1] - blocks.Start[p]);
    }
  }
  Hessian.resize(n, n);
  Hessian.resizeNonZeros(outer[n]);
  std::copy(outer.begin(), outer.end(), Hessian.outerIndexPtr());
  int* inner = Hessian.innerIndexPtr();
  for (int p = 0; p < points; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      int k = outer[3 * p + c];
      for (int r = c; r < 3; ++r)
      {
        inner[k++] = 3 * p + r;
      }
      for (int q = blocks.Start[p]; q < blocks.Start[p + 1]; ++q)
      {
        for (int r = 0; r < 3; ++r)
        {
          inner[k++] = 3 * blocks.Below[q] + r;
        }
      }
    }
  }
  std::fill(Hessian.valuePtr(), Hessian.valuePtr() + outer[n], 0.0);

  // Column 3p + c begins with its diagonal entry and the rest of point p's diagonal block.
  DiagonalSlots.assign(outer.begin(), outer.end() - 1);
  PointSlots.resize(Dofs.FreePoints);
  for (int p = 0; p < Dofs.FreePoints; ++p)
  {
    for (int e = 0; e < 6; ++e)
    {
      const int r = DiagonalEntries[e][0], c = DiagonalEntries[e][1];
      PointSlots[p][e] = outer[3 * p + c] + r - c;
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
      // The block's three rows follow each other in each of its columns.
      const std::array<int, 3> columns =
        BlockSlots(std::max(a, b), std::min(a, b), Network.Ends(s, 0), Network.Ends(s, 1));
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          slots[12 + 3 * r + c] = columns[c] + r;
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
  // Point col's three columns hold the same blocks below its diagonal block, which has one
  // entry fewer in each next column: one search finds the block in all three.
  const int* outer = Hessian.outerIndexPtr();
  const int first = Slot(3 * row, 3 * col);
  if (first >= outer[3 * col + 1] || Hessian.innerIndexPtr()[first] != 3 * row)
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    slots[c] = outer[3 * col + c] + (first - outer[3 * col]) - c;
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
