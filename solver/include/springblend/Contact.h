// SpringBlend solver: obstacles and the one-sided contact penalty.
//
// An obstacle is a signed distance field, negative inside. The contact energy is
// E_c(x) = sum_i kappa/3 max(0, -phi(x_i))^3 over the surface points: it pushes points that
// are inside out along the field's gradient with the force kappa phi^2 and never pulls (it is
// zero outside), so a point the equilibrium pulls away is released by itself. It is twice
// continuously differentiable (a quadratic penalty is not: its Hessian jumps where a point
// enters contact, and Newton then stalled on the finger), so the solve stays a smooth energy
// minimization with a sound line search; kappa is raised until no point is deeper than the
// contact tolerance (penalty continuation).
#pragma once

#include "springblend/Types.h"

#include <Eigen/Core>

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
struct ContactPenalty
{
  std::vector<const ObstacleField*> Obstacles;
  double Stiffness = 0.0;   ///< kappa (force per squared depth)
  int NumberOfPoints = 0;   ///< the first points (the surface) take part

  /// Energy of the term at `points`; adds its gradient to `gradient` (3#P) when given.
  double Energy(const Points& points, Eigen::VectorXd* gradient) const;

  /// Per point, the deepest penetration over the obstacles (0 where the point is outside
  /// every obstacle).
  Eigen::VectorXd Penetrations(const Points& points) const;
};

} // namespace springblend
