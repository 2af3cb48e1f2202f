// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the spring Laplacian L = sum_s k_s (e_i - e_j)(e_i - e_j)^T over the free
// points, factored once per network and set of fixed points.
//
// L (x) I_3 is the Hessian of the springs where every spring is at its rest length along its
// direction and unstretched across it (Liu et al. 2013): independent of the rest lengths and
// of the configuration, so one factorization serves every blend of the network, and it is
// applied to three right-hand sides, one per coordinate, with an n x n factor (9 times fewer
// factor entries than the 3n x 3n Hessian's). It is the initial Hessian of the quasi-Newton
// iterations (Liu, Bouaziz and Kavan 2017).
#pragma once

#include "linalg/HessianAssembly.h"
#include "linalg/SparseCholesky.h"

#include "springblend/energy/SpringNetwork.h"

#include <Eigen/Core>

namespace springblend
{

class SpringLaplacian
{
public:
  /// Factors L over the free points of `dofs`, plus `shift` on the diagonal (the translations
  /// of a network without fixed points are its null space). Throws Error if it is not definite.
  SpringLaplacian(const SpringNetwork& network, const DegreesOfFreedom& dofs, double shift);

  /// (L (x) I_3)^-1 r for a 3#free vector r (x0, y0, z0, x1, ...).
  Eigen::VectorXd Solve(const Eigen::VectorXd& r) const;

private:
  SparseCholesky Factor;
  Eigen::Index FreePoints = 0;
};

} // namespace springblend
