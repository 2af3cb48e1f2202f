// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: L-BFGS's two-loop recursion and the quasi-Newton iterations of the
// equilibrium.
#include "QuasiNewton.h"

#include "EquilibriumInternals.h"
#include "LineSearch.h"
#include "RigidMotion.h"

#include <vector>

namespace springblend
{

namespace
{
/// FactoredQuasiNewton: StaleFactorCuts line searches in a row that had to cut the step to
/// StaleFactorStep or less, after the first step from a factor, refactor at the next iteration.
constexpr double StaleFactorStep = 0.125;
constexpr int StaleFactorCuts = 2;
/// ... and after RefactorQuasiNewtonIterations with one factor, refactor unless the gradient
/// is within this many times its tolerance: that close, a few more iterations cost less than a
/// factorization (it saved some on the ICT face's sweep, none on the finger's or the cactus's;
/// bench/README.md).
constexpr double FinishWithFactorResidual = 100.0;
/// A solve whose gradient has not fallen tenfold in StallWindow iterations has stalled (L-BFGS
/// crawling against a term its pairs do not learn, as a stiff volume term): it stops, and
/// Minimize goes on by truncated Newton from where it got.
constexpr int StallWindow = 40;
constexpr double StallDecrease = 0.1;
/// ... and so has one that needs a factorization after this many (a factor that stops
/// modelling the energy after a step or two: a blend passing tets through zero volume).
constexpr int StallFactorizations = 8;
}

LimitedMemoryBfgs::LimitedMemoryBfgs(
  int pairs, std::function<Eigen::VectorXd(const Eigen::VectorXd&)> initial)
  : Pairs(pairs)
  , Initial(std::move(initial))
{
}

Eigen::VectorXd LimitedMemoryBfgs::Direction(const Eigen::VectorXd& g) const
{
  Eigen::VectorXd q = -g;
  std::vector<double> alpha(History.size());
  for (size_t i = History.size(); i-- > 0;)
  {
    alpha[i] = History[i].Rho * History[i].S.dot(q);
    q -= alpha[i] * History[i].Y;
  }
  Eigen::VectorXd r = Initial(q);
  for (size_t i = 0; i < History.size(); ++i)
  {
    const double beta = History[i].Rho * History[i].Y.dot(r);
    r += (alpha[i] - beta) * History[i].S;
  }
  return r;
}

void LimitedMemoryBfgs::Update(const Eigen::VectorXd& s, const Eigen::VectorXd& y)
{
  const double sy = s.dot(y);
  if (!(sy > 1e-12 * s.norm() * y.norm()))
  {
    return; // not a curvature pair the update can keep positive definite
  }
  if (static_cast<int>(History.size()) == Pairs)
  {
    History.pop_front();
  }
  History.push_back({ s, y, 1.0 / sy });
}

bool EquilibriumSolver::Internals::FactorProjected(
  equilibrium::SolveState& state, const Points& points)
{
  this->Assemble(state, points, true);
  return FactorizeAssembled(state, points);
}

/// L-BFGS with the spring Laplacian (QuasiNewton) or the kept factor of the projected Hessian
/// (FactoredQuasiNewton) as its initial Hessian, the same line search and the same convergence
/// test as the Newton iterations.
EquilibriumReport EquilibriumSolver::Internals::MinimizeQuasiNewton(
  const Eigen::VectorXd& restLengths, Points& points, const EquilibriumOptions& options,
  const IterationCallback& callback, const std::vector<const EnergyTerm*>& terms)
{
  EquilibriumReport report;
  const bool factored = options.Method == EquilibriumMethod::FactoredQuasiNewton;
  equilibrium::SolveState state{ restLengths, options, terms,
    factored ? options.Regularization * Network.Stiffness.mean() : 0.0,
    equilibrium::FactorCurvatureScalesOf(terms), report, {} };
  int sinceFactorization = 0;
  int cutSteps = 0; // line searches in a row that cut the step to StaleFactorStep or less
  // The kept factor, where it was made with the same terms; else one at the first iteration
  // that needs a step (a solve that starts at its equilibrium factors nothing).
  bool needFactor = factored && !(options.ReuseFactorization && HasInverseFor(state));
  if (!factored && !Laplacian)
  {
    ScopedTimer timer(report.Timings.Factorization);
    Laplacian.reset(
      new SpringLaplacian(Network, Dofs, options.Regularization * Network.Stiffness.mean()));
    ++report.Factorizations;
  }
  const auto initial = [this, factored](const Eigen::VectorXd& r)
  { return factored ? SolveWithFactor(r) : SolveWithLaplacian(r); };
  LimitedMemoryBfgs bfgs(options.QuasiNewtonPairs, initial);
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
  double windowResidual = 0.0; // the residual StallWindow iterations ago
  for (int iteration = 0; iteration < options.MaxIterations && Dofs.FreePoints > 0; ++iteration)
  {
    report.Residual = g.lpNorm<Eigen::Infinity>() / forceScale;
    if (report.Residual == 0.0)
    {
      report.Converged = true;
      break;
    }
    if (iteration % StallWindow == 0)
    {
      if (iteration > 0 && report.Residual > StallDecrease * windowResidual)
      {
        report.Stalled = true;
        break;
      }
      windowResidual = report.Residual;
    }
    // Slow with this factor: refactor, unless the gradient is already near its tolerance (a
    // few more iterations cost less than a factorization; at most as many again).
    ++sinceFactorization;
    if (iteration == 0 && factored && options.RefactorAtStart &&
      report.Residual >= FinishWithFactorResidual * options.GradientTolerance)
    {
      needFactor = true; // the kept factor was made for other rest lengths (and points)
    }
    const bool nearlyConverged =
      report.Residual < FinishWithFactorResidual * options.GradientTolerance &&
      sinceFactorization <= 2 * options.RefactorQuasiNewtonIterations;
    if (factored &&
      (needFactor ||
        (sinceFactorization > options.RefactorQuasiNewtonIterations && !nearlyConverged)))
    {
      // No factor yet, or slow: a factor at the current point, and the memory starts again.
      if (report.Factorizations >= StallFactorizations)
      {
        report.Stalled = true;
        break;
      }
      if (!FactorProjected(state, points))
      {
        break; // not converged: Minimize goes on with truncated Newton
      }
      bfgs.Clear();
      needFactor = false;
      sinceFactorization = 1;
    }
    Eigen::VectorXd step = bfgs.Direction(g);
    if (rigidlyInvariant)
    {
      RemoveRigidMotion(points, step);
    }
    if (!(step.dot(g) < 0.0))
    {
      bfgs.Clear(); // not a descent direction: start the memory again
      step = initial(-g);
    }
    const double largestMove = equilibrium::LargestMove(step);
    const bool small =
      largestMove / diagonal < options.Tolerance && report.Residual < options.GradientTolerance;
    const LineSearchResult search = BacktrackingLineSearch(
      [&](double t)
      {
        Dofs.AddStep(trial, points, step, t);
        return Energy(state, trial, &trialGradient);
      },
      energy, step.dot(g), small, StepBound(state, points, step));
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
    cutSteps = search.Step <= StaleFactorStep ? cutSteps + 1 : 0;
    if (factored && cutSteps >= StaleFactorCuts && sinceFactorization > StaleFactorCuts)
    {
      needFactor = true; // the factor no longer models the energy here (a jaw that turned)
    }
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

} // namespace springblend
