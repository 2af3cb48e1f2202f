// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: self-contact of the surface, a barrier between the surface's points and
// triangles and between its edges that keeps parts of the surface that are not neighbours on
// the rest surface from passing through each other.
//
// For every pair (point p, triangle T) and (edge e, edge f) that is not excluded, with
// distance d below the contact distance dhat, the energy gains IPC's clamped log barrier
// (Li et al. 2020)
//
//     kappa b(d),  b(d) = -(d - dhat)^2 log(d / dhat)  for 0 < d < dhat, 0 beyond,
//
// (edge pairs times IPC's mollifier of nearly parallel edges): zero, with two derivatives, at
// and beyond dhat, so a blend whose surface comes nowhere near itself is not changed at all;
// infinite at d = 0, so a line search that never increases the energy never lets a pair touch
// at an iterate, and StepBound (a conservative advance by distances, as IPC's additive CCD)
// keeps pairs from passing through each other between two iterates. Excluded are the pairs
// that are neighbours on the rest surface: a point within `ExcludedRings` edges of a corner of
// the triangle (or of an end of the other edge), or within `ExcludedDistance` contact
// distances of one along the rest surface's edges by a way at most 1.5 times the straight
// distance (one sheet, no fold between them; where triangles are small against dhat,
// parts of one smooth sheet several edges apart are closer than dhat: on the ICT face's lips
// and eyelids 117,000 of 117,400 kept pairs were such). A pair that is closer than 2 dhat in one of
// the shapes (parts that nearly touch in the source or a target: closed lips) gets the reach
// half its smallest distance in the shapes instead of dhat, so the barrier is zero at every
// shape (as the inversion barrier's reach is), and a pair at zero distance in a shape is left
// out. Where the shapes themselves cross (lips modelled through each other at the corners of a
// mouth), pairs between two triangles of that region (the crossing triangles and those that
// share a corner with them) are left out too: a blend may cross where its shapes do, and only
// there. docs/method.md, section 7, gives the formulas.
//
// The broad phase (a box tree over the triangles) is the cost of an evaluation, and a solve
// evaluates at points that move little: the pairs closer than 2 dhat at one configuration are
// kept, and while no surface point has moved more than dhat / 2 from it they hold every pair
// closer than dhat (and every pair that can touch on a step that stays that close), so the
// evaluations there visit only them. Pairs are visited in a fixed order (by their key), so an
// evaluation does not depend on where the kept list was made.
#pragma once

#include "springblend/Types.h"
#include "springblend/energy/EnergyTerm.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace springblend
{

/// The self-contact of a blend (SpringBlender::SetSelfContact).
struct SelfContactOptions
{
  /// Whether the blend's surface is kept from passing through itself.
  bool Enabled = true;
  /// The contact distance dhat as a fraction of the source surface's bounding-box diagonal
  /// (> 0): parts closer than this push each other apart.
  double Distance = 0.002;
  /// Pairs within this many surface edges of each other on the rest surface are neighbours,
  /// never in contact (>= 1).
  int ExcludedRings = 2;
  /// ... and so are pairs within this many contact distances of each other along the rest
  /// surface's edges (>= 0), by a way at most 1.5 times their straight distance: where the
  /// triangles are small against the contact distance (lips, eyelids), parts of one smooth
  /// sheet more than two edges apart are closer than it. Across a fold (closed lips) the way
  /// is longer, and such pairs stay.
  double ExcludedDistance = 4.0;
  /// The barrier stiffness kappa in units of (largest spring stiffness x mean rest length) /
  /// dhat: the push of a fully compressed average spring at about half the contact distance.
  double Stiffness = 1.0;
};

/// One pair of the barrier: a point and a triangle, or two edges (4 network point ids).
struct SelfContactPair
{
  bool EdgeEdge = false;
  std::array<int, 4> Points = { 0, 0, 0, 0 }; ///< p, a, b, c or e0, e1, f0, f1
  int First = 0, Second = 0;                  ///< point and triangle, or the two edge ids
  double Distance = 0.0;                      ///< between the primitives, where found
};

class SelfContactBarrier : public EnergyTerm
{
public:
  /// Over `triangles` (#F by 3 network point ids: the surface), with the `shapes` (#P by 3
  /// each, source first: the rest surface, and the shapes at which the barrier must be zero),
  /// the absolute contact distance `distance` > 0 and the barrier stiffness `stiffness` > 0.
  /// Throws Error on a non-positive distance or stiffness.
  SelfContactBarrier(const Triangles& triangles, const std::vector<Points>& shapes, double distance,
    double stiffness, int excludedRings = 2, double excludedDistance = 0.0);

  double Energy(const Points& points, Eigen::VectorXd* gradient) const override;
  /// Per pair the exact 12 x 12 Hessian of kappa b(d) (with `project`: its eigenvalues clamped
  /// at zero, IPC's projection); blocks between a point and a triangle's corners go to the
  /// assembly's separately stored part, as springs do not couple them.
  void AddHessian(const Points& points, bool project, HessianSink& add) const override;
  bool IsRigidlyInvariant() const override { return true; }
  double CurvatureScale() const override { return Stiffness; }
  bool IsLocal() const override { return true; }
  /// The largest t in (0, 1] such that no pair reaches zero distance on the straight move
  /// from + t (to - from): per pair, advances of 0.9 d / (the largest relative move of its
  /// points, the pair's mean move taken out) until its distance is below a tenth of the
  /// start's (additive CCD, Li et al. 2021; at most 64 advances, then the bound so far).
  double StepBound(const Points& from, const Points& to) const override;

  /// As StepBound, but over the whole of a long move (the start of a self-contact solve
  /// toward the free blend, where whole limbs move): where the boxes swept by the move
  /// overlap past StepBound's budget, it goes on in pieces one after the other (StepBound
  /// takes its first piece that fits and stops there, for a line search). Ends where a piece
  /// of MinMovePiece of the move does not fit either.
  double WholeStepBound(const Points& from, const Points& to) const;
  /// WholeStepBound's smallest piece: two sheets closing face to face bring all their pairs
  /// into the budget near their contact, where halving pieces would end arbitrarily near it.
  static constexpr double MinMovePiece = 0.125;

  /// The pairs closer than the contact distance at `points` (not excluded).
  std::vector<SelfContactPair> ActivePairs(const Points& points) const;
  /// Per network point (#P), 1 where an active pair holds it (its point, the triangle's
  /// corners, the edges' ends).
  std::vector<int> HeldPoints(const Points& points) const;
  static std::vector<int> HeldPoints(const std::vector<SelfContactPair>& active, int pointCount);
  /// The smallest distance over the pairs closer than the contact distance (the contact
  /// distance when there is none).
  double SmallestDistance(const Points& points) const;

  /// Of the intersecting triangle pairs `crossing` (SelfIntersectingTrianglePairs of a
  /// blend), how many lie outside where the shapes themselves cross: the blend's own.
  int CountOwnIntersections(const std::vector<std::pair<int, int>>& crossing) const;
  /// The triangles of the region where the shapes cross (0: they are free of
  /// self-intersections).
  int ShapeCrossingTriangles() const { return CrossingTriangles; }

  double Distance() const { return Dhat; }
  /// kappa.
  double Stiffness = 1.0;

private:
  /// Calls `visit(pair, points, case, squared distance, reach)` for the pairs not excluded
  /// that are closer than dhat at `points` (reach: the pair's own), from the kept pairs
  /// (searched anew where they are too far; without `keep`, a search at dhat that keeps
  /// nothing instead).
  template <class Visit>
  void ForEachCandidate(const Points& points, Visit&& visit, bool keep = true) const;
  /// The overlapping swept boxes a StepBound (or a piece of WholeStepBound's way) may visit:
  /// 64 per triangle and a few thousand, so that a step's cost stays linear.
  std::int64_t SweptBudget() const { return 64 * static_cast<std::int64_t>(Tris.rows()) + 4096; }
  /// The pairs whose triangles' boxes swept from `from` to `to` overlap and that can come to
  /// zero distance before t = reachable(); false (and not all visited) where more than
  /// `budget` pairs of boxes overlap.
  template <class Reachable, class Visit>
  bool ForEachCandidateSwept(const Points& from, const Points& to, Reachable reachable,
    Visit&& visit, std::int64_t budget) const;
  /// Calls `visit(thread, ...)` as ForEachCandidate for the pairs closer than `reach` (passed
  /// on: the pair's own, at most `reach`), by the box tree, every time, on `threads` OpenMP
  /// threads (`thread` the OpenMP thread's number; each thread's calls one after the other).
  template <class Visit>
  void ForEachCandidateByTree(const Points& points, double reach, Visit&& visit, int threads) const;
  /// The threads a search over the surface's triangles takes
  /// (BoundingVolumeHierarchy::ThreadsFor).
  int SearchThreads() const;
  template <class Visit>
  void Generate(int f, int g, Visit& visit) const;
  /// The kept pairs (Cache), made anew at `points` unless they were made within
  /// CacheMargin() of them; the caller holds the cache's lock.
  void UpdateCache(const Points& points) const;
  /// Whether every surface point of `points` is within CacheMargin() of the kept pairs'
  /// configuration.
  bool NearCache(const Points& points) const;
  double CacheMargin() const { return 0.5 * Dhat; }
  bool WithinRings(int a, int b) const;
  /// StepBound of one pair: the largest t below `bound` its additive CCD allows (`bound` where
  /// it cannot come near zero distance before it).
  double PairStepBound(
    const SelfContactPair& pair, const Points& from, const Points& to, double bound) const;

  Triangles Tris;
  Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> Edges;
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> TriangleEdges; ///< per triangle
  std::vector<int> PointOwner;         ///< the first triangle at each point (-1: none)
  std::vector<int> EdgeOwner;          ///< the first triangle at each edge
  std::vector<std::vector<int>> Rings; ///< per point, the sorted points within the rings
  /// The shapes at which the barrier is zero (source first).
  std::vector<Points> Shapes;
  /// dhat, or half the pair's smallest distance in the shapes where that is less (0: at zero
  /// distance in a shape, left out).
  double PairReach(const SelfContactPair& pair) const;
  /// kappa dhat / reach: a pair of a shorter reach pushes as hard at the same fraction of it
  /// (the barrier's force grows with its reach: b(r u) = r^2 b_1(u)), so that parts that
  /// nearly touch in a shape (closed lips) are held apart at a fraction of their gap there,
  /// not at an exponentially small distance.
  double PairStiffness(double reach) const { return Stiffness * Dhat / reach; }
  Eigen::VectorXd EdgeMollifierEps; ///< per edge, 1e-3 x its rest length^2
  double Dhat = 0.0;
  int PointCount = 0;
  int RingCount = 2;
  std::vector<int> SurfacePoints; ///< the points of the triangles
  /// Per triangle, 1 in the region where a shape crosses itself: a triangle of a crossing
  /// pair there, or one sharing a corner with such.
  std::vector<char> ShapesCross;
  int CrossingTriangles = 0;

  /// The pairs closer than dhat + 2 CacheMargin() at Anchor, with their reach, by key.
  struct CandidateCache
  {
    std::mutex Lock;
    bool Valid = false;
    Points Anchor;
    std::vector<SelfContactPair> Pairs;
    std::vector<double> Reach;
  };
  std::unique_ptr<CandidateCache> Cache;
};

} // namespace springblend
