// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the generalized winding number of a triangle surface at many points, in
// time that grows like log n per point: the hierarchical approximation of Barill, Dickson,
// Schmidt, Levin and Jacobson, "Fast Winding Numbers for Soups and Clouds" (SIGGRAPH 2018).
//
// Every node of a bounding-box tree over the triangles keeps the first three terms of the
// far-field (Taylor) expansion of its triangles' solid angles about its area-weighted centre:
// the dipole (the sum of the area-weighted normals), the first moments and the second moments
// (the normals times the integrals of the offsets from the centre, and of their products,
// over each triangle). A node whose centre is farther from the query than Accuracy times its
// radius contributes its expansion; nearer ones are opened, and a near leaf contributes its
// triangles' exact solid angles (van Oosterom and Strackee). The error falls like
// 1 / Accuracy^3: about 1e-3 at the default (tests/solver/TestWindingNumber.cpp), and it does
// not grow near the surface (the near field is exact). The exact sum, one
// atan2 per triangle, is WindingNumber (springblend/network/Tetrahedralize.h).
#pragma once

#include "springblend/Types.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace springblend
{

class FastWindingNumber
{
public:
  /// The tree over `triangles` of `surface` (both copied). `accuracy` (beta in the paper, > 1):
  /// a node is expanded only where the query is at least this many of its radii away.
  FastWindingNumber(const Points& surface, const Triangles& triangles, double accuracy = 3.0);
  ~FastWindingNumber();
  FastWindingNumber(const FastWindingNumber&) = delete;
  FastWindingNumber& operator=(const FastWindingNumber&) = delete;

  /// The winding number at `point`: about 1 inside a closed, outward oriented surface, 0
  /// outside, one more for every further layer that encloses it.
  double operator()(const Eigen::Vector3d& point) const;

  /// The winding number at every row of `points` (#Q by 3), on every core.
  Eigen::VectorXd At(const Points& points) const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace springblend
