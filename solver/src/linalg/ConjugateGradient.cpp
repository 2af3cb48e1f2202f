// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: preconditioned conjugate gradients, stopping at negative curvature.
#include "linalg/ConjugateGradient.h"

namespace springblend
{

KrylovResult PreconditionedConjugateGradient(const LinearOperator& multiply,
  const LinearOperator& precondition, const Eigen::VectorXd& g, int maxIterations, double tolerance,
  Eigen::VectorXd& x)
{
  KrylovResult result;
  x = Eigen::VectorXd::Zero(g.size());
  Eigen::VectorXd r = -g;
  Eigen::VectorXd z = precondition(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  const double target = tolerance * g.norm();
  for (int k = 0; k < maxIterations; ++k)
  {
    ++result.Iterations;
    const Eigen::VectorXd Ap = multiply(p);
    const double curvature = p.dot(Ap);
    if (!(curvature > 0.0))
    {
      if (k == 0)
      {
        x.resize(0);
      }
      result.Status = KrylovStatus::NegativeCurvature;
      return result;
    }
    const double a = rz / curvature;
    x += a * p;
    r -= a * Ap;
    if (r.norm() <= target)
    {
      result.Status = KrylovStatus::Converged;
      return result;
    }
    z = precondition(r);
    const double rzNext = r.dot(z);
    p = z + (rzNext / rz) * p;
    rz = rzNext;
  }
  result.Status = KrylovStatus::NotConverged;
  return result;
}

} // namespace springblend
