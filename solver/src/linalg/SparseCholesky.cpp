// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the sparse Cholesky backends (CHOLMOD supernodal, or Eigen's own).
#include "linalg/SparseCholesky.h"

#ifdef SPRINGBLEND_HAVE_CHOLMOD
#include "linalg/SingleSupernodal.h"

#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

#include "linalg/BlasThreads.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace springblend
{

#ifdef SPRINGBLEND_HAVE_CHOLMOD
namespace
{
/// The shifted single-precision factorizations tried (each shift 10x the one before) before
/// the double factorization: the finger's sweep needs the first (its diagonal times float's
/// epsilon); larger shifts cost iterations, while the double factor they spare costs several
/// single ones (bench/README.md, fourteenth round).
constexpr int SingleShiftAttempts = 2;
}
#endif

#ifdef SPRINGBLEND_HAVE_CHOLMOD
/// CHOLMOD's supernodal LL^T with its factor readable (Eigen keeps it protected).
class SupernodalFactorization
  : public Eigen::CholmodSupernodalLLT<SparseCholesky::Matrix, Eigen::Lower>
{
public:
  const cholmod_factor* Factor() const { return this->m_cholmodFactor; }

  /// The symbolic analysis with a fill-reducing ordering that keeps the matrix's blocks of
  /// `blockSize` unknowns together (a point's three coordinates): CHOLMOD's orderings (AMD,
  /// and METIS where AMD fills much) on the block graph, blockSize^2 times smaller than the
  /// matrix's (faster on the ICT face's shell, with the same fill; bench/README.md).
  void AnalyzeByBlocks(const SparseCholesky::Matrix& lower, int blockSize)
  {
    const int n = static_cast<int>(lower.rows());
    const int blocks = n / blockSize;
    std::vector<Eigen::Triplet<double, int>> entries;
    entries.reserve(static_cast<size_t>(lower.nonZeros() / blockSize));
    for (int j = 0; j < n; j += blockSize)
    {
      for (SparseCholesky::Matrix::InnerIterator it(lower, j); it; ++it)
      {
        entries.emplace_back(it.row() / blockSize, j / blockSize, 1.0);
      }
    }
    SparseCholesky::Matrix graph(blocks, blocks);
    graph.setFromTriplets(entries.begin(), entries.end());
    const SparseCholesky::Matrix& constGraph = graph;
    cholmod_sparse blockGraph = Eigen::viewAsCholmod(constGraph.selfadjointView<Eigen::Lower>());
    cholmod_common& common = this->cholmod();
    const int methods = common.nmethods, supernodal = common.supernodal;
    common.nmethods = 3; // AMD and METIS, the one with less fill (0 tries METIS only sometimes)
    common.supernodal = CHOLMOD_SIMPLICIAL; // only its ordering is used
    cholmod_factor* ordered = cholmod_analyze(&blockGraph, &common);
    common.nmethods = methods;
    common.supernodal = supernodal;
    if (!ordered)
    {
      this->analyzePattern(lower);
      return;
    }
    std::vector<int> perm(static_cast<size_t>(n));
    const int* blockPerm = static_cast<const int*>(ordered->Perm);
    for (int k = 0; k < blocks; ++k)
    {
      for (int c = 0; c < blockSize; ++c)
      {
        perm[blockSize * k + c] = blockSize * blockPerm[k] + c;
      }
    }
    cholmod_free_factor(&ordered, &common);
    if (this->m_cholmodFactor)
    {
      cholmod_free_factor(&this->m_cholmodFactor, &common);
    }
    const int ordering = common.method[0].ordering;
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_GIVEN;
    cholmod_sparse A = Eigen::viewAsCholmod(lower.selfadjointView<Eigen::Lower>());
    this->m_cholmodFactor = cholmod_analyze_p(&A, perm.data(), nullptr, 0, &common);
    common.nmethods = methods;
    common.method[0].ordering = ordering;
    this->m_isInitialized = true;
    this->m_info = this->m_cholmodFactor ? Eigen::Success : Eigen::NumericalIssue;
    this->m_analysisIsOk = this->m_cholmodFactor != nullptr;
    this->m_factorizationIsOk = false;
  }
};

#endif

struct SparseCholesky::Internals
{
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  SupernodalFactorization Factorization;
  SingleSupernodalFactor Single; ///< Precision::Single: the factor, on CHOLMOD's analysis
  bool UsesSingle = false;       ///< whether the kept factor is Single's
#else
  Eigen::SimplicialLLT<Matrix, Eigen::Lower> Factorization;
#endif
  Precision Kind = Precision::Double;
  bool HasFactor = false;
};

SparseCholesky::SparseCholesky(Precision precision)
  : Impl(new Internals)
{
  this->Impl->Kind = precision;
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  this->Impl->Factorization.cholmod().print = 0; // failures are expected (indefinite Hessians)
#endif
}

SparseCholesky::~SparseCholesky() = default;

double SparseCholesky::FactorEntries() const
{
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  const cholmod_factor* symbolic = this->Impl->Factorization.Factor();
  return symbolic ? static_cast<double>(symbolic->is_super ? symbolic->xsize : symbolic->nzmax)
                  : 0.0;
#else
  return 0.0;
#endif
}

void SparseCholesky::AnalyzePattern(const Matrix& lower, int blockSize)
{
  this->Impl->HasFactor = false;
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  this->Impl->UsesSingle = false;
  if (blockSize > 1 && lower.rows() >= blockSize && lower.rows() % blockSize == 0)
  {
    this->Impl->Factorization.AnalyzeByBlocks(lower, blockSize);
  }
  else
  {
    this->Impl->Factorization.analyzePattern(lower);
  }
  const cholmod_factor* symbolic = this->Impl->Factorization.Factor();
  if (this->Impl->Kind == Precision::Single && symbolic)
  {
    this->Impl->Single.Analyze(*symbolic, lower);
  }
#else
  (void)blockSize;
  this->Impl->Factorization.analyzePattern(lower);
#endif
}

bool SparseCholesky::Factorize(const Matrix& lower)
{
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  Internals& impl = *this->Impl;
  if (impl.Kind == Precision::Single && impl.Single.IsAnalyzed())
  {
    // A pivot of a near-null direction (the rigid motions of a shape nothing holds, kept
    // positive by the solver's 1e-9 regularization) is round-off in single precision and may
    // come out negative: then the factor of A + shift diag(A), shift from float's epsilon,
    // growing tenfold while it fails. Where a pivot still fails, the double factorization
    // decides (a matrix that passes is too ill-conditioned for single-precision solves, which
    // it then does not get).
    // (Each factorization starts unshifted: a shift kept from one to the next stalled a
    // finger blend at Tolerance 1e-11.)
    double shift = 0.0;
    for (int attempt = 0; attempt <= SingleShiftAttempts; ++attempt)
    {
      impl.UsesSingle = impl.Single.Factorize(lower, shift);
      if (impl.UsesSingle)
      {
        impl.HasFactor = true;
        return true;
      }
      shift = shift > 0.0 ? 10.0 * shift : std::numeric_limits<float>::epsilon();
    }
  }
  if (!impl.Factorization.Factor())
  {
    // CHOLMOD's analysis gave no symbolic factor (a matrix with no entries): Eigen's
    // factorize would read it.
    impl.HasFactor = false;
    return false;
  }
#endif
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
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  if (this->Impl->UsesSingle)
  {
    return this->Impl->Single.Solve(b); // Eigen's kernels: no BLAS threads to set
  }
#endif
  const SingleBlasThread oneThread;
  return this->Impl->Factorization.solve(b);
}

bool SparseCholesky::IsSinglePrecision() const
{
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  return this->Impl->HasFactor && this->Impl->UsesSingle;
#else
  return false;
#endif
}

int SparseCholesky::Threads() const
{
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  return this->IsSinglePrecision() ? this->Impl->Single.Threads() : 1;
#else
  return 1;
#endif
}

Eigen::MatrixXd SparseCholesky::Solve(const Eigen::MatrixXd& b) const
{
#ifdef SPRINGBLEND_HAVE_CHOLMOD
  if (this->Impl->UsesSingle)
  {
    Eigen::MatrixXd x(b.rows(), b.cols());
    for (Eigen::Index c = 0; c < b.cols(); ++c)
    {
      x.col(c) = this->Impl->Single.Solve(b.col(c));
    }
    return x;
  }
#endif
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
