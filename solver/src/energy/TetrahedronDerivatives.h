// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: a tet's volume and its first and second derivatives in its corners, for
// the terms of the energy that act on tet volumes (the volume term, the inversion barrier).
#pragma once

#include "springblend/Types.h"
#include "springblend/energy/EnergyTerm.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace springblend
{

/// [v]_x, the matrix of v x .
inline Eigen::Matrix3d Cross(const Eigen::Vector3d& v)
{
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// The corners of tet t and the edges from its first corner; the volume
/// V = (b - a) . ((c - a) x (d - a)) / 6 and its derivatives.
struct Tet
{
  Tet(const Points& points, const Tetrahedra& tets, Eigen::Index t)
  {
    for (int c = 0; c < 4; ++c)
    {
      Ids[c] = tets(t, c);
    }
    const Eigen::Vector3d a = points.row(Ids[0]).transpose();
    for (int e = 0; e < 3; ++e)
    {
      Edges[e] = points.row(Ids[e + 1]).transpose() - a;
    }
  }

  double Volume() const { return Edges[0].dot(Edges[1].cross(Edges[2])) / 6.0; }

  /// dV / dx of the four corners.
  std::array<Eigen::Vector3d, 4> Gradient() const
  {
    std::array<Eigen::Vector3d, 4> g;
    g[1] = Edges[1].cross(Edges[2]) / 6.0;
    g[2] = Edges[2].cross(Edges[0]) / 6.0;
    g[3] = Edges[0].cross(Edges[1]) / 6.0;
    g[0] = -(g[1] + g[2] + g[3]);
    return g;
  }

  /// d^2 V / dx_a dx_b for the six corner pairs a > b, in the order (1,0), (2,0), (2,1),
  /// (3,0), (3,1), (3,2) (V is linear in each corner: the diagonal blocks are 0). With
  /// C_m = [e_m]_x / 6 for the edges e_m = x_{m+1} - x_0, d^2 V / de_k de_l is +-C_m for
  /// (k, l, m) a permutation; a corner block is the sum over the edges it moves.
  std::array<Eigen::Matrix3d, 6> SecondDerivatives() const
  {
    const Eigen::Matrix3d c0 = Cross(Edges[0]) / 6.0;
    const Eigen::Matrix3d c1 = Cross(Edges[1]) / 6.0;
    const Eigen::Matrix3d c2 = Cross(Edges[2]) / 6.0;
    return { c2 - c1, c0 - c2, c2, c1 - c0, -c1, c0 };
  }

  std::array<int, 4> Ids;
  std::array<Eigen::Vector3d, 3> Edges;
};

/// The Hessian blocks of an energy f(V) of tet `t`'s volume into `add`: f''(V) grad V grad V^T
/// plus, unless `project` (then the positive semi-definite Gauss-Newton part alone, for
/// f'' >= 0), f'(V) times the second derivative of the volume.
void AddVolumeFunctionHessian(
  const Tet& tet, Eigen::Index t, double slope, double curvature, bool project, HessianSink& add);

/// Per tet, the volume of the regular tet whose edge is the tet's mean edge length in `points`:
/// its size, whatever its shape (a sliver's volume is near 0, its size is not).
Eigen::VectorXd RegularTetrahedronVolumes(const Tetrahedra& tets, const Points& points);

} // namespace springblend
