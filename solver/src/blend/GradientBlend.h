// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the start of a blend far from every solved one, by the interpolation of
// the tets' deformation gradients.
//
// The linear blend of two shapes whose parts rotate collapses those parts (the mission's
// bending finger); a solve from it, or from the nearest shape in substeps, crosses that
// distance in many iterations. Each tet's deformation gradient from the source to a shape,
// F = R S (polar decomposition), is interpolated as Alexa et al. (2000) and Xu et al. (2005)
// do for surfaces: the rotation by its logarithm (the axis times the angle), the stretch
// linearly, R(w) = exp(sum_k w_k log R_k), S(w) = sum_k w_k S_k. The points whose tets' gradients
// fit those best, in the least squares weighted by the source's tet volumes, solve one sparse
// Poisson system, factored once per network; each connected part of the network is placed
// where the linear blend puts it. Only a start: the equilibrium is the springs'.
#pragma once

#include "springblend/Types.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace springblend
{

class SparseCholesky;

class GradientBlend
{
public:
  /// `shapes`: every network point in each shape, the source first.
  GradientBlend(const Tetrahedra& tets, const std::vector<Points>& shapes);
  ~GradientBlend();
  GradientBlend(const GradientBlend&) = delete;
  GradientBlend& operator=(const GradientBlend&) = delete;

  /// The points at `weights` (one per shape, summing to 1), placed with the centroid and the
  /// orientation of `linear` (the linear blend at those weights, all network points); none
  /// (zero rows) where the Poisson system could not be factored.
  Points At(const std::vector<double>& weights, const Points& linear) const;

private:
  Tetrahedra Tets;
  Eigen::VectorXd Volumes;               ///< per tet, the source's (absolute) volume
  std::vector<Eigen::Matrix3d> Inverses; ///< per tet, the source's edge matrix, inverted
  /// Per shape after the source, per tet: the logarithm of the rotation (3) and the stretch's
  /// upper triangle (6).
  std::vector<Eigen::Matrix<double, 9, Eigen::Dynamic>> Gradients;
  std::unique_ptr<SparseCholesky> Laplacian; ///< the volume-weighted Laplacian and the pull
  double Pull = 0.0;                         ///< the pull toward the linear blend
  Eigen::Index NumberOfPoints = 0;
};

} // namespace springblend
