// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: obstacles and the one-sided contact penalty.
//
// An obstacle is a signed distance field, negative inside. The contact energy is a sum over
// the surface points of a function e(d) of the depth d = max(0, -phi(x_i)): cubic,
// kappa d^3 / (6 s), up to the smoothing depth s, quadratic (force kappa (d - s/2)) beyond.
// It pushes points that are inside out along the field's gradient and never pulls (it is zero
// outside), so a point the equilibrium pulls away is released by itself. It is twice
// continuously differentiable (a quadratic penalty is not: its Hessian jumps where a point
// enters contact, and Newton then stalled on the finger), so the solve stays a smooth energy
// minimization with a sound line search. Beyond s its curvature is kappa: a purely cubic
// penalty (s = 0: kappa d^3 / 3) has a curvature that vanishes with the depth, and Newton
// then converges only linearly (by 1/2 per iteration) for the points it holds lightly.
// kappa is raised until no point is deeper than the contact tolerance (penalty continuation).
// docs/method.md, section 7, gives the formulas and the continuation schedule.
#pragma once

#include "springblend/Types.h"
#include "springblend/energy/EnergyTerm.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace springblend
{

/// A signed distance field, negative inside the obstacle.
class ObstacleField
{
public:
  virtual ~ObstacleField() = default;
  /// The signed distance at `point` (or a first-order approximation of it) and its gradient
  /// (the outward normal where the field is a true distance).
  virtual double SignedDistance(const Eigen::Vector3d& point, Eigen::Vector3d& gradient) const = 0;
};

/// The contact term of the equilibrium.
struct ContactPenalty : public EnergyTerm
{
  std::vector<const ObstacleField*> Obstacles;
  double Stiffness = 0.0; ///< kappa (force per depth beyond the smoothing depth)
  double Smoothing = 0.0; ///< s, a length; 0: the purely cubic kappa d^3 / 3
  int NumberOfPoints = 0; ///< the first points (the surface) take part

  /// e(d), its derivative (the push) and second derivative at depth d >= 0.
  double PointEnergy(double depth) const;
  double Force(double depth) const;
  double Curvature(double depth) const;

  /// Calls `visit(point, depth, normal)` for each of the first NumberOfPoints points inside an
  /// obstacle (depth = -phi > 0), once per obstacle that holds it.
  void ForEachPenetration(const Points& points,
    const std::function<void(int point, double depth, const Eigen::Vector3d& normal)>& visit) const;

  /// Energy of the term at `points`; adds its gradient to `gradient` (3#P) when given.
  double Energy(const Points& points, Eigen::VectorXd* gradient) const override;

  /// The term's Hessian at `points`: one diagonal block per penetrating point and obstacle,
  /// the Gauss-Newton block e''(d) n n^T (the obstacle's curvature is left out, which keeps it
  /// positive semi-definite, so `project` changes nothing).
  void AddHessian(const Points& points, bool project, HessianSink& add) const override;
  /// An obstacle holds the shape where it is: not blind to rigid motion.
  bool IsRigidlyInvariant() const override { return false; }
  double CurvatureScale() const override { return Stiffness; }

  /// Per point, the deepest penetration over the obstacles (0 where the point is outside
  /// every obstacle).
  Eigen::VectorXd Penetrations(const Points& points) const;
};

} // namespace springblend
