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
// the triangle (or of an end of the other edge), and pairs closer than ExcludedRestDistance x
// dhat in the rest shape (parts that touch at rest). docs/method.md, section 7, gives the
// formulas.
#pragma once

#include "springblend/EnergyTerm.h"
#include "springblend/Types.h"

#include <Eigen/Core>

#include <cstdint>
#include <unordered_set>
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
  /// Pairs closer than this x dhat in the source are neighbours too (parts touching at rest).
  double ExcludedRestDistance = 2.0;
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
};

class SelfContactBarrier : public EnergyTerm
{
public:
  /// Over `triangles` (#F by 3 network point ids: the surface), with the rest shape `rest`
  /// (#P by 3, the network's source points) and the absolute contact distance `distance` > 0
  /// and barrier stiffness `stiffness` > 0. Throws Error on a non-positive distance.
  SelfContactBarrier(const Triangles& triangles, const Points& rest, double distance,
    double stiffness, int excludedRings = 2, double excludedRestDistance = 2.0);

  double Energy(const Points& points, Eigen::VectorXd* gradient) const override;
  /// Per pair the exact 12 x 12 Hessian of kappa b(d) (with `project`: its eigenvalues clamped
  /// at zero, IPC's projection); blocks between a point and a triangle's corners go to the
  /// assembly's separately stored part, as springs do not couple them.
  void AddHessian(const Points& points, bool project, HessianSink& add) const override;
  bool IsRigidlyInvariant() const override { return true; }
  double CurvatureScale() const override { return Stiffness; }
  /// The largest t in (0, 1] such that no pair reaches zero distance on the straight move
  /// from + t (to - from): per pair, advances of 0.9 d / (the largest relative move of its
  /// points) until its distance is below a tenth of the start's (additive CCD, Li et al. 2021).
  double StepBound(const Points& from, const Points& to) const override;

  /// The pairs closer than the contact distance at `points` (not excluded).
  std::vector<SelfContactPair> ActivePairs(const Points& points) const;
  /// Per network point (#P), 1 where an active pair holds it (its point, the triangle's
  /// corners, the edges' ends).
  std::vector<int> HeldPoints(const Points& points) const;
  /// The smallest distance over the pairs closer than the contact distance (the contact
  /// distance when there is none).
  double SmallestDistance(const Points& points) const;

  double Distance() const { return Dhat; }
  /// kappa.
  double Stiffness = 1.0;

private:
  /// Calls `visit(pair, squared distance)` for the pairs not excluded whose primitives' boxes
  /// come within `reach` at `points`.
  template <class Visit>
  void ForEachCandidate(const Points& points, double reach, Visit&& visit) const;
  template <class Visit>
  void ForEachCandidateSwept(const Points& from, const Points& to, Visit&& visit) const;
  template <class Visit>
  void Generate(int f, int g, Visit& visit) const;
  bool Excluded(const SelfContactPair& pair) const;
  bool WithinRings(int a, int b) const;

  Triangles Tris;
  Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> Edges;
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> TriangleEdges; ///< per triangle
  std::vector<int> PointOwner; ///< the first triangle at each point (-1: none)
  std::vector<int> EdgeOwner;  ///< the first triangle at each edge
  std::vector<std::vector<int>> Rings; ///< per point, the sorted points within the rings
  std::unordered_set<std::uint64_t> RestClose; ///< pair keys close in the rest shape
  Eigen::VectorXd EdgeMollifierEps;            ///< per edge, 1e-3 x its rest length^2
  double Dhat = 0.0;
  int PointCount = 0;
};

} // namespace springblend
