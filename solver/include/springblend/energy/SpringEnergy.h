// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the spring energy E(x) = sum_s 1/2 k_s (|x_i - x_j| - r_s)^2 and its
// derivatives.
#pragma once

#include "springblend/energy/SpringNetwork.h"

#include <Eigen/Core>

namespace springblend
{

/// Energy of the network at `points` (#P by 3) with #S rest lengths. If `gradient` is given it
/// receives the 3#P gradient (x0, y0, z0, x1, ...).
double SpringEnergy(const SpringNetwork& network, const Eigen::VectorXd& restLengths,
  const Points& points, Eigen::VectorXd* gradient = nullptr);

/// The 3 by 3 Hessian block k [u u^T + c (I - u u^T)] of one spring with direction
/// d = x_i - x_j, c = 1 - r / |d|. With `project`, c is clamped to >= 0 so that the block is
/// positive semi-definite (per-spring projection).
Eigen::Matrix3d SpringHessianBlock(
  const Eigen::Vector3d& d, double restLength, double stiffness, bool project);

} // namespace springblend
