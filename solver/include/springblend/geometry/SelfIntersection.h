// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the triangle pairs of a surface that intersect each other, found by a
// geometric test (segment against triangle by orientation predicates) over a bounding-box
// tree, independent of the self-contact term's distances. The field data
// `SelfIntersections` (docs/method.md, section 7) is its count.
#pragma once

#include "springblend/Types.h"

#include <utility>
#include <vector>

namespace springblend
{

/// The pairs (f, g), f < g, of `triangles` (#F by 3 ids into `points`, #P by 3) that
/// intersect: triangles that share no corner and have a common point, and triangles that share
/// one corner and have another common point (an edge opposite the shared corner crosses the
/// other triangle). Only crossings count (an edge's ends strictly on the two sides of the other
/// triangle's plane, the crossing strictly inside it, each sign beyond the rounding error of
/// its orientation determinant); touching and coplanar overlaps (degenerate cases) do not.
/// Triangles that share an edge are neighbours and never counted.
std::vector<std::pair<int, int>> SelfIntersectingTrianglePairs(
  const Points& points, const Triangles& triangles);

/// The number of SelfIntersectingTrianglePairs.
int CountSelfIntersections(const Points& points, const Triangles& triangles);

/// What a surface has that a constrained tetrahedralization (TetGen's -p) refuses.
struct SelfIntersectionScreen
{
  /// The crossing pairs (SelfIntersectingTrianglePairs).
  std::vector<std::pair<int, int>> Crossing;
  /// The triangles in them, each once.
  int CrossingTriangles = 0;
  /// Pairs that do not cross but come within the tolerance of each other where they are not
  /// joined (a corner on or near another triangle, edges that touch, neighbours folded onto
  /// each other, duplicate or zero-area triangles): the degenerate cases the crossing test
  /// leaves out, which an exact test must decide.
  int NearPairs = 0;
};

/// The crossing pairs of `triangles` and the pairs closer than `tolerance` where they are not
/// joined, by one box-tree walk (boxes grown by the tolerance). A surface with neither is
/// free of self-intersections, touching included, to that tolerance.
SelfIntersectionScreen ScreenSelfIntersections(
  const Points& points, const Triangles& triangles, double tolerance);

} // namespace springblend
