// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: smoothed-aggregation algebraic multigrid (Multigrid.h).
#include "linalg/Multigrid.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <vector>

#include <omp.h>

namespace springblend
{

namespace
{

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

/// The hierarchy stops at this many levels even above CoarsestUnknowns (a guard: each level
/// coarsens about tenfold, so 1,500 unknowns are reached long before it).
constexpr int MostLevels = 10;
/// Rigid motions per aggregate (3 translations, 3 rotations).
constexpr int Modes = 6;
/// The strength of coupling (Aggregate) below which the coarse levels' aggregation ignores a
/// coupling; on the finest level every spring couples. Without it the second level of a 16k
/// bent bar (5,148 unknowns, 500 entries per row) made a handful of aggregates, and the
/// V-cycle did little; 0.08 (Vanek's value) coarsens it well (bench/README.md).
constexpr double CoarseStrengthThreshold = 0.08;
/// Only the finest level's prolongator is smoothed; the coarser ones are the tentative ones
/// (plain aggregation). Smoothed there too, the third level of the 64k bent bar (3,108
/// unknowns) was 90 % dense and its Galerkin products most of a setup, with the same
/// iterations, a slower step (bench/README.md).
/// Setup rebuilds the whole hierarchy every this many calls; between, only the finest level
/// takes the new matrix. On the bent bar's 6-step sweep rebuilding every time was slowest (the
/// Galerkin products dominate), never rebuilding took twice the iterations, every 4th was
/// fastest (bench/README.md).
constexpr int RebuildEvery = 4;

struct Level
{
  RowMatrix A;                     ///< the whole symmetric matrix
  Eigen::VectorXd InverseDiagonal; ///< of A, for Gauss-Seidel
  RowMatrix P;                     ///< prolongator to this level from the next coarser one
  RowMatrix R;                     ///< P^T
};

/// Rows of `a` per thread below which a Galerkin product stays on fewer threads.
constexpr Eigen::Index ParallelRows = 2500;

/// a b, the rows of `a` shared among OpenMP's threads, one contiguous block each (Eigen's
/// sparse products are serial; the Galerkin products are most of a setup).
RowMatrix Product(const RowMatrix& a, const RowMatrix& b)
{
  const Eigen::Index rows = a.rows();
  const int threads =
    static_cast<int>(std::min<Eigen::Index>(omp_get_max_threads(), rows / ParallelRows));
  if (threads < 2)
  {
    return a * b;
  }
  std::vector<RowMatrix> blocks(static_cast<size_t>(threads));
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int t = 0; t < threads; ++t)
  {
    const Eigen::Index first = t * rows / threads, next = (t + 1) * rows / threads;
    blocks[t] = a.middleRows(first, next - first) * b;
  }
  Eigen::Index entries = 0;
  for (const RowMatrix& block : blocks)
  {
    entries += block.nonZeros();
  }
  RowMatrix result(rows, b.cols());
  result.resizeNonZeros(entries);
  int* outer = result.outerIndexPtr();
  outer[0] = 0;
  Eigen::Index row = 0, entry = 0;
  for (const RowMatrix& block : blocks)
  {
    std::copy(block.valuePtr(), block.valuePtr() + block.nonZeros(), result.valuePtr() + entry);
    std::copy(block.innerIndexPtr(), block.innerIndexPtr() + block.nonZeros(),
      result.innerIndexPtr() + entry);
    for (Eigen::Index r = 1; r <= block.rows(); ++r)
    {
      outer[row + r] = static_cast<int>(entry) + block.outerIndexPtr()[r];
    }
    row += block.rows();
    entry += block.nonZeros();
  }
  return result;
}

/// Node of every unknown, from the first unknown of every node (nodes + 1 entries).
std::vector<int> NodeOfUnknowns(const std::vector<int>& starts)
{
  std::vector<int> node(starts.back());
  for (size_t n = 0; n + 1 < starts.size(); ++n)
  {
    std::fill(node.begin() + starts[n], node.begin() + starts[n + 1], static_cast<int>(n));
  }
  return node;
}

/// Aggregates of the nodes over the strong couplings of A (Vanek's two passes): a node whose
/// strong neighbours are all free starts an aggregate of itself and them; a node left over
/// joins an aggregate of a strong neighbour (or starts its own when it has none). Nodes n, m
/// are strongly coupled where the Frobenius norm of their block is at least `threshold` x
/// sqrt(|A_nn| |A_mm|): on the coarse levels, whose graphs the smoothed prolongators make
/// dense, the weak couplings would make a few huge aggregates.
std::vector<int> Aggregate(
  const RowMatrix& A, const std::vector<int>& starts, double threshold, int& count)
{
  const int nodes = static_cast<int>(starts.size()) - 1;
  const std::vector<int> nodeOf = NodeOfUnknowns(starts);
  std::vector<std::vector<std::pair<int, double>>> blocks(nodes);
  std::vector<double> self(nodes, 0.0);
  for (int n = 0; n < nodes; ++n)
  {
    std::vector<std::pair<int, double>>& list = blocks[n];
    for (int row = starts[n]; row < starts[n + 1]; ++row)
    {
      for (RowMatrix::InnerIterator it(A, row); it; ++it)
      {
        list.emplace_back(nodeOf[it.col()], it.value() * it.value());
      }
    }
    std::sort(list.begin(), list.end(),
      [](const std::pair<int, double>& a, const std::pair<int, double>& b)
      { return a.first < b.first; });
    size_t kept = 0;
    for (size_t e = 0; e < list.size(); ++e)
    {
      if (kept > 0 && list[kept - 1].first == list[e].first)
      {
        list[kept - 1].second += list[e].second;
      }
      else
      {
        list[kept++] = list[e];
      }
    }
    list.resize(kept);
    for (const auto& entry : list)
    {
      if (entry.first == n)
      {
        self[n] = std::sqrt(entry.second);
      }
    }
  }
  std::vector<std::vector<int>> neighbours(nodes);
  for (int n = 0; n < nodes; ++n)
  {
    for (const auto& entry : blocks[n])
    {
      const int m = entry.first;
      if (m != n && std::sqrt(entry.second) >= threshold * std::sqrt(self[n] * self[m]))
      {
        neighbours[n].push_back(m);
      }
    }
    blocks[n].clear();
    blocks[n].shrink_to_fit();
  }
  std::vector<int> aggregate(nodes, -1);
  count = 0;
  for (int n = 0; n < nodes; ++n)
  {
    if (aggregate[n] >= 0 || neighbours[n].empty())
    {
      continue;
    }
    const bool free = std::all_of(
      neighbours[n].begin(), neighbours[n].end(), [&](int m) { return aggregate[m] < 0; });
    if (free)
    {
      aggregate[n] = count;
      for (int m : neighbours[n])
      {
        aggregate[m] = count;
      }
      ++count;
    }
  }
  const std::vector<int> firstPass = aggregate;
  for (int n = 0; n < nodes; ++n)
  {
    if (aggregate[n] >= 0)
    {
      continue;
    }
    for (int m : neighbours[n])
    {
      if (firstPass[m] >= 0)
      {
        aggregate[n] = firstPass[m];
        break;
      }
    }
    if (aggregate[n] < 0)
    {
      aggregate[n] = count++;
    }
  }
  return aggregate;
}

/// The tentative prolongator: per aggregate, an orthonormal basis of the near-null space `B`
/// restricted to its unknowns (modified Gram-Schmidt, dependent modes dropped); the coarse
/// near-null space (the coefficients of B in those bases) into `coarseB`, the first coarse
/// unknown of every aggregate into `coarseStarts`.
RowMatrix TentativeProlongator(const std::vector<int>& starts, const std::vector<int>& aggregate,
  int aggregates, const Eigen::MatrixXd& B, Eigen::MatrixXd& coarseB,
  std::vector<int>& coarseStarts)
{
  std::vector<std::vector<int>> unknowns(aggregates);
  for (size_t n = 0; n < aggregate.size(); ++n)
  {
    for (int u = starts[n]; u < starts[n + 1]; ++u)
    {
      unknowns[aggregate[n]].push_back(u);
    }
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(B.rows()) * Modes);
  std::vector<Eigen::MatrixXd> coarseBlocks(aggregates);
  coarseStarts.assign(1, 0);
  for (int a = 0; a < aggregates; ++a)
  {
    const std::vector<int>& rows = unknowns[a];
    Eigen::MatrixXd local(rows.size(), B.cols());
    for (size_t r = 0; r < rows.size(); ++r)
    {
      local.row(r) = B.row(rows[r]);
    }
    Eigen::MatrixXd q(rows.size(), B.cols());
    int kept = 0;
    for (Eigen::Index c = 0; c < local.cols(); ++c)
    {
      Eigen::VectorXd v = local.col(c);
      const double norm = v.norm();
      for (int k = 0; k < kept; ++k)
      {
        v -= q.col(k).dot(v) * q.col(k);
      }
      if (v.norm() > 1e-8 * std::max(norm, 1e-300) && norm > 0.0)
      {
        q.col(kept++) = v.normalized();
      }
    }
    coarseBlocks[a] = q.leftCols(kept).transpose() * local;
    for (size_t r = 0; r < rows.size(); ++r)
    {
      for (int k = 0; k < kept; ++k)
      {
        entries.emplace_back(rows[r], coarseStarts.back() + k, q(r, k));
      }
    }
    coarseStarts.push_back(coarseStarts.back() + kept);
  }
  coarseB.resize(coarseStarts.back(), B.cols());
  for (int a = 0; a < aggregates; ++a)
  {
    coarseB.middleRows(coarseStarts[a], coarseBlocks[a].rows()) = coarseBlocks[a];
  }
  RowMatrix P(B.rows(), coarseStarts.back());
  P.setFromTriplets(entries.begin(), entries.end());
  return P;
}

/// The spectral radius of D^-1 A, by a few power iterations.
double JacobiSpectralRadius(const RowMatrix& A, const Eigen::VectorXd& inverseDiagonal)
{
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(A.rows(), 1.0, 2.0);
  double radius = 1.0;
  for (int i = 0; i < 12; ++i)
  {
    Eigen::VectorXd w = inverseDiagonal.cwiseProduct(A * v);
    radius = w.norm() / std::max(v.norm(), 1e-300);
    v = w / std::max(w.norm(), 1e-300);
  }
  return radius;
}

/// The whole symmetric matrix, row major, from its lower triangle.
RowMatrix WholeMatrix(const SparseCholesky::Matrix& lower)
{
  const SparseCholesky::Matrix whole = lower.selfadjointView<Eigen::Lower>();
  return whole;
}

/// The inverse of A's diagonal; false where an entry is not positive (A is not definite).
bool InvertDiagonal(const RowMatrix& A, Eigen::VectorXd& inverse)
{
  inverse = A.diagonal();
  for (Eigen::Index i = 0; i < inverse.size(); ++i)
  {
    if (!(inverse[i] > 0.0) || !std::isfinite(inverse[i]))
    {
      return false;
    }
    inverse[i] = 1.0 / inverse[i];
  }
  return true;
}

/// One Gauss-Seidel sweep on A x = b, rows ascending (forward) or descending.
void GaussSeidel(const RowMatrix& A, const Eigen::VectorXd& inverseDiagonal,
  const Eigen::VectorXd& b, Eigen::VectorXd& x, bool forward)
{
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* values = A.valuePtr();
  for (int k = 0; k < n; ++k)
  {
    const int i = forward ? k : n - 1 - k;
    double sum = b[i];
    for (int e = outer[i]; e < outer[i + 1]; ++e)
    {
      sum -= values[e] * x[inner[e]];
    }
    x[i] += sum * inverseDiagonal[i];
  }
}

} // namespace

struct AggregationMultigrid::Internals
{
  std::vector<Level> Levels;
  SparseCholesky Coarsest;
  int CoarsestUnknowns = 1500;
  bool Ready = false;
  int Refreshes = 0;

  Eigen::VectorXd Cycle(size_t l, const Eigen::VectorXd& b) const
  {
    if (l + 1 == Levels.size())
    {
      return Coarsest.Solve(b);
    }
    const Level& level = Levels[l];
    Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
    GaussSeidel(level.A, level.InverseDiagonal, b, x, true);
    const Eigen::VectorXd residual = b - level.A * x;
    x += level.P * Cycle(l + 1, level.R * residual);
    GaussSeidel(level.A, level.InverseDiagonal, b, x, false);
    return x;
  }
};

AggregationMultigrid::AggregationMultigrid(int coarsestUnknowns)
  : Impl(new Internals)
{
  this->Impl->CoarsestUnknowns = std::max(coarsestUnknowns, 1);
}

AggregationMultigrid::~AggregationMultigrid() = default;

bool AggregationMultigrid::Setup(const Matrix& lower, const Eigen::MatrixX3d& nodes)
{
  Internals& impl = *this->Impl;
  if (impl.Ready && impl.Levels.size() > 1 && ++impl.Refreshes % RebuildEvery != 0)
  {
    // Only the finest level takes the new matrix: its smoother sees the current stiffness,
    // the coarse corrections are those of a recent Hessian.
    Level& finest = impl.Levels.front();
    finest.A = WholeMatrix(lower);
    if (InvertDiagonal(finest.A, finest.InverseDiagonal))
    {
      return true;
    }
    this->Reset();
    return false;
  }
  impl.Ready = false;
  impl.Levels.clear();
  // The near-null space: the rigid motions about the centroid, lengths scaled to about 1.
  const Eigen::RowVector3d center = nodes.colwise().mean();
  const double scale = std::max((nodes.rowwise() - center).cwiseAbs().maxCoeff(), 1e-300);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(3 * nodes.rows(), Modes);
  std::vector<int> starts(nodes.rows() + 1);
  for (Eigen::Index n = 0; n < nodes.rows(); ++n)
  {
    const Eigen::RowVector3d p = (nodes.row(n) - center) / scale;
    B.block<3, 3>(3 * n, 0).setIdentity();
    B.block<3, 3>(3 * n, 3) << 0.0, p.z(), -p.y(), -p.z(), 0.0, p.x(), p.y(), -p.x(), 0.0;
    starts[n] = static_cast<int>(3 * n);
  }
  starts.back() = static_cast<int>(3 * nodes.rows());

  Level finest;
  finest.A = WholeMatrix(lower);
  impl.Levels.push_back(std::move(finest));
  while (true)
  {
    Level& level = impl.Levels.back();
    const int size = static_cast<int>(level.A.rows());
    if (size <= impl.CoarsestUnknowns || static_cast<int>(impl.Levels.size()) == MostLevels)
    {
      break;
    }
    int aggregates = 0;
    const std::vector<int> aggregate = Aggregate(
      level.A, starts, impl.Levels.size() == 1 ? 0.0 : CoarseStrengthThreshold, aggregates);
    Eigen::MatrixXd coarseB;
    std::vector<int> coarseStarts;
    const RowMatrix tentative =
      TentativeProlongator(starts, aggregate, aggregates, B, coarseB, coarseStarts);
    if (tentative.cols() > size / 2)
    {
      break; // coarsening stalls: factor this level
    }
    const bool finest = impl.Levels.size() == 1;
    const double radius = !InvertDiagonal(level.A, level.InverseDiagonal) ? 0.0
      : finest ? JacobiSpectralRadius(level.A, level.InverseDiagonal)
               : 1.0;
    if (!(radius > 0.0) || !std::isfinite(radius))
    {
      impl.Levels.clear();
      return false; // not positive definite
    }
    if (finest)
    {
      const double omega = 4.0 / (3.0 * radius);
      const RowMatrix ap = Product(level.A, tentative);
      const RowMatrix jacobi = (omega * level.InverseDiagonal).asDiagonal() * ap;
      level.P = tentative - jacobi;
    }
    else
    {
      level.P = tentative;
    }
    level.R = level.P.transpose();
    const RowMatrix coarse = Product(level.R, Product(level.A, level.P));
    Level next;
    next.A = coarse;
    impl.Levels.push_back(std::move(next));
    B.swap(coarseB);
    starts.swap(coarseStarts);
  }
  const Matrix last = impl.Levels.back().A;
  const Matrix lastLower = last.triangularView<Eigen::Lower>();
  impl.Coarsest.AnalyzePattern(lastLower);
  impl.Ready = impl.Coarsest.Factorize(lastLower);
  if (!impl.Ready)
  {
    impl.Levels.clear();
  }
  return impl.Ready;
}

bool AggregationMultigrid::HasHierarchy() const
{
  return this->Impl->Ready;
}

void AggregationMultigrid::Reset()
{
  this->Impl->Ready = false;
  this->Impl->Levels.clear();
}

Eigen::VectorXd AggregationMultigrid::Apply(const Eigen::VectorXd& b) const
{
  return this->Impl->Cycle(0, b);
}

std::vector<int> AggregationMultigrid::LevelSizes() const
{
  std::vector<int> sizes;
  for (const Level& level : this->Impl->Levels)
  {
    sizes.push_back(static_cast<int>(level.A.rows()));
  }
  return sizes;
}

} // namespace springblend
