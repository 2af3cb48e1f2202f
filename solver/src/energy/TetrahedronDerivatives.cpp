// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: tet sizes for the volume terms.
#include "energy/TetrahedronDerivatives.h"

#include <cmath>

namespace springblend
{

void AddVolumeFunctionHessian(
  const Tet& tet, Eigen::Index t, double slope, double curvature, bool project, HessianSink& add)
{
  const std::array<Eigen::Vector3d, 4> g = tet.Gradient();
  std::array<Eigen::Vector3d, 4> scaled;
  for (int i = 0; i < 4; ++i)
  {
    scaled[i] = curvature * g[i];
  }
  std::array<Eigen::Matrix3d, 10> blocks;
  for (int i = 0, b = 0; i < 4; ++i)
  {
    for (int j = 0; j <= i; ++j, ++b)
    {
      blocks[b].noalias() = scaled[i] * g[j].transpose();
    }
  }
  if (!project)
  {
    // d^2 V / dx_i dx_j in the pair order (1,0), (2,0), (2,1), (3,0), (3,1), (3,2): the block
    // indices 1, 3, 4, 6, 7, 8.
    const std::array<Eigen::Matrix3d, 6> second = tet.SecondDerivatives();
    constexpr int Pairs[6] = { 1, 3, 4, 6, 7, 8 };
    for (int p = 0; p < 6; ++p)
    {
      blocks[Pairs[p]] += slope * second[p];
    }
  }
  add.AddTetBlocks(t, blocks);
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
