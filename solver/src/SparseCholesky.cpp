// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the sparse Cholesky backends (CHOLMOD supernodal, or Eigen's own).
#include "SparseCholesky.h"

#ifdef SPRINGBLEND_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

namespace springblend
{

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
