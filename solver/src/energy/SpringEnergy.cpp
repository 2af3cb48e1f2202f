// SPDX-License-Identifier: BSD-3-Clause
#include "springblend/energy/SpringEnergy.h"

#include "energy/SumOnThreads.h"

#include <algorithm>

namespace springblend
{

double SpringEnergy(const SpringNetwork& network, const Eigen::VectorXd& restLengths,
  const Points& points, Eigen::VectorXd* gradient)
{
  if (gradient)
  {
    gradient->setZero(3 * points.rows());
  }
  return SumOnThreads(network.Ends.rows(), gradient,
    [&](Eigen::Index s, Eigen::VectorXd* g)
    {
      const int i = network.Ends(s, 0);
      const int j = network.Ends(s, 1);
      const Eigen::Vector3d d = points.row(i) - points.row(j);
      const double length = d.norm();
      const double stretch = length - restLengths[s];
      const double k = network.Stiffness[s];
      if (g && length > 0.0)
      {
        const Eigen::Vector3d force = (k * stretch / length) * d;
        g->segment<3>(3 * i) += force;
        g->segment<3>(3 * j) -= force;
      }
      return 0.5 * k * stretch * stretch;
    });
}

Eigen::Matrix3d SpringHessianBlock(
  const Eigen::Vector3d& d, double restLength, double stiffness, bool project)
{
  const double length = std::max(d.norm(), 1e-300);
  const Eigen::Vector3d u = d / length;
  double c = 1.0 - restLength / length;
  if (project)
  {
    c = std::max(c, 0.0);
  }
  const Eigen::Matrix3d uu = u * u.transpose();
  return stiffness * (uu + c * (Eigen::Matrix3d::Identity() - uu));
}

} // namespace springblend
