// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the self-intersecting triangle pairs of a surface.
#include "springblend/geometry/SelfIntersection.h"

#include "geometry/BoundingVolumeHierarchy.h"
#include "geometry/PrimitiveDistance.h"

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

/// The triangles' boxes, each grown by `margin`.
BoundingVolumeHierarchy TriangleTree(
  const Points& points, const Triangles& triangles, double margin)
{
  std::vector<Box> boxes(triangles.rows());
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      boxes[t].Grow(points.row(triangles(t, c)).transpose());
    }
    boxes[t].Inflate(margin);
  }
  return BoundingVolumeHierarchy(std::move(boxes));
}

/// Squared distance of point p to the triangle (a, b, c).
double PointTriangleSquaredDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const std::array<Eigen::Vector3d, 4> x = { p, a, b, c };
  return distance::SquaredDistance(distance::Seed<double>(x), distance::ClassifyPointTriangle(x));
}

/// Squared distance of the segments (p, q) and (a, b).
double SegmentsSquaredDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
  const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const std::array<Eigen::Vector3d, 4> x = { p, q, a, b };
  return distance::SquaredDistance(distance::Seed<double>(x), distance::ClassifyEdgeEdge(x));
}

/// Whether two triangles that do not cross come closer than sqrt(tolerance2) where they are
/// not joined. Any common point of two triangles lies on an edge of one of them, so it is
/// enough to measure the corners against the other triangle and the edges against the other's
/// edges, leaving out the features through shared corners (which touch there by construction).
/// NaN (a degenerate triangle) counts as near.
bool TrianglesNear(
  const Points& points, const Triangles& triangles, int f, int g, double tolerance2)
{
  const int t[2] = { f, g };
  auto corner = [&](int which, int i) -> Eigen::Vector3d
  { return points.row(triangles(t[which], i)).transpose(); };
  auto isShared = [&](int which, int i)
  {
    const int id = triangles(t[which], i);
    const int other = t[1 - which];
    return triangles(other, 0) == id || triangles(other, 1) == id || triangles(other, 2) == id;
  };
  auto near = [tolerance2](double d2) { return !(d2 >= tolerance2); };
  int shared = 0;
  for (int i = 0; i < 3; ++i)
  {
    shared += isShared(0, i) ? 1 : 0;
  }
  if (shared == 3)
  {
    return true; // the same triangle twice
  }
  for (int which = 0; which < 2; ++which)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (!isShared(which, i) &&
        near(PointTriangleSquaredDistance(
          corner(which, i), corner(1 - which, 0), corner(1 - which, 1), corner(1 - which, 2))))
      {
        return true;
      }
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      // Edges (i, i + 1) of f and (j, j + 1) of g, where they have no end in common.
      const int fEnds[2] = { triangles(f, i), triangles(f, (i + 1) % 3) };
      const int gEnds[2] = { triangles(g, j), triangles(g, (j + 1) % 3) };
      if (fEnds[0] == gEnds[0] || fEnds[0] == gEnds[1] || fEnds[1] == gEnds[0] ||
        fEnds[1] == gEnds[1])
      {
        continue;
      }
      if (near(SegmentsSquaredDistance(
            corner(0, i), corner(0, (i + 1) % 3), corner(1, j), corner(1, (j + 1) % 3))))
      {
        return true;
      }
    }
  }
  return false;
}

/// Whether triangle t has (nearly) no area: its area below the tolerance times its longest
/// edge.
bool Degenerate(const Points& points, const Triangles& triangles, Eigen::Index t, double tolerance)
{
  const Eigen::Vector3d a = points.row(triangles(t, 0)).transpose();
  const Eigen::Vector3d b = points.row(triangles(t, 1)).transpose();
  const Eigen::Vector3d c = points.row(triangles(t, 2)).transpose();
  const double longest = std::max({ (b - a).norm(), (c - b).norm(), (a - c).norm() });
  return !((b - a).cross(c - a).norm() > tolerance * longest);
}

} // namespace

SelfIntersectionScreen ScreenSelfIntersections(
  const Points& points, const Triangles& triangles, double tolerance)
{
  SelfIntersectionScreen screen;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    screen.NearPairs += Degenerate(points, triangles, t, tolerance) ? 1 : 0;
  }
  const BoundingVolumeHierarchy tree = TriangleTree(points, triangles, tolerance);
  const double tolerance2 = tolerance * tolerance;
  tree.ForEachOverlappingPair(
    [&](int f, int g)
    {
      if (TrianglesIntersect(points, triangles, f, g))
      {
        screen.Crossing.emplace_back(std::min(f, g), std::max(f, g));
      }
      else if (TrianglesNear(points, triangles, f, g, tolerance2))
      {
        ++screen.NearPairs;
      }
    });
  std::sort(screen.Crossing.begin(), screen.Crossing.end());
  std::vector<int> crossing;
  for (const auto& pair : screen.Crossing)
  {
    crossing.push_back(pair.first);
    crossing.push_back(pair.second);
  }
  std::sort(crossing.begin(), crossing.end());
  screen.CrossingTriangles =
    static_cast<int>(std::unique(crossing.begin(), crossing.end()) - crossing.begin());
  return screen;
}

std::vector<std::pair<int, int>> SelfIntersectingTrianglePairs(
  const Points& points, const Triangles& triangles)
{
  const BoundingVolumeHierarchy tree = TriangleTree(points, triangles, 0.0);
  // On the process's OpenMP threads for a large surface, each with its own list.
  const int threads = BoundingVolumeHierarchy::ThreadsFor(triangles.rows());
  std::vector<std::vector<std::pair<int, int>>> lists(static_cast<size_t>(threads));
  tree.ForEachOverlappingPairOnThreads(threads,
    [&](int thread, int f, int g)
    {
      if (TrianglesIntersect(points, triangles, f, g))
      {
        lists[thread].emplace_back(std::min(f, g), std::max(f, g));
      }
    });
  std::vector<std::pair<int, int>> pairs = BoundingVolumeHierarchy::Joined(lists);
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

int CountSelfIntersections(const Points& points, const Triangles& triangles)
{
  return static_cast<int>(SelfIntersectingTrianglePairs(points, triangles).size());
}

} // namespace springblend
