// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the area term, which pulls every surface triangle's area to its
// interpolated rest area (docs/method.md, "Area term").
//
// E_A(x) = sum_f 1/2 k_A (A_f(x) - A*_f)^2 / U_f, with A*_f = sum_k w_k A_f,k the blend of the
// triangle's areas in the shapes (the reference of the triangle area distortion metric) and
// U_f the area of the equilateral triangle whose edge is the triangle's mean edge length in
// the source. For a well-shaped triangle U_f ~ A*_f and the term is 1/2 k_A A*_f (A_f / A*_f -
// 1)^2: a length squared like a spring's energy, so k_A is a stiffness of the same kind as the
// springs' and does not depend on the size of the shape; a sliver is not given a huge weight.
// A triangle the blend shrinks below half its source area A_f,s (an extrapolation: the ICT
// face's jaw at weight 1.3 leaves some at 3 % of theirs) has U_f scaled by A*_f / (A_f,s / 2),
// down to 1 % of it: the term keeps it near the same relative error as the others instead of
// leaving it to springs that want it larger; one the blend grows beyond 1.5 times its source
// area has U_f = max(A_f,s, U_f / 2), so a growing sliver is held up to twice as firmly
// (docs/method.md, "Area term").
// Interpolated edge lengths give a triangle that shrinks or grows between the shapes an area
// below the interpolated area (Heron's area is not linear in the lengths): the springs alone
// leave the most compressed triangles several percent smaller than A*_f, the volume term pulls
// further (it keeps the tets behind them). The term is smooth, rigidly invariant and zero at
// the rest areas; its Hessian is the Gauss-Newton part w grad A grad A^T plus w (A - A*) times
// the second derivative of the area, whose blocks couple a triangle's corners (surface edges,
// so springs of the network).
#pragma once

#include "springblend/energy/EnergyTerm.h"

#include <Eigen/Core>

namespace springblend
{

class AreaTerm : public EnergyTerm
{
public:
  /// `triangles`: #F by 3 corner ids (kept by reference); `restAreas`: #F interpolated rest
  /// areas A*_f (a triangle whose A*_f is not positive is left out); `source`: the source's
  /// points (for U_f); `stiffness`: k_A >= 0.
  AreaTerm(
    const Triangles& triangles, Eigen::VectorXd restAreas, const Points& source, double stiffness);

  double Energy(const Points& points, Eigen::VectorXd* gradient) const override;
  void AddHessian(const Points& points, bool project, HessianSink& add) const override;
  bool IsRigidlyInvariant() const override { return true; }
  double CurvatureScale() const override { return this->Stiffness; }
  double ForceStiffness() const override { return this->Stiffness; }

private:
  const Triangles& Tris;
  Eigen::VectorXd RestAreas;
  Eigen::VectorXd Weights; ///< per triangle w_f = k_A / U_f
  double Stiffness;
};

} // namespace springblend
