// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the sparse Cholesky factorization behind one small interface.
//
// The equilibrium solver needs four things of its linear algebra: a symbolic analysis once
// per sparsity pattern, numeric factorizations that may fail (an indefinite exact Hessian is
// expected), solves with the kept factor, and nothing else. CHOLMOD's supernodal LL^T where
// the build found it (SPRINGBLEND_HAVE_CHOLMOD), Eigen's SimplicialLLT otherwise; another
// backend (multigrid, a GPU) is one more implementation of this class.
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
  /// What the numeric factorizations and solves keep. Single: with CHOLMOD, a
  /// single-precision supernodal factor on CHOLMOD's analysis (SingleSupernodal.h; faster to
  /// factor and half the memory traffic to solve with, relative error about 1e-6), for the
  /// uses that need an approximate inverse only. Where a pivot is not positive in single
  /// precision (a near-null direction's pivot is round-off there), it factors A + d diag(A),
  /// d from float's epsilon up to 100 times that; where that fails too, CHOLMOD's double
  /// factorization decides and is kept.
  /// Without CHOLMOD both are Eigen's double SimplicialLLT.
  enum class Precision
  {
    Double,
    Single,
  };

  explicit SparseCholesky(Precision precision = Precision::Double);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Symbolic analysis (fill-reducing ordering) of the pattern of `lower`; forgets any factor.
  /// `blockSize` > 1 (3: a point's coordinates) orders the graph of the matrix's blocks of that
  /// many unknowns instead of the matrix's own (blockSize^2 times smaller, the same fill).
  void AnalyzePattern(const Matrix& lower, int blockSize = 1);
  /// Numeric factorization of `lower` (same pattern as analyzed). False where the matrix is
  /// not positive definite; the factor is then gone.
  bool Factorize(const Matrix& lower);
  /// Whether a factor is kept.
  bool HasFactor() const;
  /// Whether the kept factor is the single-precision one.
  bool IsSinglePrecision() const;
  /// The threads the kept factor's factorization and solves run on (1 but for a large
  /// single-precision factor, whose tree is split among OpenMP's threads at the analysis).
  int Threads() const;
  /// Forget the factor (the next solve needs a new factorization).
  void Reset();
  /// x = A^-1 b with the kept factor, in its precision.
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const;
  /// X = A^-1 B for several right-hand sides at once (one pass over a double factor for all).
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const;
  /// The entries of the factor the analysis predicts (0 without CHOLMOD: unknown).
  double FactorEntries() const;
  /// Which implementation this build uses ("CHOLMOD supernodal", "Eigen SimplicialLLT").
  static const char* BackendName();

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace springblend
