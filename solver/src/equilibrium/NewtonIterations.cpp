// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the truncated Newton iterations of the equilibrium: conjugate gradients
// on the exact Hessian preconditioned by a kept sparse Cholesky factor, refactored when slow.
#include "equilibrium/EquilibriumInternals.h"
#include "equilibrium/LineSearch.h"
#include "geometry/RigidMotion.h"
#include "linalg/ConjugateGradient.h"

namespace springblend
{

using equilibrium::LargestMove;
using equilibrium::SolveState;

namespace
{
/// The conjugate gradients' iteration limits are this many times larger with a multigrid
/// preconditioner than with the kept factor.
constexpr int MultigridKrylovScale = 4;
/// A full step goes on (ExtendStep) where the energy's slope along it at its end is still this
/// fraction of the slope at its start ...
constexpr double ExtendSlopeFraction = 0.1;
/// ... at most this many times, each as long as the steps so far together.
constexpr int MaxStepExtensions = 8;
/// A solve where a fresh Newton step below the tolerance decreases the energy no more has
/// converged with its gradient up to this many times the gradient tolerance.
constexpr double StalledGradientFactor = 10.0;
}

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
  // A multigrid cycle is a weaker preconditioner than the kept factor: more iterations, each
  // cheaper than a triangular solve.
  const int scale = Inverse->IsExact() ? 1 : MultigridKrylovScale;
  Eigen::VectorXd step;
  for (const bool project : { !options.Tuning.KrylovExactHessian, true })
  {
    this->Assemble(state, points, project);
    const KrylovResult cg = PreconditionedConjugateGradient(multiply, precondition, g,
      scale * equilibrium::MaxKrylovIterations, options.Tuning.KrylovTolerance, step);
    state.Report.KrylovIterations += cg.Iterations;
    if (cg.Status == KrylovStatus::NegativeCurvature && step.size() == 0 && !project)
    {
      continue;
    }
    // With the exact factor, CG that has not converged means a stale factor: refactor and
    // solve directly. An approximate inverse (or a factor without the self-contact pairs'
    // coupling) has nothing better to offer: its iterate, where it descends, is the
    // (truncated) Newton step.
    const bool unfinished = cg.Status == KrylovStatus::NotConverged && SolveIsNewtonStep();
    if (unfinished || step.size() == 0 || !step.allFinite() || !(step.dot(g) < 0.0))
    {
      step.resize(0);
    }
    else if (cg.Iterations > scale * equilibrium::RefactorKrylovIterations)
    {
      state.Refactor = true; // this step is fine, but the factorization has grown stale
    }
    break;
  }
  return step;
}

/// After a full step that still descends steeply at its end (the energy along it is far from
/// its minimum: a log barrier's 1/d force, whose Newton step only doubles a pair's distance),
/// go on along the same direction in steps of doubling length while the energy decreases and
/// the terms' step bound allows. Returns how much further than the full step was taken (0: not
/// at all); `points`, `energy` and `gradient` are then at the new point.
double EquilibriumSolver::Internals::ExtendStep(SolveState& state, Points& points,
  const Eigen::VectorXd& step, double slope, double& energy, Eigen::VectorXd& gradient)
{
  if (!(Dofs.Restrict(gradient).dot(step) < ExtendSlopeFraction * slope))
  {
    return 0.0;
  }
  double taken = 0.0;
  double length = 1.0;
  Points trial;
  Eigen::VectorXd trialGradient;
  for (int doubling = 0; doubling < MaxStepExtensions; ++doubling)
  {
    const Eigen::VectorXd further = length * step;
    if (StepBound(state, points, further) < 1.0)
    {
      break;
    }
    trial = points;
    Dofs.AddStep(trial, points, further, 1.0);
    const double e = Energy(state, trial, &trialGradient);
    if (!(e < energy))
    {
      break;
    }
    points.swap(trial);
    gradient.swap(trialGradient);
    energy = e;
    taken += length;
    length *= 2.0;
    if (!(Dofs.Restrict(gradient).dot(step) < ExtendSlopeFraction * slope))
    {
      break;
    }
  }
  return taken;
}

/// The Newton direction by a new factorization: the exact Hessian where definite (when
/// asked for), the projected one otherwise. Empty when even the projected one fails.
Eigen::VectorXd EquilibriumSolver::Internals::FactorizedStep(
  SolveState& state, const Points& points, const Eigen::VectorXd& g)
{
  EquilibriumReport& report = state.Report;
  bool exact = state.Options.Hessian == HessianMode::ExactWhereDefinite &&
    !(state.ExactFailed && report.Residual > equilibrium::ExactHessianResidual);
  Eigen::VectorXd step;
  for (int attempt = 0; attempt < 2; ++attempt)
  {
    this->Assemble(state, points, !exact);
    if (FactorizeAssembled(state, points))
    {
      // An exact factor's solve is the Newton step; an approximate inverse, or a factor that
      // leaves out the self-contact pairs' coupling, preconditions conjugate gradients for it.
      step = SolveIsNewtonStep() ? NewtonSolve(-g) : KrylovStep(state, points, g);
      if (step.size() > 0 && step.allFinite() && step.dot(g) < 0.0)
      {
        break;
      }
    }
    Inverse->Reset();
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
  state.Refactor = !state.Options.Tuning.ReuseFactorization || !Inverse->HasFactor();
  return step;
}

bool EquilibriumSolver::Internals::FactorizeAssembled(
  equilibrium::SolveState& state, const Points& points)
{
  HessianInverse& inverse = InverseOf(KindFor(state.Options));
  Eigen::MatrixX3d nodes(Dofs.FreePoints, 3);
  for (size_t p = 0; p < Dofs.FreeIndex.size(); ++p)
  {
    if (Dofs.FreeIndex[p] >= 0)
    {
      nodes.row(Dofs.FreeIndex[p]) = points.row(p);
    }
  }
  bool factored = false;
  {
    ScopedTimer timer(state.Report.Timings.Factorization);
    factored = inverse.Factorize(Assembly.Lower(), nodes);
  }
  ++state.Report.Factorizations;
  if (factored)
  {
    FactorCurvatureScales = state.CurvatureScales;
    FactorRestLengths = state.RestLengths;
  }
  return factored;
}

EquilibriumReport EquilibriumSolver::Internals::Minimize(const Eigen::VectorXd& restLengths,
  Points& points, const EquilibriumOptions& options, const IterationCallback& callback,
  const std::vector<const EnergyTerm*>& terms)
{
  MeasureFill(options);
  EquilibriumReport report = MinimizeWith(restLengths, points, options, callback, terms);
  if (options.Method == EquilibriumMethod::QuasiNewton)
  {
    report.Linear = LinearSolver::Cholesky;
    report.Path += "; the spring Laplacian's Cholesky factor";
    return report;
  }
  const auto [kind, reason] = KindAndReason(options);
  report.Linear = kind;
  report.Path +=
    (kind == LinearSolver::Multigrid ? "; multigrid (" : "; Cholesky (") + reason + ")";
  return report;
}

EquilibriumReport EquilibriumSolver::Internals::MinimizeWith(const Eigen::VectorXd& restLengths,
  Points& points, const EquilibriumOptions& options, const IterationCallback& callback,
  const std::vector<const EnergyTerm*>& terms)
{
  if (options.Method == EquilibriumMethod::QuasiNewton)
  {
    EquilibriumReport report = MinimizeQuasiNewton(restLengths, points, options, callback, terms);
    report.Path = report.Stalled ? "L-BFGS, stalled" : "L-BFGS";
    return report;
  }
  if (options.Method == EquilibriumMethod::TruncatedNewton)
  {
    EquilibriumReport report =
      MinimizeTruncatedNewton(restLengths, points, options, callback, terms);
    report.Path = "truncated Newton";
    return report;
  }
  // FactoredQuasiNewton; where it stops short (its line search stuck, a factorization failed,
  // the iterations ran out), truncated Newton goes on from where it got.
  EquilibriumReport first = MinimizeQuasiNewton(restLengths, points, options, callback, terms);
  first.Path = "factored L-BFGS";
  if (first.Converged || first.Aborted)
  {
    return first;
  }
  EquilibriumReport report = MinimizeTruncatedNewton(restLengths, points, options, callback, terms);
  report.Path = "factored L-BFGS, " +
    std::string(first.Stalled                       ? "stalled"
        : first.Iterations >= options.MaxIterations ? "out of iterations"
                                                    : "stopped short") +
    " -> truncated Newton";
  equilibrium::AddEarlierSolve(report, first);
  if (options.RecordEnergies && !report.Energies.empty())
  {
    first.Energies.insert(first.Energies.end(), report.Energies.begin() + 1, report.Energies.end());
    report.Energies.swap(first.Energies);
  }
  return report;
}

EquilibriumSolver::Internals::SolveScales EquilibriumSolver::Internals::BeginSolve(
  SolveState& state, const Points& points, Eigen::VectorXd& gradient, double& energy)
{
  const Eigen::VectorXd& restLengths = state.RestLengths;
  SolveScales scales;
  scales.Diagonal = std::max(BoundingBoxDiagonal(points), 1e-300);
  double stiffness = Network.Stiffness.maxCoeff();
  for (const EnergyTerm* term : state.Terms)
  {
    stiffness = std::max(stiffness, term->ForceStiffness());
  }
  scales.Force = std::max(stiffness * (restLengths.size() ? restLengths.mean() : 1.0), 1e-300);
  TriangularSeconds = 0.0;
  TriangularSolves = 0;
  energy = Energy(state, points, &gradient);
  state.Report.InitialEnergy = energy;
  if (state.Options.RecordEnergies)
  {
    state.Report.Energies.push_back(energy);
  }
  return scales;
}

EquilibriumReport EquilibriumSolver::Internals::MinimizeTruncatedNewton(
  const Eigen::VectorXd& restLengths, Points& points, const EquilibriumOptions& options,
  const IterationCallback& callback, const std::vector<const EnergyTerm*>& terms)
{
  Internals& impl = *this;
  const SpringNetwork& network = impl.Network;
  EquilibriumReport report;
  SolveState state{ restLengths, options, terms,
    equilibrium::Regularization * network.Stiffness.mean(),
    equilibrium::FactorCurvatureScalesOf(terms), report, {} };
  Eigen::VectorXd gradient;
  double energy = 0.0;
  const SolveScales scales = impl.BeginSolve(state, points, gradient, energy);
  const double diagonal = scales.Diagonal, forceScale = scales.Force;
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
  state.Refactor = !(options.Tuning.ReuseFactorization && impl.HasInverseFor(state));
  for (int iteration = 0; iteration < options.MaxIterations; ++iteration)
  {
    const Eigen::VectorXd g = impl.Dofs.Restrict(gradient);
    report.Residual = g.lpNorm<Eigen::Infinity>() / forceScale;
    if (equilibrium::AtRest(report.Residual, g, options))
    {
      report.Converged = true; // at an equilibrium to round-off (a network at rest)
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
      energy, step.dot(g), small, impl.StepBound(state, points, step));
    report.Iterations = iteration + 1;
    report.Step = search.Accepted ? search.Step * largestMove / diagonal : 0.0;
    if (search.Accepted)
    {
      points.swap(trial);
      trial = points;
      gradient.swap(trialGradient);
      energy = search.Energy;
      if (search.Step == 1.0 && !small)
      {
        const double further = impl.ExtendStep(state, points, step, g.dot(step), energy, gradient);
        if (further > 0.0)
        {
          trial = points;
          report.Step += further * largestMove / diagonal;
        }
      }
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
    // A step the line search had to cut to a negligible move (below a thousandth of the
    // tolerance) is no progress either: at the precision of the energy nothing decreases. (A
    // whole step, however short, is progress: a stiff penalty's Newton steps are tiny.)
    const bool negligible = search.Accepted && search.Step < 1.0 &&
      search.Step * largestMove / diagonal < 1e-3 * options.Tolerance;
    if (!search.Accepted || negligible)
    {
      if (krylov)
      {
        state.Refactor = true; // retry with a fresh factorization before giving up
        continue;
      }
      // No decrease along a Newton direction from a fresh factor: at the precision of the
      // energy, this is the minimum if the gradient is small, or if the Newton step itself is
      // below the tolerance with the gradient within ten times its (a stiff contact penalty
      // leaves the gradient at 1.01 times the tolerance where no step decreases the energy
      // any more); otherwise the solve is stuck.
      report.Converged = report.Residual < options.GradientTolerance ||
        (largestMove / diagonal < options.Tolerance &&
          report.Residual < StalledGradientFactor * options.GradientTolerance);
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

} // namespace springblend
