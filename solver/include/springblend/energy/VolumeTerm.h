// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the volume term, which pulls every tet's volume to its interpolated rest
// volume (docs/method.md, "Volume term").
//
// E_V(x) = sum_t 1/2 k_V (V_t(x) - V*_t)^2 / U_t^(4/3), with V*_t = sum_k w_k V_t,k the blend
// of the tet's volumes in the shapes and U_t the volume of the regular tet whose edge is the
// tet's mean edge length in the source. For a well-shaped tet U_t ~ V*_t and the term is
// 1/2 k_V (V*_t)^(2/3) (V_t / V*_t - 1)^2: a length squared like a spring's energy, so k_V is a
// stiffness of the same kind as the springs' and the term's weight does not depend on the
// size of the shape or of its tets; a flat sliver (V*_t << U_t) is not given a huge weight. It
// is smooth, rigidly invariant and zero at the rest volumes; its Hessian is the Gauss-Newton
// part w_t grad V grad V^T (positive semi-definite: the projected Hessian) plus w_t (V - V*)
// times the second derivative of the volume, whose blocks couple the tet's corners, which are
// tet edges and so springs of the network.
#pragma once

#include "springblend/energy/EnergyTerm.h"

#include <Eigen/Core>

#include <vector>

namespace springblend
{

class VolumeTerm : public EnergyTerm
{
public:
  /// `tets`: #T by 4 corner ids (kept by reference); `restVolumes`: #T interpolated rest
  /// volumes V*_t (a tet whose V*_t is not positive is left out); `source`: the source's points
  /// (for U_t); `stiffness`: k_V >= 0.
  VolumeTerm(
    const Tetrahedra& tets, Eigen::VectorXd restVolumes, const Points& source, double stiffness);

  double Energy(const Points& points, Eigen::VectorXd* gradient) const override;
  void AddHessian(const Points& points, bool project, HessianSink& add) const override;
  bool IsRigidlyInvariant() const override { return true; }
  double CurvatureScale() const override { return this->Stiffness; }
  double ForceStiffness() const override { return this->Stiffness; }

  /// Multiplies the stiffness of the flagged tets (#T flags) by `factor` (the embedding's
  /// untangling: a tet left inverted is pulled back through zero volume harder).
  void Stiffen(const std::vector<bool>& tets, double factor);

private:
  const Tetrahedra& Tets;
  Eigen::VectorXd RestVolumes;
  Eigen::VectorXd Weights; ///< per tet w_t = k_V U_t^(-4/3)
  double Stiffness;
};

} // namespace springblend
