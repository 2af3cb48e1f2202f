// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: tet sizes for the volume terms.
#include "TetrahedronDerivatives.h"

#include <cmath>

namespace springblend
{

void AddVolumeFunctionHessian(
  const Tet& tet, Eigen::Index t, double slope, double curvature, bool project, HessianSink& add)
{
  const std::array<Eigen::Vector3d, 4> g = tet.Gradient();
  std::array<Eigen::Matrix3d, 6> second;
  if (!project)
  {
    second = tet.SecondDerivatives();
  }
  for (int i = 0, pair = 0; i < 4; ++i)
  {
    for (int j = 0; j <= i; ++j)
    {
      Eigen::Matrix3d block = curvature * g[i] * g[j].transpose();
      if (!project && i != j)
      {
        block += slope * second[pair++];
      }
      add.AddTetBlock(t, i, j, block);
    }
  }
}

Eigen::VectorXd RegularTetrahedronVolumes(const Tetrahedra& tets, const Points& points)
{
  Eigen::VectorXd volumes(tets.rows());
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
  {
    double edge = 0.0;
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        edge += (points.row(tets(t, a)) - points.row(tets(t, b))).norm() / 6.0;
      }
    }
    volumes[t] = edge * edge * edge / (6.0 * std::sqrt(2.0));
  }
  return volumes;
}

} // namespace springblend
