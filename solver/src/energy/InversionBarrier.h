// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the barrier that keeps valid tets from inverting.
//
// For a guarded tet of size U (RegularTetrahedronVolumes) and relative volume s = V / U, the
// energy is k U^(2/3) phi(s) with IPC's clamped log barrier phi(s) = -(s - h)^2 log(s / h) for
// s < h and 0 beyond (Li et al. 2020), with a reach h per tet below its relative volume in
// every shape (but not below MinimumReach): zero, with its first two derivatives, for every
// tet that is not nearly flat, so it changes no equilibrium where no tet comes close to
// inverting (and the shapes only where a tet is flatter than MinimumReach in one); infinite
// at s = 0, so a line search that never increases the energy never lets a guarded tet pass
// through zero volume; convex in s, and its Hessian (the s curvature along grad V grad V^T,
// plus phi' times the second derivative of the volume) tells Newton's steps where the wall
// is, so they slide along it instead of stalling against it.
#pragma once

#include "springblend/energy/EnergyTerm.h"

#include <vector>

namespace springblend
{

class InversionBarrier : public EnergyTerm
{
public:
  /// `tets` (#T by 4, kept by reference), `guarded` (#T flags: the tets it keeps valid),
  /// `sizes` (#T, U_t), `reaches` (#T, h_t > 0, relative volumes) and the stiffness k.
  InversionBarrier(const Tetrahedra& tets, std::vector<bool> guarded, Eigen::VectorXd sizes,
    Eigen::VectorXd reaches, double stiffness = 1.0);

  double Energy(const Points& points, Eigen::VectorXd* gradient) const override;
  void AddHessian(const Points& points, bool project, HessianSink& add) const override;
  bool IsRigidlyInvariant() const override { return true; }
  /// The largest reach h: a tet feels the barrier only within 5 % of its size to zero volume.
  static constexpr double MaximumReach = 0.05;
  /// The smallest reach: a tet nearly flat in a shape (a target's fold) would otherwise get a
  /// wall as thin as its volume there, which Newton's steps creep along (the centaur's redo
  /// did not end; bench/README.md); such a tet feels the barrier at that shape too, in the
  /// redo only.
  static constexpr double MinimumReach = 0.025;
  double CurvatureScale() const override { return this->Stiffness; }

private:
  const Tetrahedra& Tets;
  std::vector<bool> Guarded;
  Eigen::VectorXd Sizes;
  Eigen::VectorXd Reaches;
  double Stiffness;
};

} // namespace springblend
