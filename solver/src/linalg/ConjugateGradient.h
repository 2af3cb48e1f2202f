// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: preconditioned conjugate gradients for a truncated Newton step.
#pragma once

#include <Eigen/Core>

#include <functional>

namespace springblend
{

enum class KrylovStatus
{
  Converged,         ///< the residual reached the tolerance
  NegativeCurvature, ///< stopped at a direction of non-positive curvature
  NotConverged,      ///< the iterations ran out
};

struct KrylovResult
{
  KrylovStatus Status = KrylovStatus::NotConverged;
  int Iterations = 0; ///< products with the matrix
};

/// y = A v, and z = M^-1 r for the preconditioner M.
using LinearOperator = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// Solve A x = -g approximately by conjugate gradients preconditioned with M, from x = 0, to
/// a residual of `tolerance` x |g| in at most `maxIterations`. A (symmetric, possibly
/// indefinite) is given by `multiply`, M^-1 (symmetric positive definite) by `precondition`.
/// On a direction of negative curvature it stops with the iterate so far (empty when there
/// is none yet): that iterate still descends, the truncated Newton step of Steihaug and Toint.
KrylovResult PreconditionedConjugateGradient(const LinearOperator& multiply,
  const LinearOperator& precondition, const Eigen::VectorXd& g, int maxIterations, double tolerance,
  Eigen::VectorXd& x);

} // namespace springblend
