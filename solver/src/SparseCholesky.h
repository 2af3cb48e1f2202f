// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the sparse Cholesky factorization behind one small interface.
//
// The equilibrium solver needs four things of its linear algebra: a symbolic analysis once
// per sparsity pattern, numeric factorizations that may fail (an indefinite exact Hessian is
// expected), solves with the kept factor, and nothing else. CHOLMOD's supernodal LL^T where
// the build found it (SPRINGBLEND_HAVE_CHOLMOD), Eigen's SimplicialLLT otherwise; another
// backend (single precision, multigrid, a GPU) is one more implementation of this class.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>

namespace springblend
{

class SparseCholesky
{
public:
  /// The lower triangle of a symmetric matrix, column major.
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Symbolic analysis (fill-reducing ordering) of the pattern of `lower`; forgets any factor.
  void AnalyzePattern(const Matrix& lower);
  /// Numeric factorization of `lower` (same pattern as analyzed). False where the matrix is
  /// not positive definite; the factor is then gone.
  bool Factorize(const Matrix& lower);
  /// Whether a factor is kept.
  bool HasFactor() const;
  /// Forget the factor (the next solve needs a new factorization).
  void Reset();
  /// x = A^-1 b with the kept factor.
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const;
  /// x = A^-1 b to single precision (relative error about 1e-6): with CHOLMOD, by a
  /// single-precision copy of the factor made at the first such solve after a factorization
  /// (half the memory traffic, which is a solve's time: 1.5x faster on the ICT face's shell);
  /// Solve otherwise. For the uses that need an approximate inverse only.
  Eigen::VectorXd SolveApproximately(const Eigen::VectorXd& b) const;
  /// X = A^-1 B for several right-hand sides at once (one pass over the factor for all), in
  /// double precision.
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const;
  /// Which implementation this build uses ("CHOLMOD supernodal", "Eigen SimplicialLLT").
  static const char* BackendName();

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace springblend
