// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: OpenBLAS's thread count held at one for a scope (SparseCholesky.cpp,
// SingleSupernodal.cpp).
#pragma once

#include <dlfcn.h>

namespace springblend
{

/// One BLAS thread for the triangular solves, where the process's BLAS is OpenBLAS (found at
/// run time: Debian's libblas.so.3 is whichever implementation the system chose). A solve with
/// the kept factor is a chain of small triangular and matrix-vector products bound by memory
/// bandwidth: a second thread does not make it faster, and OpenBLAS's idle threads wait by
/// spinning in sched_yield between the calls, so on a busy machine (a parallel test run, a
/// build beside ParaView) two threads made the solves several times slower (bench/README.md).
/// The single-precision factorization holds one BLAS thread too (its threads are OpenMP's:
/// SingleSupernodal.h); CHOLMOD's double factorizations keep the process's setting (their
/// supernode updates gain from OpenBLAS's threads at 10^4 unknowns and more).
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

} // namespace springblend
