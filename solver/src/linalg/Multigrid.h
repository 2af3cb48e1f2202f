// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: smoothed-aggregation algebraic multigrid for the projected Hessian.
//
// The direct factor of the 3n x 3n Hessian fills like n^(4/3) and costs like n^2 to make for a
// 3D network; a multigrid hierarchy costs like its matrix. This one is the classical smoothed
// aggregation of Vanek, Mandel and Brezina (1996) for elasticity: points are grouped into
// aggregates over the matrix graph, each aggregate carries the six rigid motions of its points
// (the near-null space of a spring network's Hessian) as its coarse unknowns, the finest
// level's tentative prolongator is smoothed by one damped Jacobi step (the coarser ones are
// not: their matrices would fill in), and the coarse matrices are Galerkin products. A V-cycle with
// one forward Gauss-Seidel sweep before and one backward sweep after the coarse correction is a
// symmetric positive definite approximation of A^-1: a preconditioner for conjugate gradients and
// an initial Hessian for L-BFGS. The coarsest level is factored by SparseCholesky. docs/method.md,
// section 5.
#pragma once

#include "linalg/SparseCholesky.h"

#include <Eigen/Core>

#include <memory>

namespace springblend
{

class AggregationMultigrid
{
public:
  using Matrix = SparseCholesky::Matrix;

  /// Levels with at most `coarsestUnknowns` unknowns are factored, not coarsened further.
  explicit AggregationMultigrid(int coarsestUnknowns = 1500);
  ~AggregationMultigrid();
  AggregationMultigrid(const AggregationMultigrid&) = delete;
  AggregationMultigrid& operator=(const AggregationMultigrid&) = delete;

  /// A hierarchy for `lower` (the lower triangle of a symmetric positive definite matrix over
  /// 3 unknowns per node, node-major), with the rigid motions of `nodes` (#nodes x 3) as its
  /// near-null space. False where it finds the matrix not positive definite (a diagonal entry
  /// that is not positive, a coarsest level that Cholesky cannot factor); nothing is kept then.
  /// A hierarchy kept from an earlier Setup is rebuilt every RebuildEvery calls; in between
  /// only its finest level takes the new matrix (Multigrid.cpp).
  bool Setup(const Matrix& lower, const Eigen::MatrixX3d& nodes);
  bool HasHierarchy() const;
  void Reset();
  /// One V-cycle from zero for A x = b.
  Eigen::VectorXd Apply(const Eigen::VectorXd& b) const;
  /// The number of levels, and the unknowns of each (finest first).
  std::vector<int> LevelSizes() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace springblend
