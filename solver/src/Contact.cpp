#include "springblend/Contact.h"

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

void ContactPenalty::Penetrations(const Points& points, Eigen::VectorXd& depth, Points& normals) const
{
  depth = Eigen::VectorXd::Zero(NumberOfPoints);
  normals = Points::Zero(NumberOfPoints, 3);
  for (int p = 0; p < NumberOfPoints; ++p)
  {
    const Eigen::Vector3d x = points.row(p).transpose();
    for (const ObstacleField* obstacle : Obstacles)
    {
      Eigen::Vector3d normal;
      const double phi = obstacle->SignedDistance(x, normal);
      if (-phi > depth[p])
      {
        depth[p] = -phi;
        normals.row(p) = normal.transpose();
      }
    }
  }
}

} // namespace springblend
