// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the equilibrium solver's public side (see EquilibriumSolver.h): set-up,
// the inversion barrier, and a solve that is redone with the barrier where it inverted a tet.
#include "energy/InversionBarrier.h"
#include "energy/TetrahedronDerivatives.h"
#include "equilibrium/EquilibriumInternals.h"

namespace springblend
{

using equilibrium::AddEarlierSolve;
using equilibrium::InvertsAny;

EquilibriumSolver::EquilibriumSolver(const SpringNetwork& network, std::vector<bool> fixedPoints)
  : Impl(new Internals(network, fixedPoints))
{
}

EquilibriumSolver::~EquilibriumSolver() = default;

void EquilibriumSolver::SetInversionBarrier(const std::vector<Points>& shapes)
{
  Internals& impl = *this->Impl;
  const Tetrahedra& tets = impl.Network.Tets;
  if (shapes.empty())
  {
    throw Error("the inversion barrier needs the shapes");
  }
  impl.BarrierSizes = RegularTetrahedronVolumes(tets, shapes[0]);
  impl.BarrierReaches = Eigen::VectorXd::Constant(tets.rows(), InversionBarrier::MaximumReach);
  impl.GuardedTets.assign(tets.rows(), true);
  for (const Points& shape : shapes)
  {
    const Eigen::VectorXd volumes = TetrahedronVolumes(shape, tets);
    for (Eigen::Index t = 0; t < tets.rows(); ++t)
    {
      impl.GuardedTets[t] = impl.GuardedTets[t] && volumes[t] > 0.0;
      impl.BarrierReaches[t] = std::max(InversionBarrier::MinimumReach,
        std::min(impl.BarrierReaches[t], 0.5 * volumes[t] / impl.BarrierSizes[t]));
    }
  }
}

int EquilibriumSolver::NumberOfFreeDegreesOfFreedom() const
{
  return 3 * this->Impl->Dofs.FreePoints;
}

LinearSolver EquilibriumSolver::LinearSolverFor(const EquilibriumOptions& options) const
{
  return this->Impl->KindFor(options);
}

void EquilibriumSolver::Prepare(const EquilibriumOptions& options)
{
  this->Impl->MeasureFill(options);
  this->Impl->InverseOf(this->Impl->KindFor(options));
}

EquilibriumReport EquilibriumSolver::Solve(const Eigen::VectorXd& restLengths, Points& points,
  const EquilibriumOptions& options, const IterationCallback& callback,
  const std::vector<const EnergyTerm*>& terms)
{
  Internals& impl = *this->Impl;
  const Tetrahedra& tets = impl.Network.Tets;
  // The tets to keep valid: guarded and valid at the start.
  std::vector<bool> valid;
  if (options.PreventInversion && impl.BarrierSizes.size() == tets.rows())
  {
    const Eigen::VectorXd volumes = TetrahedronVolumes(points, tets);
    valid.resize(volumes.size());
    for (Eigen::Index t = 0; t < volumes.size(); ++t)
    {
      valid[t] = impl.GuardedTets[t] && volumes[t] > 0.0;
    }
  }
  // The barrier keeps every tet valid at the start valid.
  const auto guarded = [&]()
  {
    const InversionBarrier barrier(tets, valid, impl.BarrierSizes, impl.BarrierReaches);
    std::vector<const EnergyTerm*> withBarrier = terms;
    withBarrier.push_back(&barrier);
    EquilibriumReport report = impl.Minimize(restLengths, points, options, callback, withBarrier);
    report.BarrierSolves = 1;
    return report;
  };
  if (!valid.empty() && options.Tuning.InversionBarrierFromStart)
  {
    EquilibriumReport report = guarded();
    report.Path += "; with the inversion barrier from the start";
    return report;
  }
  const Points start = valid.empty() ? Points() : points;
  EquilibriumReport report = impl.Minimize(restLengths, points, options, callback, terms);
  if (valid.empty() || report.Aborted || !InvertsAny(valid, points, tets))
  {
    return report;
  }
  // The equilibrium inverted a tet that was valid: solve again from the start with the
  // barrier. Most solves never need it (the volume term alone keeps the tets valid), and the
  // barrier's stiffness near the wall costs iterations.
  points = start;
  EquilibriumReport again = guarded();
  AddEarlierSolve(again, report);
  again.InversionRedos = 1;
  // (The linear algebra is the first solve's: said once.)
  again.Path = report.Path + "; inverted a tet: redone with the inversion barrier by " +
    again.Path.substr(0, again.Path.find(';'));
  return again;
}

} // namespace springblend
