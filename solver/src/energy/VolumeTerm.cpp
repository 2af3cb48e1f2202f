// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the volume term's energy, gradient and Hessian.
#include "springblend/energy/VolumeTerm.h"

#include "energy/SumOnThreads.h"
#include "energy/TetrahedronDerivatives.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>

namespace springblend
{

VolumeTerm::VolumeTerm(
  const Tetrahedra& tets, Eigen::VectorXd restVolumes, const Points& source, double stiffness)
  : Tets(tets)
  , RestVolumes(std::move(restVolumes))
  , Stiffness(stiffness)
{
  const Eigen::VectorXd regular = RegularTetrahedronVolumes(Tets, source);
  Weights.resize(Tets.rows());
  for (Eigen::Index t = 0; t < Tets.rows(); ++t)
  {
    // A tet without a positive rest volume is left to the springs.
    Weights[t] =
      regular[t] > 0.0 && RestVolumes[t] > 0.0 ? Stiffness * std::pow(regular[t], -4.0 / 3.0) : 0.0;
  }
}

double VolumeTerm::Energy(const Points& points, Eigen::VectorXd* gradient) const
{
  return SumOnThreads(Tets.rows(), gradient,
    [&](Eigen::Index t, Eigen::VectorXd* g)
    {
      const Tet tet(points, Tets, t);
      const double excess = tet.Volume() - RestVolumes[t];
      if (g)
      {
        const std::array<Eigen::Vector3d, 4> corners = tet.Gradient();
        for (int c = 0; c < 4; ++c)
        {
          g->segment<3>(3 * tet.Ids[c]) += Weights[t] * excess * corners[c];
        }
      }
      return 0.5 * Weights[t] * excess * excess;
    });
}

void VolumeTerm::AddHessian(const Points& points, bool project, HessianSink& add) const
{
  for (Eigen::Index t = 0; t < Tets.rows(); ++t)
  {
    const Tet tet(points, Tets, t);
    // f(V) = 1/2 w (V - V*)^2: f' = w (V - V*), f'' = w.
    AddVolumeFunctionHessian(
      tet, t, Weights[t] * (tet.Volume() - RestVolumes[t]), Weights[t], project, add);
  }
}

void VolumeTerm::Stiffen(const std::vector<bool>& tets, double factor)
{
  for (Eigen::Index t = 0; t < Tets.rows(); ++t)
  {
    if (tets[t])
    {
      Weights[t] *= factor;
    }
  }
}

} // namespace springblend
