// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the self-intersecting triangle pairs of a surface.
#include "springblend/SelfIntersection.h"

#include "BoundingVolumeHierarchy.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace springblend
{

namespace
{

/// The sign of the volume of (a, b, c, d): > 0, 0 or < 0, with a floating-point filter
/// (Shewchuk's static bound): a determinant within the rounding error is 0.
int Orientation(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
  const Eigen::Vector3d& d)
{
  const Eigen::Vector3d u = b - a, v = c - a, w = d - a;
  const double det = u.dot(v.cross(w));
  const Eigen::Vector3d au = u.cwiseAbs(), av = v.cwiseAbs(), aw = w.cwiseAbs();
  const double permanent = au.x() * (av.y() * aw.z() + av.z() * aw.y()) +
    au.y() * (av.z() * aw.x() + av.x() * aw.z()) + au.z() * (av.x() * aw.y() + av.y() * aw.x());
  const double bound = 1e-15 * permanent;
  return det > bound ? 1 : (det < -bound ? -1 : 0);
}

/// Whether the segment (p, q) crosses the triangle (a, b, c): its ends strictly on the two
/// sides of the triangle's plane and the crossing strictly inside the triangle. Contacts
/// (an orientation within the rounding error, which includes segments in the plane) do not
/// count: near-coplanar triangles (the flat strips of a cylinder, perturbed by rounding) would
/// otherwise count as crossing wherever an orientation's sign is noise.
bool SegmentCrossesTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
  const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const int sp = Orientation(a, b, c, p);
  const int sq = Orientation(a, b, c, q);
  if (sp * sq >= 0)
  {
    return false;
  }
  const int s1 = Orientation(p, q, a, b);
  const int s2 = Orientation(p, q, b, c);
  const int s3 = Orientation(p, q, c, a);
  return s1 != 0 && s1 == s2 && s2 == s3;
}

bool TrianglesIntersect(const Points& points, const Triangles& triangles, int f, int g)
{
  int shared = 0;
  int sharedF = -1, sharedG = -1;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (triangles(f, i) == triangles(g, j))
      {
        ++shared;
        sharedF = i;
        sharedG = j;
      }
    }
  }
  if (shared >= 2)
  {
    return false; // neighbours across an edge
  }
  auto corner = [&](int t, int i) -> Eigen::Vector3d
  { return points.row(triangles(t, i)).transpose(); };
  auto edgeCrosses = [&](int t, int i, int other)
  {
    return SegmentCrossesTriangle(
      corner(t, i), corner(t, (i + 1) % 3), corner(other, 0), corner(other, 1), corner(other, 2));
  };
  if (shared == 1)
  {
    // Only the edges opposite the shared corner: the others meet the other triangle there.
    return edgeCrosses(f, (sharedF + 1) % 3, g) || edgeCrosses(g, (sharedG + 1) % 3, f);
  }
  for (int i = 0; i < 3; ++i)
  {
    if (edgeCrosses(f, i, g) || edgeCrosses(g, i, f))
    {
      return true;
    }
  }
  return false;
}

} // namespace

std::vector<std::pair<int, int>> SelfIntersectingTrianglePairs(
  const Points& points, const Triangles& triangles)
{
  std::vector<Box> boxes(triangles.rows());
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      boxes[t].Grow(points.row(triangles(t, c)).transpose());
    }
  }
  const BoundingVolumeHierarchy tree(std::move(boxes));
  std::vector<std::pair<int, int>> pairs;
  tree.ForEachOverlappingPair(
    [&](int f, int g)
    {
      if (TrianglesIntersect(points, triangles, f, g))
      {
        pairs.emplace_back(std::min(f, g), std::max(f, g));
      }
    });
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

int CountSelfIntersections(const Points& points, const Triangles& triangles)
{
  return static_cast<int>(SelfIntersectingTrianglePairs(points, triangles).size());
}

} // namespace springblend
