// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the Newton iterations of the equilibrium (see EquilibriumSolver.h).
#include "springblend/EquilibriumSolver.h"

#include "ConjugateGradient.h"
#include "HessianAssembly.h"
#include "InversionBarrier.h"
#include "LineSearch.h"
#include "QuasiNewton.h"
#include "RigidMotion.h"
#include "SparseCholesky.h"
#include "SpringLaplacian.h"
#include "TetrahedronDerivatives.h"
#include "Timing.h"

#include "springblend/Geometry.h"
#include "springblend/SpringEnergy.h"

#include <limits>

#include <algorithm>
#include <cmath>

namespace springblend
{

namespace
{

/// What one Solve carries from iteration to iteration.
struct SolveState
{
  const Eigen::VectorXd& RestLengths;
  const EquilibriumOptions& Options;
  std::vector<const EnergyTerm*> Terms; ///< beside the springs
  double Shift = 0.0;                   ///< the diagonal regularization
  std::vector<double> CurvatureScales;  ///< of the terms
  EquilibriumReport& Report;
  bool Refactor = false;    ///< the next step needs a new factorization
  bool ExactFailed = false; ///< once indefinite here, the exact Hessian waits for the end
};

/// Whether a tet flagged in `valid` is inverted (zero or negative volume) at `points`.
bool InvertsAny(const std::vector<bool>& valid, const Points& points, const Tetrahedra& tets)
{
  const Eigen::VectorXd volumes = TetrahedronVolumes(points, tets);
  for (Eigen::Index t = 0; t < volumes.size(); ++t)
  {
    if (valid[t] && !(volumes[t] > 0.0))
    {
      return true;
    }
  }
  return false;
}

/// The largest point move of a 3#free step.
double LargestMove(const Eigen::VectorXd& step)
{
  double largest = 0.0;
  for (Eigen::Index p = 0; p < step.size() / 3; ++p)
  {
    largest = std::max(largest, step.segment<3>(3 * p).norm());
  }
  return largest;
}

} // namespace

struct EquilibriumSolver::Internals
{
  const SpringNetwork& Network;
  DegreesOfFreedom Dofs;
  HessianAssembly Assembly;
  SparseCholesky Cholesky;
  std::vector<double> FactorCurvatureScales; ///< the kept factor's terms' CurvatureScale
  std::vector<bool> GuardedTets;             ///< the inversion barrier's tets ...
  Eigen::VectorXd BarrierSizes;              ///< ... their sizes (empty: no barrier) ...
  Eigen::VectorXd BarrierReaches;            ///< ... and reaches
  double TriangularSeconds = 0.0;            ///< time in SolveWithFactor, this solve
  int TriangularSolves = 0;

  Internals(const SpringNetwork& network, const std::vector<bool>& fixed)
    : Network(network)
    , Dofs(network.NumberOfPoints, fixed)
    , Assembly(network, Dofs)
  {
    Cholesky.AnalyzePattern(Assembly.Lower());
  }

  Eigen::VectorXd SolveWithLaplacian(const Eigen::VectorXd& b)
  {
    ScopedTimer timer(TriangularSeconds);
    ++TriangularSolves;
    return Laplacian->Solve(b);
  }

  Eigen::VectorXd SolveWithFactor(const Eigen::VectorXd& b)
  {
    ScopedTimer timer(TriangularSeconds);
    ++TriangularSolves;
    return Cholesky.Solve(b);
  }

  /// The total energy (springs and the other terms) at `x`; its gradient into `g` when given.
  double Energy(SolveState& state, const Points& x, Eigen::VectorXd* g) const
  {
    ScopedTimer timer(state.Report.Timings.Energy);
    double e = SpringEnergy(Network, state.RestLengths, x, g);
    for (const EnergyTerm* term : state.Terms)
    {
      e += term->Energy(x, g);
    }
    return e;
  }

  void Assemble(SolveState& state, const Points& points, bool project)
  {
    ScopedTimer timer(state.Report.Timings.Assembly);
    Assembly.Assemble(state.RestLengths, points, project, state.Shift, state.Terms);
  }

  EquilibriumReport Minimize(const Eigen::VectorXd& restLengths, Points& points,
    const EquilibriumOptions& options, const IterationCallback& callback,
    const std::vector<const EnergyTerm*>& terms);
  EquilibriumReport MinimizeQuasiNewton(const Eigen::VectorXd& restLengths, Points& points,
    const EquilibriumOptions& options, const IterationCallback& callback,
    const std::vector<const EnergyTerm*>& terms);
  std::unique_ptr<SpringLaplacian> Laplacian; ///< made by the first quasi-Newton solve
  Eigen::VectorXd KrylovStep(SolveState& state, const Points& points, const Eigen::VectorXd& g);
  Eigen::VectorXd FactorizedStep(SolveState& state, const Points& points, const Eigen::VectorXd& g);

  /// The Newton direction at `points` for the free gradient `g`: a truncated Newton step
  /// with the kept factor when it is fresh enough (`krylov` true), else one with a new
  /// factorization; without rigid motions when nothing holds the shape. Empty when nothing
  /// sound came out.
  Eigen::VectorXd Direction(
    SolveState& state, const Points& points, const Eigen::VectorXd& g, bool& krylov)
  {
    Eigen::VectorXd step;
    krylov = false;
    if (!state.Refactor && state.Options.MaxKrylovIterations > 0)
    {
      step = KrylovStep(state, points, g);
      krylov = step.size() > 0;
      state.Report.KrylovSteps += krylov ? 1 : 0;
      state.Refactor = state.Refactor || !krylov;
    }
    if (step.size() == 0)
    {
      step = FactorizedStep(state, points, g);
    }
    const bool rigidlyInvariant = std::all_of(state.Terms.begin(), state.Terms.end(),
      [](const EnergyTerm* term) { return term->IsRigidlyInvariant(); });
    if (step.size() > 0 && rigidlyInvariant && Dofs.AllFree())
    {
      RemoveRigidMotion(points, step); // an obstacle is not blind to rigid motion
    }
    return step;
  }
};

/// Truncated Newton with the kept factor as the preconditioner: CG on the exact Hessian stops
/// at a direction of negative curvature (its iterate so far still descends); if that happens
/// at once, CG on the projected (always definite) Hessian. Empty when no sound step came out.
Eigen::VectorXd EquilibriumSolver::Internals::KrylovStep(
  SolveState& state, const Points& points, const Eigen::VectorXd& g)
{
  const EquilibriumOptions& options = state.Options;
  const LinearOperator multiply = [this](const Eigen::VectorXd& v) { return Assembly.Multiply(v); };
  const LinearOperator precondition = [this](const Eigen::VectorXd& r)
  { return SolveWithFactor(r); };
  Eigen::VectorXd step;
  for (const bool project : { !options.KrylovExactHessian, true })
  {
    this->Assemble(state, points, project);
    const KrylovResult cg = PreconditionedConjugateGradient(
      multiply, precondition, g, options.MaxKrylovIterations, options.KrylovTolerance, step);
    state.Report.KrylovIterations += cg.Iterations;
    if (cg.Status == KrylovStatus::NegativeCurvature && step.size() == 0 && !project)
    {
      continue;
    }
    if (cg.Status == KrylovStatus::NotConverged || step.size() == 0 || !step.allFinite() ||
      !(step.dot(g) < 0.0))
    {
      step.resize(0);
    }
    else if (cg.Iterations > options.RefactorKrylovIterations)
    {
      state.Refactor = true; // this step is fine, but the factorization has grown stale
    }
    break;
  }
  return step;
}

/// The Newton direction by a new factorization: the exact Hessian where definite (when
/// asked for), the projected one otherwise. Empty when even the projected one fails.
Eigen::VectorXd EquilibriumSolver::Internals::FactorizedStep(
  SolveState& state, const Points& points, const Eigen::VectorXd& g)
{
  EquilibriumReport& report = state.Report;
  bool exact = state.Options.Hessian == HessianMode::ExactWhereDefinite &&
    !(state.ExactFailed && report.Residual > state.Options.ExactHessianResidual);
  Eigen::VectorXd step;
  for (int attempt = 0; attempt < 2; ++attempt)
  {
    this->Assemble(state, points, !exact);
    bool factored = false;
    {
      ScopedTimer timer(report.Timings.Factorization);
      factored = Cholesky.Factorize(Assembly.Lower());
    }
    ++report.Factorizations;
    if (factored)
    {
      FactorCurvatureScales = state.CurvatureScales;
      step = SolveWithFactor(-g);
      if (step.allFinite() && step.dot(g) < 0.0)
      {
        break;
      }
    }
    Cholesky.Reset();
    step.resize(0);
    if (!exact)
    {
      break;
    }
    exact = false;
    state.ExactFailed = true;
  }
  if (!exact)
  {
    ++report.ProjectedFallbacks;
  }
  state.Refactor = !state.Options.ReuseFactorization || !Cholesky.HasFactor();
  return step;
}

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
      impl.BarrierReaches[t] =
        std::min(impl.BarrierReaches[t], 0.5 * volumes[t] / impl.BarrierSizes[t]);
    }
  }
}

int EquilibriumSolver::NumberOfFreeDegreesOfFreedom() const
{
  return 3 * this->Impl->Dofs.FreePoints;
}

EquilibriumReport EquilibriumSolver::Internals::Minimize(const Eigen::VectorXd& restLengths,
  Points& points, const EquilibriumOptions& options, const IterationCallback& callback,
  const std::vector<const EnergyTerm*>& terms)
{
  if (options.Method == EquilibriumMethod::QuasiNewton)
  {
    return MinimizeQuasiNewton(restLengths, points, options, callback, terms);
  }
  Internals& impl = *this;
  const SpringNetwork& network = impl.Network;
  EquilibriumReport report;
  SolveState state{ restLengths, options, terms, options.Regularization * network.Stiffness.mean(),
    {}, report, {} };
  for (const EnergyTerm* term : terms)
  {
    state.CurvatureScales.push_back(term->CurvatureScale());
  }
  const double diagonal = std::max(BoundingBoxDiagonal(points), 1e-300);
  const double forceScale = std::max(
    network.Stiffness.maxCoeff() * (restLengths.size() ? restLengths.mean() : 1.0), 1e-300);
  impl.TriangularSeconds = 0.0;
  impl.TriangularSolves = 0;
  Eigen::VectorXd gradient;
  double energy = impl.Energy(state, points, &gradient);
  report.InitialEnergy = energy;
  if (options.RecordEnergies)
  {
    report.Energies.push_back(energy);
  }
  if (impl.Dofs.FreePoints == 0)
  {
    report.Converged = true;
    report.Energy = energy;
    return report;
  }

  Points trial = points;
  Eigen::VectorXd trialGradient;
  // A factorization kept from an earlier iteration or an earlier solve preconditions conjugate
  // gradients on the current Hessian: a Newton step for a few triangular solves. It is reused
  // across solves only with the same terms (their CurvatureScale): a contact penalty changes
  // the energy itself, not just the rest lengths.
  state.Refactor = !(options.ReuseFactorization && impl.Cholesky.HasFactor() &&
    impl.FactorCurvatureScales == state.CurvatureScales);
  for (int iteration = 0; iteration < options.MaxIterations; ++iteration)
  {
    const Eigen::VectorXd g = impl.Dofs.Restrict(gradient);
    report.Residual = g.lpNorm<Eigen::Infinity>() / forceScale;
    if (report.Residual == 0.0)
    {
      report.Converged = true; // exactly at an equilibrium (a network at rest)
      break;
    }

    bool krylov = false;
    const Eigen::VectorXd step = impl.Direction(state, points, g, krylov);
    if (step.size() == 0)
    {
      break; // even the projected Hessian failed: nothing sound to do
    }
    const double largestMove = LargestMove(step);
    const bool small =
      largestMove / diagonal < options.Tolerance && report.Residual < options.GradientTolerance;

    const LineSearchResult search = BacktrackingLineSearch(
      [&](double t)
      {
        impl.Dofs.AddStep(trial, points, step, t);
        return impl.Energy(state, trial, &trialGradient);
      },
      energy, step.dot(g), small);
    report.Iterations = iteration + 1;
    report.Step = search.Accepted ? search.Step * largestMove / diagonal : 0.0;
    if (search.Accepted)
    {
      points.swap(trial);
      trial = points;
      gradient.swap(trialGradient);
      energy = search.Energy;
    }
    if (options.RecordEnergies)
    {
      report.Energies.push_back(energy);
    }
    if (small)
    {
      report.Converged = true;
      break;
    }
    if (!search.Accepted)
    {
      if (krylov)
      {
        state.Refactor = true; // retry with a fresh factorization before giving up
        continue;
      }
      // No decrease along a Newton direction: at the precision of the energy, this is the
      // minimum if the gradient is small; otherwise the solve is stuck.
      report.Converged = report.Residual < options.GradientTolerance;
      break;
    }
    if (callback && !callback(report.Iterations, energy))
    {
      report.Aborted = true;
      break;
    }
  }
  report.Energy = energy;
  report.Timings.Triangular = impl.TriangularSeconds;
  report.Timings.TriangularSolves = impl.TriangularSolves;
  return report;
}

/// L-BFGS with the spring Laplacian as its initial Hessian, the same line search and the
/// same convergence test as the Newton iterations.
EquilibriumReport EquilibriumSolver::Internals::MinimizeQuasiNewton(
  const Eigen::VectorXd& restLengths, Points& points, const EquilibriumOptions& options,
  const IterationCallback& callback, const std::vector<const EnergyTerm*>& terms)
{
  EquilibriumReport report;
  SolveState state{ restLengths, options, terms, 0.0, {}, report, {} };
  if (!Laplacian)
  {
    ScopedTimer timer(report.Timings.Factorization);
    Laplacian.reset(
      new SpringLaplacian(Network, Dofs, options.Regularization * Network.Stiffness.mean()));
    ++report.Factorizations;
  }
  LimitedMemoryBfgs bfgs(
    options.QuasiNewtonPairs, [this](const Eigen::VectorXd& r) { return SolveWithLaplacian(r); });
  const bool rigidlyInvariant = Dofs.AllFree() &&
    std::all_of(terms.begin(), terms.end(),
      [](const EnergyTerm* term) { return term->IsRigidlyInvariant(); });
  const double diagonal = std::max(BoundingBoxDiagonal(points), 1e-300);
  const double forceScale = std::max(
    Network.Stiffness.maxCoeff() * (restLengths.size() ? restLengths.mean() : 1.0), 1e-300);
  TriangularSeconds = 0.0;
  TriangularSolves = 0;
  Eigen::VectorXd gradient, trialGradient;
  double energy = Energy(state, points, &gradient);
  report.InitialEnergy = energy;
  if (options.RecordEnergies)
  {
    report.Energies.push_back(energy);
  }
  Eigen::VectorXd g = Dofs.Restrict(gradient);
  Points trial = points;
  for (int iteration = 0; iteration < options.MaxIterations && Dofs.FreePoints > 0; ++iteration)
  {
    report.Residual = g.lpNorm<Eigen::Infinity>() / forceScale;
    if (report.Residual == 0.0)
    {
      report.Converged = true;
      break;
    }
    Eigen::VectorXd step = bfgs.Direction(g);
    if (rigidlyInvariant)
    {
      RemoveRigidMotion(points, step);
    }
    if (!(step.dot(g) < 0.0))
    {
      bfgs.Clear(); // not a descent direction: start the memory again
      step = SolveWithLaplacian(-g);
    }
    const double largestMove = LargestMove(step);
    const bool small =
      largestMove / diagonal < options.Tolerance && report.Residual < options.GradientTolerance;
    const LineSearchResult search = BacktrackingLineSearch(
      [&](double t)
      {
        Dofs.AddStep(trial, points, step, t);
        return Energy(state, trial, &trialGradient);
      },
      energy, step.dot(g), small);
    report.Iterations = iteration + 1;
    report.Step = search.Accepted ? search.Step * largestMove / diagonal : 0.0;
    if (small)
    {
      report.Converged = true;
      if (search.Accepted)
      {
        points.swap(trial);
        energy = search.Energy;
      }
      break;
    }
    if (!search.Accepted)
    {
      if (!bfgs.Empty())
      {
        bfgs.Clear();
        continue;
      }
      report.Converged = report.Residual < options.GradientTolerance;
      break;
    }
    const Eigen::VectorXd gNext = Dofs.Restrict(trialGradient);
    bfgs.Update(search.Step * step, gNext - g);
    points.swap(trial);
    trial = points;
    g = gNext;
    energy = search.Energy;
    if (options.RecordEnergies)
    {
      report.Energies.push_back(energy);
    }
    if (callback && !callback(report.Iterations, energy))
    {
      report.Aborted = true;
      break;
    }
  }
  report.Energy = energy;
  report.Timings.Triangular = TriangularSeconds;
  report.Timings.TriangularSolves = TriangularSolves;
  return report;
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
  const Points start = valid.empty() ? Points() : points;
  EquilibriumReport report = impl.Minimize(restLengths, points, options, callback, terms);
  if (valid.empty() || report.Aborted || !InvertsAny(valid, points, tets))
  {
    return report;
  }
  // The equilibrium inverted a tet that was valid: solve again from the start with the
  // barrier, which keeps every such tet valid. Most solves never need it (the volume term
  // alone keeps the tets valid), and the barrier's stiffness near the wall costs iterations.
  const InversionBarrier barrier(tets, valid, impl.BarrierSizes, impl.BarrierReaches);
  std::vector<const EnergyTerm*> withBarrier = terms;
  withBarrier.push_back(&barrier);
  points = start;
  EquilibriumReport again = impl.Minimize(restLengths, points, options, callback, withBarrier);
  again.InitialEnergy = report.InitialEnergy;
  again.Iterations += report.Iterations;
  again.Factorizations += report.Factorizations;
  again.ProjectedFallbacks += report.ProjectedFallbacks;
  again.KrylovSteps += report.KrylovSteps;
  again.KrylovIterations += report.KrylovIterations;
  again.Timings += report.Timings;
  again.BarrierSolves = 1;
  return again;
}

} // namespace springblend
