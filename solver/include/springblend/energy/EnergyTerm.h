// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: a term of the equilibrium's energy beside the springs (contact, the
// volume term): each term owns its energy, its gradient and its Hessian blocks.
#pragma once

#include "springblend/Types.h"

#include <Eigen/Core>

#include <array>

namespace springblend
{

/// Receives a term's Hessian, 3 x 3 block by block (the solver's assembly is one).
class HessianSink
{
public:
  virtual ~HessianSink() = default;
  /// H(i, j) += block and, for i != j, H(j, i) += block^T, for network points i and j. A block
  /// of two points that no spring couples (self-contact) is outside the Hessian's sparsity
  /// pattern (the springs'): the assembly keeps it apart, in the products of the conjugate
  /// gradients but not in the factorization.
  virtual void Add(int i, int j, const Eigen::Matrix3d& block) = 0;
  /// The ten blocks of the network's tet t at once: `lower` holds the blocks (a, b), a >= b, of
  /// corners a and b (0..3) in the order (0,0), (1,0), (1,1), (2,0), (2,1), (2,2), (3,0), ...
  /// (index a (a + 1) / 2 + b). A term over the tets takes this faster path, which needs no
  /// search for where the blocks go.
  virtual void AddTetBlocks(Eigen::Index t, const std::array<Eigen::Matrix3d, 10>& lower) = 0;
};

class EnergyTerm
{
public:
  virtual ~EnergyTerm() = default;

  /// The term's energy at `points` (#P by 3); adds its gradient to `gradient` (3#P) when given.
  virtual double Energy(const Points& points, Eigen::VectorXd* gradient) const = 0;

  /// The term's Hessian at `points`, block by block; with `project`, a positive semi-definite
  /// approximation of it (the Newton steps' fallback where the exact Hessian is indefinite).
  virtual void AddHessian(const Points& points, bool project, HessianSink& add) const = 0;

  /// Whether the energy is blind to rigid motions of the whole shape (the solver then removes
  /// them from its steps and the result is aligned afterwards).
  virtual bool IsRigidlyInvariant() const = 0;

  /// A factorization kept from solves with other terms or other values of this one is reused
  /// as a preconditioner only while this value stays the same (a stiffer contact penalty
  /// changes the Hessian too much for the old factor to help).
  virtual double CurvatureScale() const = 0;

  /// The stiffness k of a term whose forces grow like the springs' (k x strain x rest length:
  /// the volume and area terms), 0 for the others (a contact penalty's stiffness says nothing
  /// about the shape's forces). A solve's residual is its gradient against the largest of
  /// these and the springs' stiffnesses, times the mean rest length: measured against the
  /// springs' alone, a blend with the area term (15 times their stiffness) went on for
  /// iterations whose moves were already far below the tolerance.
  virtual double ForceStiffness() const { return 0.0; }

  /// Whether the term's Hessian touches only a few points at a time (the pairs of surface
  /// self-contact): a factorization made without it is then reused as the preconditioner of
  /// the Hessian with it (conjugate gradients take a few more iterations for a low-rank
  /// change; where they take too many, the usual rule refactors).
  virtual bool IsLocal() const { return false; }

  /// The largest fraction t in [0, 1] of the straight move from `from` to `to` (#P by 3 each)
  /// that the term lets a line search take (self-contact: no pass-through between iterates).
  virtual double StepBound(const Points& from, const Points& to) const
  {
    (void)from;
    (void)to;
    return 1.0;
  }
};

} // namespace springblend
