#include "springblend/Contact.h"

#include <algorithm>

namespace springblend
{

double ContactPenalty::Energy(const Points& points, Eigen::VectorXd* gradient) const
{
  double energy = 0.0;
  for (int p = 0; p < NumberOfPoints; ++p)
  {
    const Eigen::Vector3d x = points.row(p).transpose();
    for (const ObstacleField* obstacle : Obstacles)
    {
      Eigen::Vector3d normal;
      const double phi = obstacle->SignedDistance(x, normal);
      if (phi < 0.0)
      {
        energy += Stiffness * (-phi * phi * phi) / 3.0;
        if (gradient)
        {
          gradient->segment<3>(3 * p) -= Stiffness * phi * phi * normal;
        }
      }
    }
  }
  return energy;
}

Eigen::VectorXd ContactPenalty::Penetrations(const Points& points) const
{
  Eigen::VectorXd depth = Eigen::VectorXd::Zero(NumberOfPoints);
  for (int p = 0; p < NumberOfPoints; ++p)
  {
    const Eigen::Vector3d x = points.row(p).transpose();
    for (const ObstacleField* obstacle : Obstacles)
    {
      Eigen::Vector3d normal;
      depth[p] = std::max(depth[p], -obstacle->SignedDistance(x, normal));
    }
  }
  return depth;
}

} // namespace springblend
