// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the six linearized rigid motions and their removal from a step.
#include "geometry/RigidMotion.h"

#include <Eigen/Dense>

namespace springblend
{

void RemoveRigidMotion(const Points& x, Eigen::VectorXd& step)
{
  if (x.rows() < 3)
  {
    return;
  }
  const Eigen::RowVector3d center = x.colwise().mean();
  auto modes = [&](Eigen::Index p)
  {
    const Eigen::Vector3d r = (x.row(p) - center).transpose();
    Eigen::Matrix<double, 3, 6> m;
    m.leftCols<3>().setIdentity();
    // Columns 3..5: e_k x r.
    m.col(3) << 0.0, -r.z(), r.y();
    m.col(4) << r.z(), 0.0, -r.x();
    m.col(5) << -r.y(), r.x(), 0.0;
    return m;
  };
  Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> projection = Eigen::Matrix<double, 6, 1>::Zero();
  for (Eigen::Index p = 0; p < x.rows(); ++p)
  {
    const Eigen::Matrix<double, 3, 6> m = modes(p);
    gram.noalias() += m.transpose() * m;
    projection.noalias() += m.transpose() * step.segment<3>(3 * p);
  }
  const Eigen::Matrix<double, 6, 1> a = gram.completeOrthogonalDecomposition().solve(projection);
  for (Eigen::Index p = 0; p < x.rows(); ++p)
  {
    step.segment<3>(3 * p) -= modes(p) * a;
  }
}

} // namespace springblend
