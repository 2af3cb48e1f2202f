// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the sparse Cholesky backends (CHOLMOD supernodal, or Eigen's own).
#include "SparseCholesky.h"

#ifdef SPRINGBLEND_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

#include <dlfcn.h>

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

struct SparseCholesky::Internals
{
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> Factorization;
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
