// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the kept inverse of the projected Hessian behind one small interface.
//
// The equilibrium's iterations need of their linear algebra an inverse of the projected
// (positive definite) Hessian that is made now and then and applied often: the preconditioner
// of the truncated Newton's conjugate gradients and the initial Hessian of L-BFGS. Exact (a
// sparse Cholesky factor: its solve is also a Newton step) or approximate (a multigrid cycle:
// only a preconditioner). Another backend (a GPU, distributed) is one more
// implementation of this class.
#pragma once

#include "linalg/SparseCholesky.h"

#include "springblend/equilibrium/EquilibriumSolver.h"

#include <Eigen/Core>

#include <memory>

namespace springblend
{

class HessianInverse
{
public:
  using Matrix = SparseCholesky::Matrix;

  virtual ~HessianInverse() = default;

  /// The inverse of `lower` (the lower triangle of the Hessian over the free points, with the
  /// pattern given to Create); `nodes` are the free points (#free x 3). False where it cannot
  /// be made (not positive definite); nothing is kept then.
  virtual bool Factorize(const Matrix& lower, const Eigen::MatrixX3d& nodes) = 0;
  virtual bool HasFactor() const = 0;
  /// Forget the inverse (the next use needs a new Factorize).
  virtual void Reset() = 0;
  /// x = A^-1 b (exact) or an approximation of it (symmetric and positive definite in b).
  virtual Eigen::VectorXd Solve(const Eigen::VectorXd& b) const = 0;
  /// Whether Solve is exact (to single precision, which a Newton step that the line search
  /// checks needs no more than): a Newton step, not only a preconditioner.
  virtual bool IsExact() const = 0;
  /// Whether the kept factor is exact to single precision only (Solve's relative error about
  /// 1e-6 x the condition number's share).
  virtual bool IsSinglePrecision() const { return false; }
  /// The entries of a factor (its analysis' prediction), 0 where there is none.
  virtual double FactorEntries() const { return 0.0; }
  /// What it is, for reports ("CHOLMOD supernodal", "aggregation multigrid").
  virtual const char* Name() const = 0;

  /// The implementation of `kind` for matrices with the pattern of `pattern`.
  static std::unique_ptr<HessianInverse> Create(LinearSolver kind, const Matrix& pattern);
};

} // namespace springblend
