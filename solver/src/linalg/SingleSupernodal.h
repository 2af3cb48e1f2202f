// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: a single-precision supernodal Cholesky factor on CHOLMOD's symbolic
// analysis (used by SparseCholesky.cpp where the build has CHOLMOD).
//
// CHOLMOD 3 (SuiteSparse 5, Debian 12) factors in double precision only. The kept inverse of
// the projected Hessian needs no more than single precision (it is the preconditioner of
// conjugate gradients and L-BFGS's initial Hessian, checked against the exact gradient), and a
// factorization is mostly dense updates and memory traffic, both twice as fast in float. This
// class takes CHOLMOD's ordering and supernodes and does the numeric part itself,
// right-looking: each supernode's diagonal block by LAPACK's spotrf, the rows below it by
// strsm, its whole update by one ssyrk, scattered into the supernodes of its rows. One BLAS call
// per supernode where CHOLMOD's left-looking code makes one per pair of supernodes: several
// times faster on the ICT face's shell (67k unknowns, 19 million entries in L). A factor of a
// million entries or more is factored and solved on OpenMP's threads (the machine's cores, or
// OMP_NUM_THREADS), one part of its tree (whole subtrees) per thread, then the supernodes
// above them, which makes both faster again; a large supernode (the top's, or any of a factor
// too small to split) is factored in tiles of columns on those threads. Every BLAS call runs
// on its caller's thread: OpenBLAS's own threads, whose start and idle spin cost more than
// they gain on a supernode (4x on a factor of 0.8 million entries), are never woken
// (bench/README.md, twenty-sixth round).
#pragma once

#include <cholmod.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <utility>
#include <vector>

namespace springblend
{

class SingleSupernodalFactor
{
public:
  /// The lower triangle of a symmetric matrix, column major, compressed.
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

  /// Takes the structure of CHOLMOD's supernodal symbolic factor of `lower` (ordering,
  /// supernodes, their rows) and finds where each stored entry of `lower` goes in the factor.
  /// False where the symbolic factor is not supernodal or does not hold `lower`'s pattern.
  bool Analyze(const cholmod_factor& symbolic, const Matrix& lower);
  bool IsAnalyzed() const { return !this->Positions.empty(); }
  /// The threads its factorization and solves run on: one per part of the tree's split (1:
  /// no split).
  int Threads() const { return this->Parts.empty() ? 1 : static_cast<int>(this->Parts.size()); }
  /// The numeric factorization of `lower` with its diagonal scaled by 1 + `shift` (the
  /// analyzed pattern). False where a pivot is not positive in single precision; the factor is
  /// then gone.
  bool Factorize(const Matrix& lower, double shift = 0.0);
  /// Forget the factor (not the analysis).
  void Clear();
  /// x = A^-1 b to single precision (relative error about 1e-6 x the condition number's
  /// share).
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const;

private:
  /// Supernode s: columns First .. First + Columns - 1, a dense column-major block of their
  /// rows at Values[Offset] (the diagonal block on top, Below more rows under it, at
  /// BelowRows).
  struct Supernode
  {
    int First, Columns, Below;
    long Offset;
    const int* BelowRows;
  };
  Supernode Node(int s) const;
  /// Splits the supernodal tree into one part per OpenMP thread (Parts, Top); left empty
  /// where the factor is too small to gain from it.
  void SplitTree();
  /// The triangular solves L z = y, L^T w = z in place over the supernodes `first` .. `last`
  /// (both directions ascending in index order as given; the caller orders them).
  void Forward(int first, int last, float* y, float* work) const;
  void Backward(int first, int last, float* y, float* work) const;
  /// Subtracts supernode `node`'s update (`update`, Below x Below, lower) from the supernodes
  /// that own its rows.
  /// (Into `top`, where given, for the supernodes of the top: their copy at TopOffset.)
  void Scatter(const Supernode& node, const float* update, std::vector<int>& relative, float* top);
  /// Supernode s's factorization and the scatter of its update (`update` holds it), a large
  /// one in tiles on `threads` OpenMP threads; false where a pivot is not positive.
  bool FactorNode(int s, float* update, std::vector<int>& relative, float* top, int threads);
  /// The supernodes of part `part`, children before parents; updates of the top into `top`.
  bool FactorPart(int part, float* top);

  std::vector<int> Perm;       ///< factor row i is the matrix's row Perm[i]
  std::vector<int> Super;      ///< first column of each supernode, then n
  std::vector<int> RowStart;   ///< each supernode's first entry in Rows, then their count
  std::vector<int> ValueStart; ///< each supernode's first entry in Values, then their count
  std::vector<int> Rows;       ///< each supernode's rows, ascending
  std::vector<int> Owner;      ///< per column, its supernode
  std::vector<int> Positions;  ///< per stored entry of the analyzed matrix, its place in Values
  long LargestUpdate = 0;      ///< entries of the largest supernode update
  int LargestRows = 0;         ///< rows of the tallest supernode
  std::vector<float> Values;
  /// Sets of whole subtrees (ranges of supernodes, postordered), no supernode of one set an
  /// ancestor of another's, about equal in factor entries, each solved on a thread of its own
  /// (at most one set per OpenMP thread); Top, the supernodes above them (ascending), solved
  /// by one. Empty: one thread for all.
  std::vector<std::vector<std::pair<int, int>>> Parts;
  std::vector<int> Top;
  std::vector<long> TopOffset; ///< per supernode, its place in a copy of the top (-1: none)
  long TopEntries = 0;         ///< the top's entries
};

} // namespace springblend
