// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the self-contact barrier (see SelfContact.h).
#include "springblend/energy/SelfContact.h"

#include "geometry/BoundingVolumeHierarchy.h"
#include "geometry/PrimitiveDistance.h"

#include "springblend/geometry/Geometry.h"
#include "springblend/geometry/SelfIntersection.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <map>
#include <queue>

namespace springblend
{

namespace
{

using distance::Case;
using distance::Jet;
using Quad = std::array<Eigen::Vector3d, 4>;

/// The fraction of a pair's starting distance the step bound lets it come to (IPC's s).
constexpr double BoundGap = 0.1;

/// Points within the excluded distance along the rest surface are neighbours where that way
/// is at most this many times their straight distance (one sheet, no fold between them).
constexpr double SheetDetour = 1.5;

std::uint64_t PointTriangleKey(int p, int t)
{
  return (static_cast<std::uint64_t>(p) << 32) | static_cast<std::uint32_t>(t);
}

std::uint64_t EdgeEdgeKey(int e, int f)
{
  return (std::uint64_t(1) << 63) | (static_cast<std::uint64_t>(std::min(e, f)) << 32) |
    static_cast<std::uint32_t>(std::max(e, f));
}

std::uint64_t PairKey(const SelfContactPair& pair)
{
  return pair.EdgeEdge ? EdgeEdgeKey(pair.First, pair.Second)
                       : PointTriangleKey(pair.First, pair.Second);
}

Quad Gather(const Points& points, const std::array<int, 4>& ids)
{
  Quad x;
  for (int i = 0; i < 4; ++i)
  {
    x[i] = points.row(ids[i]).transpose();
  }
  return x;
}

Case Classify(const SelfContactPair& pair, const Quad& x)
{
  return pair.EdgeEdge ? distance::ClassifyEdgeEdge(x) : distance::ClassifyPointTriangle(x);
}

/// b(d) = -(d - dhat)^2 log(d / dhat) of the pair (times the mollifier for two edges).
template <class T>
T PairBarrier(const Quad& x, const Case& c, double mollifierEps, double dhat)
{
  using std::log;
  using std::sqrt;
  const auto X = distance::Seed<T>(x);
  const T d = sqrt(distance::SquaredDistance(X, c));
  const T gap = d - dhat;
  T b = (-1.0) * (gap * gap * log((1.0 / dhat) * d));
  if (mollifierEps > 0.0)
  {
    b = b * distance::EdgeEdgeMollifier(X, mollifierEps);
  }
  return b;
}

/// The largest relative move of a pair's two primitives.
double RelativeMove(const SelfContactPair& pair, const Quad& move)
{
  if (pair.EdgeEdge)
  {
    return std::max(move[0].norm(), move[1].norm()) + std::max(move[2].norm(), move[3].norm());
  }
  return move[0].norm() + std::max({ move[1].norm(), move[2].norm(), move[3].norm() });
}

/// The points within `rings` edges of point `p` (itself included), by breadth-first search.
std::vector<int> PointsWithinEdges(
  int p, const std::vector<std::vector<int>>& neighbours, int rings)
{
  std::vector<int> ring = { p }, front = { p };
  for (int level = 0; level < rings; ++level)
  {
    std::vector<int> next;
    for (int q : front)
    {
      for (int r : neighbours[q])
      {
        if (std::find(ring.begin(), ring.end(), r) == ring.end())
        {
          ring.push_back(r);
          next.push_back(r);
        }
      }
    }
    front.swap(next);
  }
  return ring;
}

/// Adds to `ring` the points within `reach` of point `p` along the rest surface's edges
/// (Dijkstra's search) by a way at most SheetDetour times their straight distance: one smooth
/// sheet between them. Across a fold (the lips at a corner of the mouth) the way is much
/// longer, and the pair stays. `along` is all infinite before and after.
void AddPointsOfOneSheet(int p, const Points& rest, const std::vector<std::vector<int>>& neighbours,
  double reach, std::vector<double>& along, std::vector<int>& ring)
{
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::vector<int> reached = { p };
  along[p] = 0.0;
  queue.push({ 0.0, p });
  while (!queue.empty())
  {
    const auto [d, q] = queue.top();
    queue.pop();
    if (d > along[q])
    {
      continue;
    }
    for (int r : neighbours[q])
    {
      const double through = d + (rest.row(q) - rest.row(r)).norm();
      if (through <= reach && through < along[r])
      {
        if (std::isinf(along[r]))
        {
          reached.push_back(r);
        }
        along[r] = through;
        queue.push({ through, r });
      }
    }
  }
  for (int r : reached)
  {
    if (along[r] <= SheetDetour * (rest.row(p) - rest.row(r)).norm())
    {
      ring.push_back(r);
    }
    along[r] = std::numeric_limits<double>::infinity();
  }
}

/// Per triangle, 1 where the shapes themselves cross: the crossing triangles, grown by the
/// triangles that share a corner with one (a blend's crossing slides a little between its
/// shapes').
std::vector<char> TrianglesWhereTheShapesCross(
  const std::vector<Points>& shapes, const Triangles& triangles)
{
  std::vector<char> crossingPoint(shapes[0].rows(), 0);
  for (const Points& shape : shapes)
  {
    for (const auto& [f, g] : SelfIntersectingTrianglePairs(shape, triangles))
    {
      for (int c = 0; c < 3; ++c)
      {
        crossingPoint[triangles(f, c)] = crossingPoint[triangles(g, c)] = 1;
      }
    }
  }
  std::vector<char> crossing(triangles.rows(), 0);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      crossing[t] |= crossingPoint[triangles(t, c)];
    }
  }
  return crossing;
}

} // namespace

SelfContactBarrier::SelfContactBarrier(const Triangles& triangles,
  const std::vector<Points>& shapes, double distance, double stiffness, int excludedRings,
  double excludedDistance)
  : Stiffness(stiffness)
  , Tris(triangles)
  , Dhat(distance)
  , PointCount(shapes.empty() ? 0 : static_cast<int>(shapes[0].rows()))
  , RingCount(std::max(1, excludedRings))
{
  if (shapes.empty())
  {
    throw Error("the self-contact barrier needs the shapes");
  }
  const Points& rest = shapes[0];
  if (!(distance > 0.0) || !std::isfinite(distance))
  {
    throw Error("the self-contact distance must be > 0, got " + std::to_string(distance));
  }
  if (!(stiffness > 0.0) || !std::isfinite(stiffness))
  {
    throw Error("the self-contact stiffness must be > 0, got " + std::to_string(stiffness));
  }
  if (triangles.size() > 0 && (triangles.minCoeff() < 0 || triangles.maxCoeff() >= PointCount))
  {
    throw Error("a self-contact triangle names a point that is not in the rest shape");
  }
  Cache.reset(new CandidateCache);
  Edges = UniqueEdges(triangles);
  std::map<std::pair<int, int>, int> edgeIds;
  for (Eigen::Index e = 0; e < Edges.rows(); ++e)
  {
    edgeIds[{ Edges(e, 0), Edges(e, 1) }] = static_cast<int>(e);
  }
  TriangleEdges.resize(triangles.rows(), 3);
  PointOwner.assign(PointCount, -1);
  EdgeOwner.assign(Edges.rows(), -1);
  std::vector<std::vector<int>> neighbours(PointCount);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = triangles(t, c), b = triangles(t, (c + 1) % 3);
      const int e = edgeIds.at({ std::min(a, b), std::max(a, b) });
      TriangleEdges(t, c) = e;
      if (EdgeOwner[e] < 0)
      {
        EdgeOwner[e] = static_cast<int>(t);
      }
      if (PointOwner[a] < 0)
      {
        PointOwner[a] = static_cast<int>(t);
        SurfacePoints.push_back(a);
      }
      neighbours[a].push_back(b);
      neighbours[b].push_back(a);
    }
  }
  // The rings: every point within `excludedRings` edges, by breadth-first search, and every
  // point within `excludedDistance` along the rest surface's edges, by Dijkstra's search.
  Rings.resize(PointCount);
  std::vector<double> along(PointCount, std::numeric_limits<double>::infinity());
  for (int p = 0; p < PointCount; ++p)
  {
    if (PointOwner[p] < 0)
    {
      continue;
    }
    std::vector<int> ring = PointsWithinEdges(p, neighbours, std::max(1, excludedRings));
    if (excludedDistance > 0.0)
    {
      AddPointsOfOneSheet(p, rest, neighbours, excludedDistance, along, ring);
    }
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    Rings[p] = std::move(ring);
  }
  EdgeMollifierEps.resize(Edges.rows());
  for (Eigen::Index e = 0; e < Edges.rows(); ++e)
  {
    EdgeMollifierEps[e] = (rest.row(Edges(e, 0)) - rest.row(Edges(e, 1))).squaredNorm();
  }
  for (const Points& shape : shapes)
  {
    if (shape.rows() != PointCount)
    {
      throw Error("the self-contact shapes differ in their number of points");
    }
  }
  Shapes = shapes;
  ShapesCross = TrianglesWhereTheShapesCross(shapes, triangles);
  CrossingTriangles = static_cast<int>(std::count(ShapesCross.begin(), ShapesCross.end(), 1));
}

int SelfContactBarrier::CountOwnIntersections(
  const std::vector<std::pair<int, int>>& crossing) const
{
  int own = 0;
  for (const auto& [f, g] : crossing)
  {
    own += !(ShapesCross[f] && ShapesCross[g]);
  }
  return own;
}

double SelfContactBarrier::PairReach(const SelfContactPair& pair) const
{
  // Parts that nearly touch in a shape: the reach is half their smallest distance there, so
  // that the barrier is zero at every shape. Asked of the pairs closer than 2 dhat at an
  // evaluation only, one distance per shape.
  double squared = 4.0 * Dhat * Dhat;
  for (const Points& shape : Shapes)
  {
    const Quad x = Gather(shape, pair.Points);
    squared =
      std::min(squared, distance::SquaredDistance(distance::Seed<double>(x), Classify(pair, x)));
  }
  return 0.5 * std::sqrt(std::max(squared, 0.0));
}

bool SelfContactBarrier::WithinRings(int a, int b) const
{
  return std::binary_search(Rings[a].begin(), Rings[a].end(), b);
}

/// The pairs of triangles f and g: each point, edge, is taken from the one triangle that owns
/// it, so every pair is visited once however many triangles meet there. Which corners of f
/// are rest-surface neighbours of which corners of g is looked up when a pair first asks, and
/// kept for the others (most triangle pairs own few points and edges: of the nine lookups, a
/// few; the lookups were the largest part of the centaur's self-contact search:
/// bench/README.md).
template <class Visit>
void SelfContactBarrier::Generate(int f, int g, Visit& visit) const
{
  if (ShapesCross[f] && ShapesCross[g])
  {
    return; // where the shapes themselves cross, a blend may cross too
  }
  if (RingCount >= 2)
  {
    // Triangles that share a corner: every pair of theirs is within two rings (most of the
    // overlapping boxes are such neighbours).
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        if (Tris(f, i) == Tris(g, j))
        {
          return;
        }
      }
    }
  }
  std::array<std::array<signed char, 3>, 3> known;
  for (auto& row : known)
  {
    row.fill(-1);
  }
  const auto near = [&](int i, int j)
  {
    signed char& k = known[i][j];
    if (k < 0)
    {
      k = WithinRings(Tris(f, i), Tris(g, j)) ? 1 : 0;
    }
    return k == 1;
  };
  for (int side = 0; side < 2; ++side)
  {
    const int own = side == 0 ? f : g;
    const int other = side == 0 ? g : f;
    for (int c = 0; c < 3; ++c)
    {
      const int p = Tris(own, c);
      if (PointOwner[p] != own ||
        (side == 0 ? (near(c, 0) || near(c, 1) || near(c, 2))
                   : (near(0, c) || near(1, c) || near(2, c))))
      {
        continue;
      }
      SelfContactPair pair;
      pair.Points = { p, Tris(other, 0), Tris(other, 1), Tris(other, 2) };
      pair.First = p;
      pair.Second = other;
      visit(pair);
    }
  }
  // Edge c of a triangle joins its corners c and c + 1.
  for (int i = 0; i < 3; ++i)
  {
    const int e = TriangleEdges(f, i);
    if (EdgeOwner[e] != f)
    {
      continue;
    }
    for (int j = 0; j < 3; ++j)
    {
      const int h = TriangleEdges(g, j);
      const int i1 = (i + 1) % 3, j1 = (j + 1) % 3;
      if (EdgeOwner[h] != g || near(i, j) || near(i, j1) || near(i1, j) || near(i1, j1))
      {
        continue;
      }
      SelfContactPair pair;
      pair.EdgeEdge = true;
      pair.Points = { Edges(e, 0), Edges(e, 1), Edges(h, 0), Edges(h, 1) };
      pair.First = e;
      pair.Second = h;
      visit(pair);
    }
  }
}

template <class Visit>
void SelfContactBarrier::ForEachCandidateByTree(
  const Points& points, double reach, Visit&& visit, int threads) const
{
  std::vector<Box> boxes(Tris.rows());
  for (Eigen::Index t = 0; t < Tris.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      boxes[t].Grow(points.row(Tris(t, c)).transpose());
    }
    boxes[t].Inflate(0.5 * reach);
  }
  const BoundingVolumeHierarchy tree(std::move(boxes));
  const auto narrow = [&](int thread)
  {
    return [&, thread](const SelfContactPair& pair)
    {
      const Quad x = Gather(points, pair.Points);
      const Case c = Classify(pair, x);
      const double squared = distance::SquaredDistance(distance::Seed<double>(x), c);
      if (!(squared < reach * reach))
      {
        return; // (a pair's own reach is at most the one asked for)
      }
      const double pairReach = PairReach(pair);
      if (pairReach > 0.0) // (0: at zero distance in a shape)
      {
        visit(thread, pair, x, c, squared, pairReach);
      }
    };
  };
  std::vector<decltype(narrow(0))> narrows;
  for (int thread = 0; thread < std::max(1, threads); ++thread)
  {
    narrows.push_back(narrow(thread));
  }
  tree.ForEachOverlappingPairOnThreads(
    threads, [&](int thread, int f, int g) { Generate(f, g, narrows[thread]); });
}

int SelfContactBarrier::SearchThreads() const
{
  return BoundingVolumeHierarchy::ThreadsFor(Tris.rows());
}

bool SelfContactBarrier::NearCache(const Points& points) const
{
  if (!Cache->Valid)
  {
    return false;
  }
  const double margin = CacheMargin() * CacheMargin();
  for (int p : SurfacePoints)
  {
    if ((points.row(p) - Cache->Anchor.row(p)).squaredNorm() > margin)
    {
      return false;
    }
  }
  return true;
}

void SelfContactBarrier::UpdateCache(const Points& points) const
{
  if (NearCache(points))
  {
    return;
  }
  // The search on the threads, each with its own list (the order: by the pairs' keys).
  const int threads = SearchThreads();
  using Found = std::vector<std::pair<std::uint64_t, std::pair<SelfContactPair, double>>>;
  std::vector<Found> lists(static_cast<size_t>(threads));
  ForEachCandidateByTree(
    points, Dhat + 2.0 * CacheMargin(),
    [&](int thread, const SelfContactPair& pair, const Quad&, const Case&, double, double reach) {
      lists[thread].push_back({ PairKey(pair), { pair, reach } });
    },
    threads);
  Found found = BoundingVolumeHierarchy::Joined(lists);
  std::sort(
    found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  CandidateCache& cache = *Cache;
  cache.Pairs.clear();
  cache.Reach.clear();
  for (const auto& [key, pairReach] : found)
  {
    cache.Pairs.push_back(pairReach.first);
    cache.Reach.push_back(pairReach.second);
  }
  cache.Anchor = points;
  cache.Valid = true;
}

template <class Visit>
void SelfContactBarrier::ForEachCandidate(const Points& points, Visit&& visit, bool keep) const
{
  const double reach = Dhat;
  std::lock_guard<std::mutex> guard(Cache->Lock);
  if (!keep && !NearCache(points))
  {
    // A one-off query (the check of a free blend): a search at dhat costs much less than one at
    // the kept pairs' 2 dhat (bench/README.md). On one thread in the tree's order; on several,
    // each thread's pairs listed, then visited in the order of their keys.
    const int threads = SearchThreads();
    if (threads < 2)
    {
      ForEachCandidateByTree(
        points, Dhat,
        [&](int, const SelfContactPair& pair, const Quad& x, const Case& c, double squared,
          double pairReach) { visit(pair, x, c, squared, pairReach); },
        1);
      return;
    }
    struct Candidate
    {
      std::uint64_t Key;
      SelfContactPair Pair;
      Quad X;
      Case C;
      double Squared, Reach;
    };
    std::vector<std::vector<Candidate>> lists(static_cast<size_t>(threads));
    ForEachCandidateByTree(
      points, Dhat,
      [&](int thread, const SelfContactPair& pair, const Quad& x, const Case& c, double squared,
        double pairReach) {
        lists[thread].push_back({ PairKey(pair), pair, x, c, squared, pairReach });
      },
      threads);
    std::vector<Candidate> all = BoundingVolumeHierarchy::Joined(lists);
    std::sort(
      all.begin(), all.end(), [](const Candidate& a, const Candidate& b) { return a.Key < b.Key; });
    for (const Candidate& k : all)
    {
      visit(k.Pair, k.X, k.C, k.Squared, k.Reach);
    }
    return;
  }
  UpdateCache(points);
  const CandidateCache& cache = *Cache;
  for (size_t k = 0; k < cache.Pairs.size(); ++k)
  {
    const SelfContactPair& pair = cache.Pairs[k];
    const Quad x = Gather(points, pair.Points);
    const Case c = Classify(pair, x);
    const double squared = distance::SquaredDistance(distance::Seed<double>(x), c);
    if (squared < reach * reach)
    {
      visit(pair, x, c, squared, std::min(cache.Reach[k], reach));
    }
  }
}

template <class Reachable, class Visit>
bool SelfContactBarrier::ForEachCandidateSwept(const Points& from, const Points& to,
  Reachable reachable, Visit&& visit, std::int64_t budget) const
{
  std::vector<Box> boxes(Tris.rows()), starts(Tris.rows());
  for (Eigen::Index t = 0; t < Tris.rows(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      starts[t].Grow(from.row(Tris(t, c)).transpose());
      boxes[t].Grow(to.row(Tris(t, c)).transpose());
    }
    boxes[t].Grow(starts[t]);
  }
  const BoundingVolumeHierarchy tree(std::move(boxes));
  auto withReach = [&](const SelfContactPair& pair)
  {
    if (PairReach(pair) > 0.0)
    {
      visit(pair);
    }
  };
  std::int64_t overlapping = 0;
  return tree.ForEachOverlappingPairWhile(
    [&](int f, int g)
    {
      if (++overlapping > budget)
      {
        return false;
      }
      // Two triangles that cannot come closer than (1 - gap) of their boxes' distance within
      // the bound so far: their corners' moves less a common translation (the mean) bound
      // how fast any pair of theirs approaches (parts that move together: most of a step).
      Eigen::Vector3d move[6], mean = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c)
      {
        move[c] = (to.row(Tris(f, c)) - from.row(Tris(f, c))).transpose();
        move[3 + c] = (to.row(Tris(g, c)) - from.row(Tris(g, c))).transpose();
      }
      for (const Eigen::Vector3d& m : move)
      {
        mean += m / 6.0;
      }
      double relative = 0.0;
      for (const Eigen::Vector3d& m : move)
      {
        relative = std::max(relative, (m - mean).norm());
      }
      const Eigen::Vector3d gaps =
        (starts[g].Min - starts[f].Max).cwiseMax(starts[f].Min - starts[g].Max).cwiseMax(0.0);
      if ((1.0 - BoundGap) * gaps.norm() < reachable() * 2.0 * relative)
      {
        Generate(f, g, withReach);
      }
      return true;
    });
}

double SelfContactBarrier::Energy(const Points& points, Eigen::VectorXd* gradient) const
{
  double energy = 0.0;
  bool touching = false;
  ForEachCandidate(points,
    [&](const SelfContactPair& pair, const Quad& x, const Case& c, double squared, double reach)
    {
      if (squared >= reach * reach)
      {
        return;
      }
      if (!(squared > 0.0))
      {
        touching = true;
        return;
      }
      const double eps =
        pair.EdgeEdge ? 1e-3 * EdgeMollifierEps[pair.First] * EdgeMollifierEps[pair.Second] : 0.0;
      if (!gradient)
      {
        energy += PairStiffness(reach) * PairBarrier<double>(x, c, eps, reach);
        return;
      }
      const Jet<false> b = PairBarrier<Jet<false>>(x, c, eps, reach);
      const double kappa = PairStiffness(reach);
      energy += kappa * b.v;
      for (int i = 0; i < 4; ++i)
      {
        gradient->segment<3>(3 * pair.Points[i]) += kappa * b.g.segment<3>(3 * i);
      }
    });
  return touching ? std::numeric_limits<double>::infinity() : energy;
}

void SelfContactBarrier::AddHessian(const Points& points, bool project, HessianSink& add) const
{
  ForEachCandidate(points,
    [&](const SelfContactPair& pair, const Quad& x, const Case& c, double squared, double reach)
    {
      if (squared >= reach * reach || !(squared > 0.0))
      {
        return;
      }
      const double eps =
        pair.EdgeEdge ? 1e-3 * EdgeMollifierEps[pair.First] * EdgeMollifierEps[pair.Second] : 0.0;
      Eigen::Matrix<double, 12, 12> H =
        PairStiffness(reach) * PairBarrier<Jet<true>>(x, c, eps, reach).h;
      if (project)
      {
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>> eigen(H);
        H = eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).asDiagonal() *
          eigen.eigenvectors().transpose();
      }
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i; j < 4; ++j)
        {
          const Eigen::Matrix3d block = H.block<3, 3>(3 * i, 3 * j);
          if (block.cwiseAbs().maxCoeff() > 0.0)
          {
            add.Add(pair.Points[i], pair.Points[j], block);
          }
        }
      }
    });
}

double SelfContactBarrier::PairStepBound(
  const SelfContactPair& pair, const Points& from, const Points& to, double bound) const
{
  const Quad x0 = Gather(from, pair.Points);
  const Quad x1 = Gather(to, pair.Points);
  // The distance is blind to a common translation: take the mean move out of the four
  // (ACCD), so that parts moving together bound nothing.
  Quad move;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i)
  {
    move[i] = x1[i] - x0[i];
    mean += 0.25 * move[i];
  }
  for (int i = 0; i < 4; ++i)
  {
    move[i] -= mean;
  }
  const double reach = RelativeMove(pair, move);
  if (!(reach > 0.0))
  {
    return bound;
  }
  auto distanceAt = [&](double t)
  {
    Quad x;
    for (int i = 0; i < 4; ++i)
    {
      x[i] = x0[i] + t * move[i]; // (without the common translation)
    }
    return std::sqrt(distance::SquaredDistance(distance::Seed<double>(x), Classify(pair, x)));
  };
  const double d0 = distanceAt(0.0);
  double step = (1.0 - BoundGap) * d0 / reach;
  if (!(d0 > 0.0) || step >= bound)
  {
    return bound; // cannot come below a tenth of its distance within the bound
  }
  double t = 0.0;
  for (int iteration = 0; iteration < 64; ++iteration)
  {
    if (t + step >= bound)
    {
      return bound;
    }
    t += step;
    const double d = distanceAt(t);
    if (d < BoundGap * d0)
    {
      break;
    }
    step = 0.9 * d / reach;
  }
  return std::min(bound, t);
}

double SelfContactBarrier::StepBound(const Points& from, const Points& to) const
{
  double bound = 1.0;
  const Points* end = &to;
  auto advance = [&](const SelfContactPair& pair)
  { bound = PairStepBound(pair, from, *end, bound); };
  {
    // A move that stays within the kept pairs' margin: a pair that touches on it is one of
    // them (both its primitives moved at most the margin from where they were found).
    std::lock_guard<std::mutex> guard(Cache->Lock);
    if (NearCache(from) && NearCache(to))
    {
      for (const SelfContactPair& pair : Cache->Pairs)
      {
        advance(pair);
      }
      return bound;
    }
  }
  // A long step (a whole jaw swept across the mouth) makes the swept boxes of a part overlap
  // all of each other: past a budget of overlapping boxes, the step is halved and its bound
  // taken (the line search then starts from that fraction), so that the cost stays linear.
  const std::int64_t budget = SweptBudget();
  Points shorter;
  double scale = 1.0;
  for (int halving = 0; halving < 40; ++halving)
  {
    bound = 1.0;
    if (ForEachCandidateSwept(
          from, *end, [&] { return bound; }, advance, budget))
    {
      return scale * bound;
    }
    scale *= 0.5;
    shorter = from + scale * (to - from);
    end = &shorter;
  }
  return 0.0;
}

double SelfContactBarrier::WholeStepBound(const Points& from, const Points& to) const
{
  // In pieces one after the other, each within the budget (a piece past it is halved), from
  // where the last one ended; a piece that does not fit at MinMovePiece of the move ends the
  // way there.
  const std::int64_t budget = SweptBudget();
  double a = 0.0, length = 1.0;
  Points start = from, end;
  while (a < 1.0)
  {
    const double b = std::min(1.0, a + length);
    end = from + b * (to - from);
    double bound = 1.0;
    const bool complete = ForEachCandidateSwept(
      start, end, [&] { return bound; },
      [&](const SelfContactPair& pair) { bound = PairStepBound(pair, start, end, bound); }, budget);
    if (!complete)
    {
      if (length <= MinMovePiece)
      {
        return a;
      }
      length *= 0.5;
      continue;
    }
    if (bound < 1.0)
    {
      return a + bound * (b - a);
    }
    a = b;
    start.swap(end);
  }
  return 1.0;
}

std::vector<SelfContactPair> SelfContactBarrier::ActivePairs(const Points& points) const
{
  std::vector<SelfContactPair> pairs;
  ForEachCandidate(
    points,
    [&](const SelfContactPair& pair, const Quad&, const Case&, double squared, double reach)
    {
      if (squared < reach * reach)
      {
        pairs.push_back(pair);
        pairs.back().Distance = std::sqrt(std::max(squared, 0.0));
      }
    },
    false);
  return pairs;
}

std::vector<int> SelfContactBarrier::HeldPoints(const Points& points) const
{
  return HeldPoints(ActivePairs(points), static_cast<int>(points.rows()));
}

std::vector<int> SelfContactBarrier::HeldPoints(
  const std::vector<SelfContactPair>& active, int pointCount)
{
  std::vector<int> held(pointCount, 0);
  for (const SelfContactPair& pair : active)
  {
    for (int id : pair.Points)
    {
      held[id] = 1;
    }
  }
  return held;
}

double SelfContactBarrier::SmallestDistance(const Points& points) const
{
  double smallest = Dhat;
  ForEachCandidate(
    points,
    [&](const SelfContactPair&, const Quad&, const Case&, double squared, double reach)
    {
      if (squared < reach * reach)
      {
        smallest = std::min(smallest, std::sqrt(std::max(squared, 0.0)));
      }
    },
    false);
  return smallest;
}

} // namespace springblend
