// SPDX-License-Identifier: BSD-3-Clause
#include "springblend/energy/Contact.h"

#include <algorithm>

namespace springblend
{

double ContactPenalty::PointEnergy(double d) const
{
  if (Smoothing <= 0.0)
  {
    return Stiffness * d * d * d / 3.0;
  }
  if (d <= Smoothing)
  {
    return Stiffness * d * d * d / (6.0 * Smoothing);
  }
  return Stiffness * (0.5 * d * d - 0.5 * Smoothing * d + Smoothing * Smoothing / 6.0);
}

double ContactPenalty::Force(double d) const
{
  if (Smoothing <= 0.0)
  {
    return Stiffness * d * d;
  }
  if (d <= Smoothing)
  {
    return Stiffness * d * d / (2.0 * Smoothing);
  }
  return Stiffness * (d - 0.5 * Smoothing);
}

double ContactPenalty::Curvature(double d) const
{
  if (Smoothing <= 0.0)
  {
    return 2.0 * Stiffness * d;
  }
  return Stiffness * std::min(d / Smoothing, 1.0);
}

void ContactPenalty::ForEachPenetration(const Points& points,
  const std::function<void(int point, double depth, const Eigen::Vector3d& normal)>& visit) const
{
  for (int p = 0; p < NumberOfPoints; ++p)
  {
    const Eigen::Vector3d x = points.row(p).transpose();
    for (const ObstacleField* obstacle : Obstacles)
    {
      Eigen::Vector3d normal;
      const double phi = obstacle->SignedDistance(x, normal);
      if (phi < 0.0)
      {
        visit(p, -phi, normal);
      }
    }
  }
}

double ContactPenalty::Energy(const Points& points, Eigen::VectorXd* gradient) const
{
  double energy = 0.0;
  ForEachPenetration(points,
    [&](int p, double depth, const Eigen::Vector3d& normal)
    {
      energy += PointEnergy(depth);
      if (gradient)
      {
        gradient->segment<3>(3 * p) -= Force(depth) * normal;
      }
    });
  return energy;
}

void ContactPenalty::AddHessian(const Points& points, bool, HessianSink& add) const
{
  ForEachPenetration(points,
    [&](int p, double depth, const Eigen::Vector3d& normal)
    { add.Add(p, p, Curvature(depth) * normal * normal.transpose()); });
}

Eigen::VectorXd ContactPenalty::Penetrations(const Points& points) const
{
  Eigen::VectorXd deepest = Eigen::VectorXd::Zero(NumberOfPoints);
  ForEachPenetration(points,
    [&](int p, double depth, const Eigen::Vector3d&) { deepest[p] = std::max(deepest[p], depth); });
  return deepest;
}

} // namespace springblend
