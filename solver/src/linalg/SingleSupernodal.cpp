// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the single-precision supernodal Cholesky factor (SingleSupernodal.h).
#include "linalg/SingleSupernodal.h"

#include "linalg/BlasThreads.h"

#include <algorithm>
#include <numeric>

#include <omp.h>

extern "C"
{
  // LAPACK and BLAS (Debian's liblapack.so.3 and libblas.so.3: OpenBLAS where installed).
  void spotrf_(const char* uplo, const int* n, float* a, const int* lda, int* info);
  void strsm_(const char* side, const char* uplo, const char* transa, const char* diag,
    const int* m, const int* n, const float* alpha, const float* a, const int* lda, float* b,
    const int* ldb);
  void ssyrk_(const char* uplo, const char* trans, const int* n, const int* k, const float* alpha,
    const float* a, const int* lda, const float* beta, float* c, const int* ldc);
  void sgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
    const float* alpha, const float* a, const int* lda, const float* b, const int* ldb,
    const float* beta, float* c, const int* ldc);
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
  this->SplitTree();
  return true;
}

namespace
{
/// A factor with fewer entries than this is factored and solved on one thread (starting a
/// second costs more than it gains on a small factor such as the finger's; bench/README.md).
constexpr long ParallelEntries = 1L << 20;
/// The split goes down the tree until the parts differ by at most this fraction (at most
/// SplitDescentsPerThread supernodes down per thread) ...
constexpr double SplitImbalance = 0.05;
constexpr int SplitDescentsPerThread = 128;
/// ... and is used where the top and the largest part hold at most this fraction of the
/// entries.
constexpr double LargestSplitCost = 0.85;
}

void SingleSupernodalFactor::SplitTree()
{
  this->Parts.clear();
  this->Top.clear();
  const int count = static_cast<int>(this->Super.size()) - 1;
  // One part per OpenMP thread (the machine's cores, or OMP_NUM_THREADS).
  const int threads = omp_get_max_threads();
  if (this->ValueStart.back() < ParallelEntries || threads < 2)
  {
    return;
  }
  std::vector<int> parent(count, -1), firstDescendant(count);
  std::vector<long> work(count);
  std::vector<std::vector<int>> children(count);
  std::iota(firstDescendant.begin(), firstDescendant.end(), 0);
  for (int s = 0; s < count; ++s)
  {
    work[s] += this->ValueStart[s + 1] - this->ValueStart[s];
    const Supernode node = this->Node(s);
    if (node.Below > 0)
    {
      parent[s] = this->Owner[node.BelowRows[0]];
      if (parent[s] <= s)
      {
        return; // not postordered
      }
      work[parent[s]] += work[s];
      firstDescendant[parent[s]] = std::min(firstDescendant[parent[s]], firstDescendant[s]);
      children[parent[s]].push_back(s);
    }
  }
  std::vector<int> subtrees, top, descended;
  for (int s = 0; s < count; ++s)
  {
    if (parent[s] < 0)
    {
      subtrees.push_back(s);
    }
  }
  long all = 0;
  for (int r : subtrees)
  {
    all += work[r];
  }
  // Down the tree from the roots: the largest subtree's root goes to the top and its children
  // to the list, for as long as the list cannot be dealt into even parts, one per thread; of
  // the splits met, the one whose top plus largest part holds the fewest entries (the time on
  // the threads) is taken.
  long topWork = 0, bestCost = all;
  std::vector<std::vector<int>> bins;
  for (int descent = 0; descent < SplitDescentsPerThread * threads && !subtrees.empty(); ++descent)
  {
    // Largest first, each to the lightest part.
    std::sort(subtrees.begin(), subtrees.end(), [&](int a, int b) { return work[a] > work[b]; });
    std::vector<long> load(static_cast<size_t>(threads), 0);
    std::vector<std::vector<int>> dealt(static_cast<size_t>(threads));
    for (int r : subtrees)
    {
      const size_t b = std::min_element(load.begin(), load.end()) - load.begin();
      dealt[b].push_back(r);
      load[b] += work[r];
    }
    const long largest = *std::max_element(load.begin(), load.end());
    if (!dealt[1].empty() && topWork + largest < bestCost)
    {
      bestCost = topWork + largest;
      bins = dealt;
      top = descended;
    }
    if (largest - *std::min_element(load.begin(), load.end()) <= SplitImbalance * largest)
    {
      break;
    }
    const int r = subtrees.front();
    topWork += this->ValueStart[r + 1] - this->ValueStart[r];
    descended.push_back(r);
    subtrees.erase(subtrees.begin());
    subtrees.insert(subtrees.end(), children[r].begin(), children[r].end());
  }
  if (bestCost > LargestSplitCost * all)
  {
    return; // no split worth a thread (nor one with two parts: bestCost is then all)
  }
  for (std::vector<int>& bin : bins)
  {
    if (bin.empty())
    {
      continue; // fewer subtrees than threads
    }
    std::sort(bin.begin(), bin.end());
    std::vector<std::pair<int, int>>& part = this->Parts.emplace_back();
    for (int r : bin)
    {
      for (int d = firstDescendant[r]; d < r; ++d)
      {
        if (parent[d] < firstDescendant[r] || parent[d] > r)
        {
          this->Parts.clear();
          return; // a subtree that is not a range of supernodes: not postordered
        }
      }
      part.push_back({ firstDescendant[r], r });
    }
  }
  std::sort(top.begin(), top.end());
  this->Top = std::move(top);
  this->TopOffset.assign(static_cast<size_t>(count), -1);
  this->TopEntries = 0;
  for (int t : this->Top)
  {
    this->TopOffset[t] = this->TopEntries;
    this->TopEntries += this->ValueStart[t + 1] - this->ValueStart[t];
  }
}

void SingleSupernodalFactor::Forward(int first, int last, float* y, float* work) const
{
  using Block = Eigen::Map<const Eigen::MatrixXf>;
  for (int s = first; s <= last; ++s)
  {
    const Supernode node = this->Node(s);
    const Block block(this->Values.data() + node.Offset, node.Columns + node.Below, node.Columns);
    Eigen::Map<Eigen::VectorXf> ys(y + node.First, node.Columns);
    block.topRows(node.Columns).triangularView<Eigen::Lower>().solveInPlace(ys);
    if (node.Below > 0)
    {
      Eigen::Map<Eigen::VectorXf> w(work, node.Below);
      w.noalias() = block.bottomRows(node.Below) * ys;
      for (int r = 0; r < node.Below; ++r)
      {
        y[node.BelowRows[r]] -= work[r];
      }
    }
  }
}

void SingleSupernodalFactor::Backward(int first, int last, float* y, float* work) const
{
  using Block = Eigen::Map<const Eigen::MatrixXf>;
  for (int s = last; s >= first; --s)
  {
    const Supernode node = this->Node(s);
    const Block block(this->Values.data() + node.Offset, node.Columns + node.Below, node.Columns);
    Eigen::Map<Eigen::VectorXf> ys(y + node.First, node.Columns);
    if (node.Below > 0)
    {
      for (int r = 0; r < node.Below; ++r)
      {
        work[r] = y[node.BelowRows[r]];
      }
      ys.noalias() -= block.bottomRows(node.Below).transpose() *
        Eigen::Map<const Eigen::VectorXf>(work, node.Below);
    }
    block.topRows(node.Columns).triangularView<Eigen::Lower>().transpose().solveInPlace(ys);
  }
}

SingleSupernodalFactor::Supernode SingleSupernodalFactor::Node(int s) const
{
  const int first = this->Super[s], columns = this->Super[s + 1] - first;
  const int rows = this->RowStart[s + 1] - this->RowStart[s];
  return { first, columns, rows - columns, this->ValueStart[s],
    this->Rows.data() + this->RowStart[s] + columns };
}

bool SingleSupernodalFactor::Factorize(const Matrix& lower, double shift)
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
  if (shift != 0.0)
  {
    const int* inner = lower.innerIndexPtr();
    const int* outer = lower.outerIndexPtr();
    for (int c = 0; c < lower.cols(); ++c)
    {
      if (outer[c] < outer[c + 1] && inner[outer[c]] == c) // the diagonal leads its column
      {
        this->Values[this->Positions[outer[c]]] += static_cast<float>(shift * entries[outer[c]]);
      }
    }
  }
  // Every BLAS call on its caller's thread (SingleBlasThread): the threads are OpenMP's, one
  // part of the tree each where it is split, the tiles of each large supernode otherwise.
  const SingleBlasThread oneThread;
  const int threads = omp_get_max_threads();
  if (this->Parts.empty())
  {
    std::vector<float> update(static_cast<size_t>(this->LargestUpdate));
    std::vector<int> relative(static_cast<size_t>(this->LargestRows));
    for (int s = 0; s < static_cast<int>(this->Super.size()) - 1; ++s)
    {
      if (!this->FactorNode(s, update.data(), relative, nullptr, threads)) // children first
      {
        this->Clear();
        return false;
      }
    }
    return true;
  }
  // The parts on OpenMP's threads; each part but the first updates a copy of the top's
  // supernodes of its own, added after. Then the top.
  const int parts = static_cast<int>(this->Parts.size());
  std::vector<char> factored(static_cast<size_t>(parts), 1);
  {
    std::vector<std::vector<float>> tops(static_cast<size_t>(parts - 1),
      std::vector<float>(static_cast<size_t>(this->TopEntries), 0.0f));
#pragma omp parallel for num_threads(parts) schedule(static, 1)
    for (int p = 0; p < parts; ++p)
    {
      factored[p] = this->FactorPart(p, p == 0 ? nullptr : tops[p - 1].data());
    }
    for (const std::vector<float>& top : tops)
    {
      for (int s : this->Top)
      {
        const long size = this->ValueStart[s + 1] - this->ValueStart[s];
        float* values = this->Values.data() + this->ValueStart[s];
        const float* added = top.data() + this->TopOffset[s];
        for (long e = 0; e < size; ++e)
        {
          values[e] += added[e];
        }
      }
    }
  }
  if (std::find(factored.begin(), factored.end(), 0) != factored.end())
  {
    this->Clear();
    return false;
  }
  std::vector<float> update(static_cast<size_t>(this->LargestUpdate));
  std::vector<int> relative(static_cast<size_t>(this->LargestRows));
  for (int s : this->Top)
  {
    if (!this->FactorNode(s, update.data(), relative, nullptr, threads))
    {
      this->Clear();
      return false;
    }
  }
  return true;
}

bool SingleSupernodalFactor::FactorPart(int part, float* top)
{
  long largest = 0;
  for (const auto& [first, last] : this->Parts[part])
  {
    for (int s = first; s <= last; ++s)
    {
      const long below = this->Node(s).Below;
      largest = std::max(largest, below * below);
    }
  }
  std::vector<float> update(static_cast<size_t>(largest));
  std::vector<int> relative(static_cast<size_t>(this->LargestRows));
  for (const auto& [first, last] : this->Parts[part])
  {
    for (int s = first; s <= last; ++s)
    {
      if (!this->FactorNode(s, update.data(), relative, top, 1))
      {
        return false;
      }
    }
  }
  return true;
}

namespace
{
/// A supernode whose dense work (its diagonal block's factorization, the rows below, its
/// update) takes at least this many flops is done in tiles on OpenMP's threads; a smaller one
/// by one call each of spotrf, strsm and ssyrk on the caller's thread.
constexpr double TiledNodeFlops = 1e6;
/// The tiles' width in columns (and the row chunks' granularity).
constexpr int TileColumns = 128;

const float One = 1.0f, MinusOne = -1.0f, Zero = 0.0f;

/// c += sign a a^T over the tile's columns (c := sign a a^T where `overwrite`): the tile's
/// `columns` x `columns` diagonal block (lower) by ssyrk, its `rows` - `columns` rows below by
/// sgemm; a holds the tile's `rows` rows, `inner` columns.
void UpdateTile(int rows, int columns, int inner, const float* a, int lda, float* c, int ldc,
  bool overwrite, float sign)
{
  const float beta = overwrite ? Zero : One;
  ssyrk_("L", "N", &columns, &inner, &sign, a, &lda, &beta, c, &ldc);
  const int under = rows - columns;
  if (under > 0)
  {
    sgemm_("N", "T", &under, &columns, &inner, &sign, a + columns, &lda, a, &lda, &beta,
      c + columns, &ldc);
  }
}

/// The first `columns` columns of the `height` x `columns` lower block (column major, leading
/// dimension `height`) factored in place, right-looking over panels of TileColumns: each
/// panel's diagonal block by spotrf, every row under it in chunks by strsm, then the columns to
/// its right tile by tile, the chunks and the tiles on `threads` OpenMP threads. False where a
/// pivot is not positive.
bool FactorInTiles(int columns, int height, float* block, int threads)
{
  for (int k = 0; k < columns; k += TileColumns)
  {
    int width = std::min(TileColumns, columns - k), info = 0;
    float* panel = block + static_cast<long>(k) * height + k;
    spotrf_("L", &width, panel, &height, &info);
    if (info != 0)
    {
      return false;
    }
    const int rows = height - k - width;
    const int chunks = (rows + TileColumns - 1) / TileColumns;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int c = 0; c < chunks; ++c)
    {
      int chunk = std::min(TileColumns, rows - c * TileColumns);
      strsm_("R", "L", "T", "N", &chunk, &width, &One, panel, &height,
        panel + width + c * TileColumns, &height);
    }
    const int right = columns - k - width;
    const int tiles = (right + TileColumns - 1) / TileColumns;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int t = 0; t < tiles; ++t)
    {
      const int j = k + width + t * TileColumns; // the tile's first column (and row)
      UpdateTile(height - j, std::min(TileColumns, columns - j), width,
        block + static_cast<long>(k) * height + j, height,
        block + static_cast<long>(j) * height + j, height, false, MinusOne);
    }
  }
  return true;
}

/// update = L L^T (lower, `below` x `below`, leading dimension `below`) of the `below` x
/// `columns` block L (leading dimension `height`), tile column by tile column on `threads`
/// OpenMP threads.
void UpdateInTiles(int below, int columns, const float* l, int height, float* update, int threads)
{
  const int tiles = (below + TileColumns - 1) / TileColumns;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (int t = 0; t < tiles; ++t)
  {
    const int j = t * TileColumns;
    UpdateTile(below - j, std::min(TileColumns, below - j), columns, l + j, height,
      update + static_cast<long>(j) * below + j, below, true, One);
  }
}
}

bool SingleSupernodalFactor::FactorNode(
  int s, float* update, std::vector<int>& relative, float* top, int threads)
{
  const Supernode node = this->Node(s);
  int columns = node.Columns, below = node.Below, height = columns + below, info = 0;
  float* block = this->Values.data() + node.Offset;
  const double c = columns, b = below;
  const double flops = c * c * c / 3.0 + b * c * c + b * b * c;
  if (threads > 1 && flops >= TiledNodeFlops)
  {
    if (!FactorInTiles(columns, height, block, threads))
    {
      return false;
    }
    if (below > 0)
    {
      UpdateInTiles(below, columns, block + columns, height, update, threads);
      this->Scatter(node, update, relative, top);
    }
    return true;
  }
  spotrf_("L", &columns, block, &height, &info);
  if (info != 0)
  {
    return false;
  }
  if (below > 0)
  {
    strsm_("R", "L", "T", "N", &below, &columns, &One, block, &height, block + columns, &height);
    ssyrk_("L", "N", &below, &columns, &One, block + columns, &height, &Zero, update, &below);
    this->Scatter(node, update, relative, top);
  }
  return true;
}

void SingleSupernodalFactor::Scatter(
  const Supernode& node, const float* update, std::vector<int>& relative, float* top)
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
    // Both row lists are sorted and most rows follow each other in the target too: a walk.
    const int* at = targetRows;
    for (int i = c; i < node.Below; ++i)
    {
      while (*at < rows[i])
      {
        ++at;
      }
      relative[i] = static_cast<int>(at - targetRows);
    }
    // From the first row on whose target rows follow each other without a gap to the last,
    // the update's column is subtracted as one contiguous run (vectorized).
    int contiguous = node.Below - 1;
    while (contiguous > c && relative[contiguous - 1] == relative[contiguous] - 1)
    {
      --contiguous;
    }
    float* target = top && this->TopOffset[t] >= 0 ? top + this->TopOffset[t]
                                                   : this->Values.data() + this->ValueStart[t];
    for (int k = c; k < next; ++k)
    {
      float* column = target + (rows[k] - this->Super[t]) * height;
      const float* u = update + static_cast<long>(k) * node.Below;
      const int split = std::max(k, contiguous);
      for (int i = k; i < split; ++i)
      {
        column[relative[i]] -= u[i];
      }
      float* run = column + relative[split];
      for (int i = split; i < node.Below; ++i)
      {
        run[i - split] -= u[i];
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
  std::vector<float> work(static_cast<size_t>(this->LargestRows));
  if (this->Parts.empty())
  {
    this->Forward(0, count - 1, y.data(), work.data());
    this->Backward(0, count - 1, y.data(), work.data());
  }
  else
  {
    // The parts' subtrees on OpenMP's threads. Forward, each writes its own columns and those
    // of the top (its subtrees' ancestors): each part but the first on its own copy, the top's
    // changes added after.
    const int parts = static_cast<int>(this->Parts.size());
    std::vector<std::vector<float>> works(
      static_cast<size_t>(parts - 1), std::vector<float>(work.size()));
    std::vector<Eigen::VectorXf> copies(static_cast<size_t>(parts - 1), y);
    const Eigen::VectorXf start = y;
    auto solvePart = [this](int p, float* x, float* w, bool forward)
    {
      for (const auto& [first, last] : this->Parts[p])
      {
        if (forward)
        {
          this->Forward(first, last, x, w);
        }
        else
        {
          this->Backward(first, last, x, w);
        }
      }
    };
#pragma omp parallel for num_threads(parts) schedule(static, 1)
    for (int p = 0; p < parts; ++p)
    {
      solvePart(p, p == 0 ? y.data() : copies[p - 1].data(),
        p == 0 ? work.data() : works[p - 1].data(), true);
    }
    for (int p = 1; p < parts; ++p)
    {
      const Eigen::VectorXf& copy = copies[p - 1];
      for (const auto& [first, last] : this->Parts[p])
      {
        const int from = this->Super[first], to = this->Super[last + 1];
        y.segment(from, to - from) = copy.segment(from, to - from);
      }
      for (int s : this->Top)
      {
        const int from = this->Super[s], to = this->Super[s + 1];
        y.segment(from, to - from) +=
          copy.segment(from, to - from) - start.segment(from, to - from);
      }
    }
    for (int s : this->Top)
    {
      this->Forward(s, s, y.data(), work.data());
    }
    // Backward: the top first, then each part reads the top and writes only its own columns.
    for (auto s = this->Top.rbegin(); s != this->Top.rend(); ++s)
    {
      this->Backward(*s, *s, y.data(), work.data());
    }
#pragma omp parallel for num_threads(parts) schedule(static, 1)
    for (int p = 0; p < parts; ++p)
    {
      solvePart(p, y.data(), p == 0 ? work.data() : works[p - 1].data(), false);
    }
  }
  Eigen::VectorXd result(n);
  for (int i = 0; i < n; ++i)
  {
    result[this->Perm[i]] = y[i];
  }
  return result;
}

} // namespace springblend
