// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the sparse Cholesky backends (CHOLMOD supernodal, or Eigen's own).
#include "SparseCholesky.h"

#ifdef SPRINGBLEND_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

#include <dlfcn.h>

#include <algorithm>
#include <vector>

namespace springblend
{

namespace
{

/// One BLAS thread for the triangular solves, where the process's BLAS is OpenBLAS (found at
/// run time: Debian's libblas.so.3 is whichever implementation the system chose). A solve with
/// the kept factor is a chain of small triangular and matrix-vector products bound by memory
/// bandwidth: a second thread does not make it faster, and OpenBLAS's idle threads wait by
/// spinning in sched_yield between the calls, so on a busy machine (a parallel test run, a
/// build beside ParaView) two threads made the solves 2 to 4 times slower (cactus sweep: 145 ms
/// of triangular solves per step with one thread, 597 ms with two). The factorizations keep
/// the process's setting: their dense supernode updates do gain from threads.
class SingleBlasThread
{
public:
  SingleBlasThread()
  {
    if (Set() && Get())
    {
      this->Previous = Get()();
      if (this->Previous != 1)
      {
        Set()(1);
      }
    }
  }
  ~SingleBlasThread()
  {
    if (this->Previous > 1)
    {
      Set()(this->Previous);
    }
  }
  SingleBlasThread(const SingleBlasThread&) = delete;
  SingleBlasThread& operator=(const SingleBlasThread&) = delete;

private:
  using SetFunction = void (*)(int);
  using GetFunction = int (*)();
  static SetFunction Set()
  {
    static const auto set =
      reinterpret_cast<SetFunction>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    return set;
  }
  static GetFunction Get()
  {
    static const auto get =
      reinterpret_cast<GetFunction>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    return get;
  }
  int Previous = 0;
};

} // namespace

#ifdef SPRINGBLEND_HAVE_CHOLMOD
/// CHOLMOD's supernodal LL^T with its factor readable (Eigen keeps it protected).
class SupernodalFactorization
  : public Eigen::CholmodSupernodalLLT<SparseCholesky::Matrix, Eigen::Lower>
{
public:
  const cholmod_factor* Factor() const { return this->m_cholmodFactor; }
};

/// A single-precision copy of a supernodal factor L (P A P^T = L L^T) and the two triangular
/// solves with it. A solve with the factor reads every entry of L twice and does two flops per
/// entry read: its time is memory traffic, which single precision halves. For the uses that
/// only need an approximate inverse (the preconditioner of conjugate gradients, L-BFGS's
/// initial Hessian), whose result is checked against the exact gradient anyway.
class SingleFactor
{
public:
  void Copy(const cholmod_factor& L)
  {
    const int n = static_cast<int>(L.n);
    const int count = static_cast<int>(L.nsuper);
    const int* perm = static_cast<const int*>(L.Perm);
    const int* super = static_cast<const int*>(L.super);
    const int* pi = static_cast<const int*>(L.pi);
    const int* px = static_cast<const int*>(L.px);
    const int* rows = static_cast<const int*>(L.s);
    const double* x = static_cast<const double*>(L.x);
    this->Perm.assign(perm, perm + n);
    this->Super.assign(super, super + count + 1);
    this->RowStart.assign(pi, pi + count + 1);
    this->ValueStart.assign(px, px + count + 1);
    this->Rows.assign(rows, rows + pi[count]);
    this->Values.resize(static_cast<size_t>(px[count]));
    std::copy(x, x + px[count], this->Values.begin());
    this->Largest = 0;
    for (int s = 0; s < count; ++s)
    {
      this->Largest = std::max(this->Largest, pi[s + 1] - pi[s]);
    }
  }
  void Clear()
  {
    this->Values.clear();
    this->Values.shrink_to_fit();
  }
  bool Empty() const { return this->Values.empty(); }

  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const
  {
    const int n = static_cast<int>(this->Perm.size());
    const int count = static_cast<int>(this->Super.size()) - 1;
    Eigen::VectorXf y(n);
    for (int i = 0; i < n; ++i)
    {
      y[i] = static_cast<float>(b[this->Perm[i]]);
    }
    Eigen::VectorXf work(this->Largest);
    for (int s = 0; s < count; ++s) // L z = y
    {
      const Supernode node = this->Node(s);
      auto ys = y.segment(node.First, node.Columns);
      node.Block.topRows(node.Columns).triangularView<Eigen::Lower>().solveInPlace(ys);
      if (node.Below > 0)
      {
        work.head(node.Below).noalias() = node.Block.bottomRows(node.Below) * ys;
        for (int r = 0; r < node.Below; ++r)
        {
          y[node.BelowRows[r]] -= work[r];
        }
      }
    }
    for (int s = count; s-- > 0;) // L^T w = z
    {
      const Supernode node = this->Node(s);
      auto ys = y.segment(node.First, node.Columns);
      if (node.Below > 0)
      {
        for (int r = 0; r < node.Below; ++r)
        {
          work[r] = y[node.BelowRows[r]];
        }
        ys.noalias() -= node.Block.bottomRows(node.Below).transpose() * work.head(node.Below);
      }
      node.Block.topRows(node.Columns).triangularView<Eigen::Lower>().transpose().solveInPlace(ys);
    }
    Eigen::VectorXd result(n);
    for (int i = 0; i < n; ++i)
    {
      result[this->Perm[i]] = y[i];
    }
    return result;
  }

private:
  /// Supernode s: columns First.. First + Columns - 1, a dense column-major block of their
  /// rows (the diagonal block on top, Below more rows under it, at BelowRows).
  struct Supernode
  {
    int First, Columns, Below;
    Eigen::Map<const Eigen::MatrixXf> Block;
    const int* BelowRows;
  };
  Supernode Node(int s) const
  {
    const int first = this->Super[s], columns = this->Super[s + 1] - first;
    const int rows = this->RowStart[s + 1] - this->RowStart[s];
    return { first, columns, rows - columns,
      Eigen::Map<const Eigen::MatrixXf>(this->Values.data() + this->ValueStart[s], rows, columns),
      this->Rows.data() + this->RowStart[s] + columns };
  }

  std::vector<int> Perm, Super, RowStart, ValueStart, Rows;
  std::vector<float> Values;
  int Largest = 0;
};
#endif

struct SparseCholesky::Internals
{
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  SupernodalFactorization Factorization;
  mutable SingleFactor Single; ///< its single-precision copy, made when first needed
#else
  Eigen::SimplicialLLT<Matrix, Eigen::Lower> Factorization;
#endif
  bool HasFactor = false;
};

SparseCholesky::SparseCholesky()
  : Impl(new Internals)
{
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  this->Impl->Factorization.cholmod().print = 0; // failures are expected (indefinite Hessians)
#endif
}

SparseCholesky::~SparseCholesky() = default;

void SparseCholesky::AnalyzePattern(const Matrix& lower)
{
  this->Impl->Factorization.analyzePattern(lower);
  this->Impl->HasFactor = false;
}

bool SparseCholesky::Factorize(const Matrix& lower)
{
  this->Impl->Factorization.factorize(lower);
  this->Impl->HasFactor = this->Impl->Factorization.info() == Eigen::Success;
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  this->Impl->Single.Clear(); // made by the first approximate solve with this factor
#endif
  return this->Impl->HasFactor;
}

bool SparseCholesky::HasFactor() const
{
  return this->Impl->HasFactor;
}

void SparseCholesky::Reset()
{
  this->Impl->HasFactor = false;
}

Eigen::VectorXd SparseCholesky::Solve(const Eigen::VectorXd& b) const
{
  const SingleBlasThread oneThread;
  return this->Impl->Factorization.solve(b);
}

Eigen::VectorXd SparseCholesky::SolveApproximately(const Eigen::VectorXd& b) const
{
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  SingleFactor& single = this->Impl->Single;
  if (single.Empty() && this->Impl->HasFactor)
  {
    const cholmod_factor* L = this->Impl->Factorization.Factor();
    if (L->is_super && L->is_ll && L->xtype == CHOLMOD_REAL && L->itype == CHOLMOD_INT)
    {
      single.Copy(*L);
    }
  }
  if (!single.Empty())
  {
    return single.Solve(b);
  }
#endif
  return this->Solve(b);
}

Eigen::MatrixXd SparseCholesky::Solve(const Eigen::MatrixXd& b) const
{
  const SingleBlasThread oneThread;
  return this->Impl->Factorization.solve(b);
}

const char* SparseCholesky::BackendName()
{
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  return "CHOLMOD supernodal";
#else
  return "Eigen SimplicialLLT";
#endif
}

} // namespace springblend
