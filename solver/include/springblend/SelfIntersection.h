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
/// other triangle). Triangles that share an edge are neighbours and never counted; coplanar
/// overlaps (a degenerate case) are not counted either.
std::vector<std::pair<int, int>> SelfIntersectingTrianglePairs(
  const Points& points, const Triangles& triangles);

/// The number of SelfIntersectingTrianglePairs.
int CountSelfIntersections(const Points& points, const Triangles& triangles);

} // namespace springblend
