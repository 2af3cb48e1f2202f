// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: rest lengths that carry the blended volumes and areas of a closed
// surface's network.
//
// Interpolated rest lengths r = sum_k w_k r_k (the paper's) give a tet that grows or shrinks
// between the shapes less volume than the blend of its volumes (a cube whose edge is 1 in one
// shape and 2 in the other has, at the mean edge, 3.375 for a mean volume of 4.5), and a
// surface triangle less area than the blend of its areas (Heron's area is not linear in the
// sides). The volume and area terms pull to the blends, V*_t and A*_f; the springs pull back.
// Here each tet's six rest lengths are scaled by (V*_t / V_t(r))^(1/3), V_t(r) the volume of the
// tet with those edge lengths (the Cayley-Menger determinant), and each surface triangle's three
// by (A*_f / A_f(r))^(1/2); an edge takes the geometric mean of its factors, a surface edge its
// triangles', any other its tets', and a bending spring the mean of the two triangles' or tets'
// it crosses between (a shape that only scales is then its scaled self at rest). The springs then
// want nearly the volumes and areas the terms want, and the terms have little left to pull against
// (docs/method.md, section 5).
#pragma once

#include "springblend/energy/SpringNetwork.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace springblend
{

class ConsistentRestLengths
{
public:
  /// The structure springs on every tet's and surface triangle's edges of `network`.
  explicit ConsistentRestLengths(const SpringNetwork& network);

  /// Scales the blended `restLengths` (#S) in place: tets by `volumes` (#T, V*_t; empty: none),
  /// surface triangles by `areas` (#F, A*_f; empty: none). A tet or triangle whose blended or
  /// length-given volume or area is not positive gives no factor; an edge without one keeps
  /// its length.
  void Apply(const Eigen::VectorXd& volumes, const Eigen::VectorXd& areas,
    Eigen::VectorXd& restLengths) const;

private:
  std::vector<std::array<int, 6>> TetEdges; ///< per tet, the springs on its edges (0-1 ... 2-3)
  std::vector<std::array<int, 3>>
    TriangleEdges; ///< per surface triangle, those opposite its corners
  /// The bending springs across the tets' shared faces and across the surface's edges: the
  /// spring, then the two tets or triangles on either side.
  std::vector<std::array<int, 3>> TetBending, TriangleBending;
};

} // namespace springblend
