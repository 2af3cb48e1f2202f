// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the clamped log barrier on tet volumes.
#include "energy/InversionBarrier.h"

#include "energy/TetrahedronDerivatives.h"

#include <cmath>
#include <limits>

namespace springblend
{

namespace
{

/// phi(s) = -(s - h)^2 log(s / h) and its first two derivatives, for 0 < s < h.
struct Barrier
{
  double Value, Slope, Curvature;
  Barrier(double s, double h)
  {
    const double d = s - h;
    const double l = std::log(s / h);
    Value = -d * d * l;
    Slope = -2.0 * d * l - d * d / s;
    Curvature = -2.0 * l - 4.0 * d / s + d * d / (s * s);
  }
};

} // namespace

InversionBarrier::InversionBarrier(const Tetrahedra& tets, std::vector<bool> guarded,
  Eigen::VectorXd sizes, Eigen::VectorXd reaches, double stiffness)
  : Tets(tets)
  , Guarded(std::move(guarded))
  , Sizes(std::move(sizes))
  , Reaches(std::move(reaches))
  , Stiffness(stiffness)
{
}

double InversionBarrier::Energy(const Points& points, Eigen::VectorXd* gradient) const
{
  double energy = 0.0;
  for (Eigen::Index t = 0; t < Tets.rows(); ++t)
  {
    if (!Guarded[t])
    {
      continue;
    }
    const Tet tet(points, Tets, t);
    const double s = tet.Volume() / Sizes[t];
    if (!(s > 0.0))
    {
      return std::numeric_limits<double>::infinity();
    }
    if (s >= Reaches[t])
    {
      continue;
    }
    const Barrier phi(s, Reaches[t]);
    const double scale = Stiffness * std::pow(Sizes[t], 2.0 / 3.0);
    energy += scale * phi.Value;
    if (gradient)
    {
      const std::array<Eigen::Vector3d, 4> g = tet.Gradient();
      for (int c = 0; c < 4; ++c)
      {
        gradient->segment<3>(3 * tet.Ids[c]) += (scale * phi.Slope / Sizes[t]) * g[c];
      }
    }
  }
  return energy;
}

void InversionBarrier::AddHessian(const Points& points, bool project, HessianSink& add) const
{
  for (Eigen::Index t = 0; t < Tets.rows(); ++t)
  {
    if (!Guarded[t])
    {
      continue;
    }
    const Tet tet(points, Tets, t);
    const double s = tet.Volume() / Sizes[t];
    if (!(s > 0.0) || s >= Reaches[t])
    {
      continue;
    }
    const Barrier phi(s, Reaches[t]);
    const double scale = Stiffness * std::pow(Sizes[t], 2.0 / 3.0);
    // f(V) = scale phi(V / U): f' = scale phi' / U, f'' = scale phi'' / U^2.
    AddVolumeFunctionHessian(tet, t, scale * phi.Slope / Sizes[t],
      scale * phi.Curvature / (Sizes[t] * Sizes[t]), project, add);
  }
}

} // namespace springblend
