// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the geometric measures and metrics used everywhere (filter, analysis,
// tests, benchmarks). docs/method.md (section 9) defines each metric once; this header is that
// definition in code.
#pragma once

#include "springblend/Types.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace springblend
{

/// Generalized winding number of the closed (or not) triangle surface at `point`: 1 inside,
/// 0 outside, fractional near holes and self-intersections.
double WindingNumber(
  const Points& surface, const Triangles& triangles, const Eigen::Vector3d& point);

/// Axis-aligned bounding-box diagonal of the points.
double BoundingBoxDiagonal(const Points& points);

/// Signed volume enclosed by a closed triangle surface (divergence theorem), positive for
/// outward-facing (counter-clockwise seen from outside) triangles.
double SignedVolume(const Points& points, const Triangles& triangles);

/// #F areas of the triangles.
Eigen::VectorXd TriangleAreas(const Points& points, const Triangles& triangles);

/// Total area of the triangles.
double SurfaceArea(const Points& points, const Triangles& triangles);

/// #T signed volumes of the tetrahedra (positive for the orientation (b-a).((c-a)x(d-a)) > 0).
Eigen::VectorXd TetrahedronVolumes(const Points& points, const Tetrahedra& tets);

/// Per tet, whether it is inverted: its signed volume has the opposite sign of (or is zero
/// against) the reference volume of the same tet (the source's).
std::vector<bool> InvertedTetrahedra(
  const Eigen::VectorXd& volumes, const Eigen::VectorXd& reference);

/// Number of tets that InvertedTetrahedra flags.
int CountInvertedTetrahedra(const Eigen::VectorXd& volumes, const Eigen::VectorXd& reference);

/// Per tet volume error V_t / V*_t - 1 against the interpolated rest volumes V*_t.
Eigen::VectorXd TetrahedronVolumeErrors(
  const Eigen::VectorXd& volumes, const Eigen::VectorXd& restVolumes);

/// Per spring strain (L - r) / r of lengths L against rest lengths r.
Eigen::VectorXd SpringStrains(const Eigen::VectorXd& lengths, const Eigen::VectorXd& restLengths);

/// Per point, the largest |value| over the edges (#E by 2 point ids) that end at it; 0 at
/// points on no edge. With spring strains: the point data `Strain`.
Eigen::VectorXd LargestAbsoluteAtPoints(
  const Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>& edges,
  const Eigen::VectorXd& values, Eigen::Index pointCount);

/// Weighted sum of per-shape values: sum_k w_k values[k]. All vectors have the same size.
Eigen::VectorXd WeightedSum(
  const std::vector<Eigen::VectorXd>& values, const std::vector<double>& w);

/// Linear blend of point sets: sum_k w_k P_k.
Points LinearBlend(const std::vector<const Points*>& shapes, const std::vector<double>& weights);

/// The global distortion metrics (docs/method.md, section 9) of one blended surface against
/// the weighted references.
struct DistortionMetrics
{
  double VolumeError = 0.0;                ///< V(x) / V* - 1
  double AreaError = 0.0;                  ///< A(x) / A* - 1
  double TriangleAreaDistortionMean = 0.0; ///< mean |A_f(x) / A*_f - 1|
  double TriangleAreaDistortionMax = 0.0;  ///< max |A_f(x) / A*_f - 1|
  /// Triangles left out of the mean and the max: their reference area A*_f is not positive
  /// (extrapolating weights past a shape where they shrink), so no distortion is defined.
  int TrianglesLeftOut = 0;
};

/// Metrics of `surface` against references: V* = sum_k w_k V_k, A* = sum_k w_k A_k and
/// A*_f = sum_k w_k A_f,k. `references` are the shapes' surface points (same triangles).
DistortionMetrics ComputeDistortion(const Points& surface, const Triangles& triangles,
  const std::vector<const Points*>& references, const std::vector<double>& weights);

/// Per-triangle area distortion |A_f(x) / A*_f - 1|; NaN where A*_f is not positive.
Eigen::VectorXd TriangleAreaDistortion(const Points& surface, const Triangles& triangles,
  const std::vector<const Points*>& references, const std::vector<double>& weights);

/// Per triangle, the area distortion a blend would have if its edges had exactly the
/// interpolated lengths L* = sum_k w_k L_k: |Heron(L*) / A*_f - 1| (Heron's area is 0 where
/// the lengths form no triangle, so the distortion is 1 there; NaN where A*_f is not
/// positive). The bound
/// below which no method that interpolates edge lengths gets on this metric: where shapes
/// stretch rather than rotate, it is close to the linear blend's distortion.
Eigen::VectorXd InterpolatedLengthAreaDistortion(const Triangles& triangles,
  const std::vector<const Points*>& references, const std::vector<double>& weights);

/// The mean and the largest of the finite `values` (0 and 0 where none is), and how many are
/// not finite (left out: the NaN of the distortions above).
void FiniteMeanAndMax(const Eigen::VectorXd& values, double& mean, double& max, int& leftOut);

/// A face two tets share: the two tets, and in each the corner (0 to 3) opposite the face.
struct SharedTetFace
{
  std::array<int, 2> Tets;
  std::array<int, 2> Opposite;
};

/// The faces that two tets share, in the order of their sorted corners (where more than two
/// tets claim a face, which a manifold tet mesh never has, two of them).
std::vector<SharedTetFace> SharedTetFaces(const Tetrahedra& tets);

/// An edge two surface triangles share: the two triangles, and in each the corner (0 to 2)
/// opposite the edge.
struct SharedTriangleEdge
{
  std::array<int, 2> Triangles;
  std::array<int, 2> Opposite;
};

/// The edges that exactly two triangles share (an edge of one, or of more than two, is left
/// out), in the order of their sorted end points.
std::vector<SharedTriangleEdge> SharedTriangleEdges(const Triangles& triangles);

/// The area of a triangle whose sides are a, b and c (Heron's formula in its stable form); 0
/// where no triangle has those sides.
double TriangleAreaFromLengths(double a, double b, double c);

/// The unique edges of a triangle list, each (smaller id, larger id), in a stable order.
Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> UniqueEdges(const Triangles& triangles);

/// Per edge strain L(x) / L* - 1 of the surface edges against the weighted reference lengths
/// L* = sum_k w_k L_k.
Eigen::VectorXd EdgeStrains(const Points& surface,
  const Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>& edges,
  const std::vector<const Points*>& references, const std::vector<double>& weights);

/// Least-squares rigid transform (rotation R, translation t, no scaling) taking the first
/// `count` rows of `from` onto the first `count` rows of `to` (Kabsch): to ~ R from + t.
struct RigidTransform
{
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  /// Apply to every row of the points, in place.
  void Apply(Points& points) const;
};
RigidTransform FitRigidTransform(const Points& from, const Points& to, Eigen::Index count);

/// Largest distance between corresponding rows (first `count` rows), after the best rigid
/// alignment of `a` to `b`.
double RigidDeviation(const Points& a, const Points& b, Eigen::Index count);

} // namespace springblend
