// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: per-shape rest lengths and their blend by weights.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace springblend
{

struct BlendedRestLengths
{
  Eigen::VectorXd RestLengths; ///< #S blended, positive rest lengths
  int Clamped = 0;             ///< how many had to be raised to stay positive
};

/// r = sum_k w_k r_k. Where an affine combination with negative weights (extrapolation) would
/// make a rest length smaller than `minimumFraction` times the smallest of its shapes' rest
/// lengths, it is clamped there. Throws Error if the numbers of shapes and weights differ.
BlendedRestLengths BlendRestLengths(const std::vector<Eigen::VectorXd>& shapeRestLengths,
  const std::vector<double>& weights, double minimumFraction = 0.05);

/// V* = sum_k w_k V_k for per-tet volumes, clamped like the rest lengths; 0 for a tet that is
/// inverted (not positive) in a shape: it has no rest volume to keep (the volume term leaves
/// it to the springs).
Eigen::VectorXd BlendRestVolumes(const std::vector<Eigen::VectorXd>& shapeVolumes,
  const std::vector<double>& weights, double minimumFraction = 0.05);

/// Two shapes: the weights (1 - alpha, alpha).
std::vector<double> AlphaWeights(double alpha);

} // namespace springblend
