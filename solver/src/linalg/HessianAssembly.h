// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the free degrees of freedom of a network and the assembly of the
// Hessian of the equilibrium's energy over them.
//
// The sparsity pattern (lower triangle, 3 x 3 blocks per spring and per point) is built once
// per network and set of fixed points, with the place of every spring's 21 lower-triangle
// entries in the value array, so that an assembly is a pass over the springs that adds into
// fixed slots: no triplets, no sorting, the same pattern for the kept factorization's
// symbolic analysis. The springs' blocks come from SpringEnergy.h, the contact term's from
// Contact.h: each term owns its derivatives, this unit only places them.
#pragma once

#include "linalg/SparseCholesky.h"

#include "springblend/energy/EnergyTerm.h"
#include "springblend/energy/SpringNetwork.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace springblend
{

/// Which points move: #P flags in, a numbering of the free points out.
struct DegreesOfFreedom
{
  DegreesOfFreedom(int pointCount, const std::vector<bool>& fixed);

  std::vector<int> FreeIndex; ///< per point, its index among the free points, or -1
  int FreePoints = 0;

  bool AllFree() const { return FreePoints == static_cast<int>(FreeIndex.size()); }
  /// The 3#free entries of a 3#P vector that belong to free points.
  Eigen::VectorXd Restrict(const Eigen::VectorXd& full) const;
  /// x = from + t step on the free points (`step` has 3#free entries); fixed rows untouched.
  void AddStep(Points& x, const Points& from, const Eigen::VectorXd& step, double t) const;
};

class HessianAssembly : private HessianSink
{
public:
  HessianAssembly(const SpringNetwork& network, const DegreesOfFreedom& dofs);

  /// The Hessian at `x` (#P by 3) of the springs (each block per-spring projected to be
  /// positive semi-definite when `project`) and of the other `terms` (each projected its own
  /// way when `project`), plus `shift` on the diagonal.
  void Assemble(const Eigen::VectorXd& restLengths, const Points& x, bool project, double shift,
    const std::vector<const EnergyTerm*>& terms);

  /// The lower triangle assembled last (its pattern is fixed at construction): everything
  /// but the off-pattern blocks.
  const SparseCholesky::Matrix& Lower() const { return this->Hessian; }

  /// H v with the full symmetric matrix, the off-pattern blocks included.
  Eigen::VectorXd Multiply(const Eigen::VectorXd& v) const;

  /// Blocks assembled last that couple free points no spring couples (self-contact: a point
  /// and a triangle's corners). They are kept apart, as (row, col, block) of free points,
  /// and left out of Lower(), so that the pattern (and its symbolic analysis) never changes;
  /// the factor is then a preconditioner of the full Hessian. docs/method.md, section 5.
  struct OffPatternBlock
  {
    int Row, Col;
    Eigen::Matrix3d Block;
  };
  const std::vector<OffPatternBlock>& OffPattern() const { return this->Extra; }

private:
  void BuildPattern();
  void BuildTetPairSlots();
  int Slot(int row, int col) const;
  void AddSprings(const Eigen::VectorXd& restLengths, const Points& x, bool project);
  void AddPointBlock(int freePoint, const Eigen::Matrix3d& block);
  // HessianSink: the other terms' blocks; fixed points drop out.
  void Add(int i, int j, const Eigen::Matrix3d& block) override;
  void AddTetBlocks(Eigen::Index t, const std::array<Eigen::Matrix3d, 10>& lower) override;
  /// Adds an off-diagonal block of free points (row > col as blocks) given in row orientation
  /// at the three column starts `slots`.
  void AddLowerBlock(const int* slots, const Eigen::Matrix3d& lower);
  /// The three column starts of the lower-triangle block of free points (row, col), row > col.
  std::array<int, 3> BlockSlots(int row, int col, int i, int j) const;
  /// The same; false where the pattern has no such block.
  bool FindBlockSlots(int row, int col, std::array<int, 3>& slots) const;

  const SpringNetwork& Network;
  const DegreesOfFreedom& Dofs;
  SparseCholesky::Matrix Hessian;
  /// Per spring, where its 21 lower-triangle entries go in Hessian's values: 6 for (i,i), 6
  /// for (j,j), 9 for the off-diagonal block; -1 where a point is fixed.
  std::vector<std::array<int, 21>> SpringSlots;
  std::vector<int> DiagonalSlots;             ///< per free DOF
  std::vector<std::array<int, 6>> PointSlots; ///< per free point, its diagonal block's entries
  /// Per tet and pair of corners (a > b, in the order of TetPair), the three column starts of
  /// the pair's block (-1 where a corner is fixed).
  std::vector<std::array<int, 18>> TetPairSlots;
  /// Per tet, bit p set where pair p's block is stored transposed (its second corner has the
  /// larger free index).
  std::vector<unsigned char> TetPairTransposed;
  std::vector<OffPatternBlock> Extra; ///< OffPattern()
};

} // namespace springblend
