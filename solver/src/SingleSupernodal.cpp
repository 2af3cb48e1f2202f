// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the single-precision supernodal Cholesky factor (SingleSupernodal.h).
#include "SingleSupernodal.h"

#include <algorithm>

extern "C"
{
  // LAPACK and BLAS (Debian's liblapack.so.3 and libblas.so.3: OpenBLAS where installed).
  void spotrf_(const char* uplo, const int* n, float* a, const int* lda, int* info);
  void strsm_(const char* side, const char* uplo, const char* transa, const char* diag,
    const int* m, const int* n, const float* alpha, const float* a, const int* lda, float* b,
    const int* ldb);
  void ssyrk_(const char* uplo, const char* trans, const int* n, const int* k, const float* alpha,
    const float* a, const int* lda, const float* beta, float* c, const int* ldc);
}

namespace springblend
{

bool SingleSupernodalFactor::Analyze(const cholmod_factor& symbolic, const Matrix& lower)
{
  this->Positions.clear();
  this->Clear();
  if (!symbolic.is_super || symbolic.itype != CHOLMOD_INT ||
    static_cast<Eigen::Index>(symbolic.n) != lower.rows() || !lower.isCompressed())
  {
    return false;
  }
  const int n = static_cast<int>(symbolic.n);
  const int count = static_cast<int>(symbolic.nsuper);
  const int* perm = static_cast<const int*>(symbolic.Perm);
  const int* super = static_cast<const int*>(symbolic.super);
  const int* pi = static_cast<const int*>(symbolic.pi);
  const int* px = static_cast<const int*>(symbolic.px);
  const int* rows = static_cast<const int*>(symbolic.s);
  this->Perm.assign(perm, perm + n);
  this->Super.assign(super, super + count + 1);
  this->RowStart.assign(pi, pi + count + 1);
  this->ValueStart.assign(px, px + count + 1);
  this->Rows.assign(rows, rows + pi[count]);
  this->Owner.resize(static_cast<size_t>(n));
  this->LargestRows = 0;
  this->LargestUpdate = 0;
  for (int s = 0; s < count; ++s)
  {
    std::fill(this->Owner.begin() + super[s], this->Owner.begin() + super[s + 1], s);
    const int height = pi[s + 1] - pi[s];
    const long below = height - (super[s + 1] - super[s]);
    this->LargestRows = std::max(this->LargestRows, height);
    this->LargestUpdate = std::max(this->LargestUpdate, below * below);
  }
  std::vector<int> inverse(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    inverse[perm[i]] = i;
  }
  // Entry (r, c) of the matrix is entry (i, j) of P A P^T, i >= j: in column j's supernode, at
  // i's place among its rows.
  std::vector<int> positions(static_cast<size_t>(lower.nonZeros()));
  const int* outer = lower.outerIndexPtr();
  const int* inner = lower.innerIndexPtr();
  for (int c = 0; c < n; ++c)
  {
    for (int e = outer[c]; e < outer[c + 1]; ++e)
    {
      const int i = std::max(inverse[inner[e]], inverse[c]);
      const int j = std::min(inverse[inner[e]], inverse[c]);
      const int s = this->Owner[j];
      const int* first = rows + pi[s];
      const int* last = rows + pi[s + 1];
      const int* at = std::lower_bound(first, last, i);
      if (at == last || *at != i)
      {
        return false;
      }
      positions[e] = px[s] + static_cast<int>((j - super[s]) * (last - first) + (at - first));
    }
  }
  this->Positions = std::move(positions);
  return true;
}

SingleSupernodalFactor::Supernode SingleSupernodalFactor::Node(int s) const
{
  const int first = this->Super[s], columns = this->Super[s + 1] - first;
  const int rows = this->RowStart[s + 1] - this->RowStart[s];
  return { first, columns, rows - columns, this->ValueStart[s],
    this->Rows.data() + this->RowStart[s] + columns };
}

bool SingleSupernodalFactor::Factorize(const Matrix& lower)
{
  if (!this->IsAnalyzed() || lower.nonZeros() != static_cast<Eigen::Index>(this->Positions.size()))
  {
    return false;
  }
  this->Values.assign(static_cast<size_t>(this->ValueStart.back()), 0.0f);
  const double* entries = lower.valuePtr();
  for (size_t e = 0; e < this->Positions.size(); ++e)
  {
    this->Values[this->Positions[e]] += static_cast<float>(entries[e]);
  }
  std::vector<float> update(static_cast<size_t>(this->LargestUpdate));
  std::vector<int> relative(static_cast<size_t>(this->LargestRows));
  const float one = 1.0f, zero = 0.0f;
  const int count = static_cast<int>(this->Super.size()) - 1;
  for (int s = 0; s < count; ++s) // children before parents (CHOLMOD postorders the tree)
  {
    const Supernode node = this->Node(s);
    int columns = node.Columns, below = node.Below, height = columns + below, info = 0;
    float* block = this->Values.data() + node.Offset;
    spotrf_("L", &columns, block, &height, &info);
    if (info != 0)
    {
      this->Clear();
      return false;
    }
    if (below > 0)
    {
      strsm_("R", "L", "T", "N", &below, &columns, &one, block, &height, block + columns, &height);
      ssyrk_(
        "L", "N", &below, &columns, &one, block + columns, &height, &zero, update.data(), &below);
      this->Scatter(node, update.data(), relative);
    }
  }
  return true;
}

void SingleSupernodalFactor::Scatter(
  const Supernode& node, const float* update, std::vector<int>& relative)
{
  const int* rows = node.BelowRows;
  for (int c = 0; c < node.Below;)
  {
    // Update columns c .. next - 1 belong to supernode t, whose rows hold every row of this
    // supernode from c on (the rows of a column's structure below it are its parent's).
    const int t = this->Owner[rows[c]];
    int next = c;
    while (next < node.Below && rows[next] < this->Super[t + 1])
    {
      ++next;
    }
    const int* targetRows = this->Rows.data() + this->RowStart[t];
    const int* targetEnd = this->Rows.data() + this->RowStart[t + 1];
    const long height = targetEnd - targetRows;
    const int* at = targetRows;
    for (int i = c; i < node.Below; ++i)
    {
      at = std::lower_bound(at, targetEnd, rows[i]);
      relative[i] = static_cast<int>(at - targetRows);
    }
    float* target = this->Values.data() + this->ValueStart[t];
    for (int k = c; k < next; ++k)
    {
      float* column = target + (rows[k] - this->Super[t]) * height;
      const float* u = update + static_cast<long>(k) * node.Below;
      for (int i = k; i < node.Below; ++i)
      {
        column[relative[i]] -= u[i];
      }
    }
    c = next;
  }
}

void SingleSupernodalFactor::Clear()
{
  this->Values.clear();
  this->Values.shrink_to_fit();
}

Eigen::VectorXd SingleSupernodalFactor::Solve(const Eigen::VectorXd& b) const
{
  const int n = static_cast<int>(this->Perm.size());
  const int count = static_cast<int>(this->Super.size()) - 1;
  Eigen::VectorXf y(n);
  for (int i = 0; i < n; ++i)
  {
    y[i] = static_cast<float>(b[this->Perm[i]]);
  }
  Eigen::VectorXf work(this->LargestRows);
  using Block = Eigen::Map<const Eigen::MatrixXf>;
  for (int s = 0; s < count; ++s) // L z = y
  {
    const Supernode node = this->Node(s);
    const Block block(this->Values.data() + node.Offset, node.Columns + node.Below, node.Columns);
    auto ys = y.segment(node.First, node.Columns);
    block.topRows(node.Columns).triangularView<Eigen::Lower>().solveInPlace(ys);
    if (node.Below > 0)
    {
      work.head(node.Below).noalias() = block.bottomRows(node.Below) * ys;
      for (int r = 0; r < node.Below; ++r)
      {
        y[node.BelowRows[r]] -= work[r];
      }
    }
  }
  for (int s = count; s-- > 0;) // L^T w = z
  {
    const Supernode node = this->Node(s);
    const Block block(this->Values.data() + node.Offset, node.Columns + node.Below, node.Columns);
    auto ys = y.segment(node.First, node.Columns);
    if (node.Below > 0)
    {
      for (int r = 0; r < node.Below; ++r)
      {
        work[r] = y[node.BelowRows[r]];
      }
      ys.noalias() -= block.bottomRows(node.Below).transpose() * work.head(node.Below);
    }
    block.topRows(node.Columns).triangularView<Eigen::Lower>().transpose().solveInPlace(ys);
  }
  Eigen::VectorXd result(n);
  for (int i = 0; i < n; ++i)
  {
    result[this->Perm[i]] = y[i];
  }
  return result;
}

} // namespace springblend
