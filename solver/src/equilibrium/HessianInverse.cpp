// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the two kept inverses of the projected Hessian (HessianInverse.h).
#include "equilibrium/HessianInverse.h"

#include "linalg/Multigrid.h"

namespace springblend
{

namespace
{

class CholeskyInverse final : public HessianInverse
{
public:
  /// Ordered by points (three unknowns each).
  explicit CholeskyInverse(const Matrix& pattern) { this->Factor.AnalyzePattern(pattern, 3); }
  double FactorEntries() const override { return this->Factor.FactorEntries(); }
  bool Factorize(const Matrix& lower, const Eigen::MatrixX3d&) override
  {
    return this->Factor.Factorize(lower);
  }
  bool HasFactor() const override { return this->Factor.HasFactor(); }
  void Reset() override { this->Factor.Reset(); }
  /// To single precision: every use of the kept inverse (the preconditioner of conjugate
  /// gradients, L-BFGS's initial Hessian, a Newton step that the line search and the
  /// convergence test check against the exact gradient) needs no more.
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const override { return this->Factor.Solve(b); }
  bool IsExact() const override { return true; }
  bool IsSinglePrecision() const override { return this->Factor.IsSinglePrecision(); }
  const char* Name() const override { return SparseCholesky::BackendName(); }

private:
  SparseCholesky Factor{ SparseCholesky::Precision::Single };
};

class MultigridInverse final : public HessianInverse
{
public:
  bool Factorize(const Matrix& lower, const Eigen::MatrixX3d& nodes) override
  {
    return this->Hierarchy.Setup(lower, nodes);
  }
  bool HasFactor() const override { return this->Hierarchy.HasHierarchy(); }
  void Reset() override { this->Hierarchy.Reset(); }
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const override
  {
    return this->Hierarchy.Apply(b);
  }
  bool IsExact() const override { return false; }
  const char* Name() const override { return "aggregation multigrid"; }

private:
  AggregationMultigrid Hierarchy;
};

} // namespace

std::unique_ptr<HessianInverse> HessianInverse::Create(LinearSolver kind, const Matrix& pattern)
{
  if (kind == LinearSolver::Multigrid)
  {
    return std::unique_ptr<HessianInverse>(new MultigridInverse);
  }
  return std::unique_ptr<HessianInverse>(new CholeskyInverse(pattern));
}

} // namespace springblend
