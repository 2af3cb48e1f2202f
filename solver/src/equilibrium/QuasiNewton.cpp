// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: L-BFGS's two-loop recursion and the quasi-Newton iterations of the
// equilibrium.
#include "equilibrium/QuasiNewton.h"

#include "equilibrium/EquilibriumInternals.h"
#include "equilibrium/LineSearch.h"
#include "geometry/RigidMotion.h"

#include <cmath>
#include <vector>

namespace springblend
{

namespace
{
/// FactoredQuasiNewton: StaleFactorCuts line searches in a row that had to cut the step to
/// StaleFactorStep or less, after the first step from a factor, refactor at the next iteration.
constexpr double StaleFactorStep = 0.125;
constexpr int StaleFactorCuts = 2;
/// RefactorAtStart: a solve whose gradient starts within this many times its tolerance goes on
/// with the factor it has (that close, a few more iterations cost less than a factorization).
/// 5 with the area term's force scale keeps the starts refactoring that need it (the cactus
/// sweep's steps kept their old factor at 20 and took three times the iterations;
/// bench/README.md).
constexpr double KeepFactorAtStartResidual = 5.0;
/// A factor is kept at most this many times RefactorQuasiNewtonIterations however fast its
/// gradient fell: the rate since the factor was made, its first fast iterations included, can
/// hide a stall near the tolerance (the 64k bar's steps kept one factor for up to 26).
constexpr int MaxKeptFactorHorizons = 4;
/// A solve whose gradient has not fallen tenfold in StallWindow iterations has stalled (L-BFGS
/// crawling against a term its pairs do not learn, as a stiff volume term): it stops, and
/// Minimize goes on by truncated Newton from where it got.
constexpr int StallWindow = 40;
constexpr double StallDecrease = 0.1;
/// ... and so has one that needs a factorization after this many (a factor that stops
/// modelling the energy after a step or two: a blend passing tets through zero volume).
constexpr int StallFactorizations = 8;
/// The (s, y) pairs L-BFGS keeps: the usual choice (Nocedal and Wright); more cost memory and
/// time per iteration and gained nothing on the sweeps.
constexpr int QuasiNewtonPairs = 10;

/// When FactoredQuasiNewton makes a new factor: where it has none fit for the solve (none kept,
/// or one made for other rest lengths and points: RefactorAtStart), after
/// RefactorQuasiNewtonIterations with one factor unless the gradient, falling at the rate it has
/// fallen since that factor was made, reaches its tolerance within as many more, and after
/// StaleFactorCuts cut steps in a row (a factor that no longer models the energy here: a jaw
/// that turned).
class FactorSchedule
{
public:
  /// `keptIsNear`: the factor kept is one made for nearly these rest lengths (a nudge), used
  /// from the start.
  FactorSchedule(const EquilibriumOptions& options, bool needFactor, bool keptIsNear)
    : Options(options)
    , Need(needFactor)
    , KeptIsNear(keptIsNear)
  {
  }

  bool Due(int iteration, double residual)
  {
    ++this->Since;
    if (iteration == 0 && this->Options.Tuning.RefactorAtStart && !this->KeptIsNear &&
      residual >= KeepFactorAtStartResidual * this->Options.GradientTolerance)
    {
      this->Need = true;
    }
    if (iteration == 0)
    {
      this->FactorResidual = residual; // a kept factor's rate counts from this solve's start
    }
    const int horizon = this->Options.Tuning.RefactorQuasiNewtonIterations;
    return this->Need ||
      (this->Since > horizon &&
        (this->Since > MaxKeptFactorHorizons * horizon || !WithinReach(residual)));
  }

  /// A factor was made where the gradient's residual is `residual`.
  void Refactored(double residual)
  {
    this->Need = false;
    this->Since = 1;
    this->FactorResidual = residual;
  }

  /// After a line search that took `step` of the direction.
  void Stepped(double step)
  {
    this->CutSteps = step <= StaleFactorStep ? this->CutSteps + 1 : 0;
    this->Need = this->Need || (this->CutSteps >= StaleFactorCuts && this->Since > StaleFactorCuts);
  }

private:
  /// Whether the gradient's residual, falling geometrically at the rate it has fallen over the
  /// Since - 1 iterations with this factor, reaches GradientTolerance within another
  /// RefactorQuasiNewtonIterations. A factor that converges linearly but steadily (a large
  /// network's step against the stiff area term) is worth finishing with: a factorization of a
  /// large network costs tens of its iterations (bench/README.md).
  bool WithinReach(double residual) const
  {
    const double tolerance = this->Options.GradientTolerance;
    if (residual < tolerance)
    {
      return true;
    }
    if (!(residual < this->FactorResidual) || this->Since < 2)
    {
      return false; // no progress with this factor
    }
    const double perIteration = std::log(residual / this->FactorResidual) / (this->Since - 1);
    return std::log(tolerance / residual) / perIteration <=
      this->Options.Tuning.RefactorQuasiNewtonIterations;
  }

  const EquilibriumOptions& Options;
  bool Need;
  bool KeptIsNear;
  int Since = 0;    // iterations with the current factor
  int CutSteps = 0; // line searches in a row that cut the step to StaleFactorStep or less
  double FactorResidual = 0.0; // the residual where the current factor's iterations began
};

/// Whether the gradient has not fallen tenfold over the last StallWindow iterations.
class StallWatch
{
public:
  bool Stalled(int iteration, double residual)
  {
    if (iteration % StallWindow != 0)
    {
      return false;
    }
    if (iteration > 0 && residual > StallDecrease * this->WindowResidual)
    {
      return true;
    }
    this->WindowResidual = residual;
    return false;
  }

private:
  double WindowResidual = 0.0; // the residual StallWindow iterations ago
};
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

/// L-BFGS's initial inverse Hessian: the kept factor (FactoredQuasiNewton) or the spring
/// Laplacian's, made once per network.
std::function<Eigen::VectorXd(const Eigen::VectorXd&)>
EquilibriumSolver::Internals::InitialInverseHessian(bool factored, EquilibriumReport& report)
{
  if (!factored && !Laplacian)
  {
    ScopedTimer timer(report.Timings.Factorization);
    Laplacian.reset(
      new SpringLaplacian(Network, Dofs, equilibrium::Regularization * Network.Stiffness.mean()));
    ++report.Factorizations;
  }
  return [this, factored](const Eigen::VectorXd& r)
  { return factored ? SolveWithFactor(r) : SolveWithLaplacian(r); };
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
    factored ? equilibrium::Regularization * Network.Stiffness.mean() : 0.0,
    equilibrium::FactorCurvatureScalesOf(terms), report, {} };
  // The kept factor, where it was made with the same terms; else one at the first iteration
  // that needs a step (a solve that starts at its equilibrium factors nothing).
  const bool reuse = options.Tuning.ReuseFactorization;
  FactorSchedule schedule(
    options, !(reuse && HasInverseFor(state)), reuse && KeptInverseIsNear(state));
  StallWatch stall;
  const auto initial = InitialInverseHessian(factored, report);
  LimitedMemoryBfgs bfgs(QuasiNewtonPairs, initial);
  const bool rigidlyInvariant = Dofs.AllFree() &&
    std::all_of(terms.begin(), terms.end(),
      [](const EnergyTerm* term) { return term->IsRigidlyInvariant(); });
  Eigen::VectorXd gradient, trialGradient;
  double energy = 0.0;
  const SolveScales scales = BeginSolve(state, points, gradient, energy);
  const double diagonal = scales.Diagonal, forceScale = scales.Force;
  Eigen::VectorXd g = Dofs.Restrict(gradient);
  Points trial = points;
  for (int iteration = 0; iteration < options.MaxIterations && Dofs.FreePoints > 0; ++iteration)
  {
    report.Residual = g.lpNorm<Eigen::Infinity>() / forceScale;
    if (equilibrium::AtRest(report.Residual, g, options))
    {
      report.Converged = true;
      break;
    }
    if (stall.Stalled(iteration, report.Residual))
    {
      report.Stalled = true;
      break;
    }
    if (factored && schedule.Due(iteration, report.Residual))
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
      schedule.Refactored(report.Residual);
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
    schedule.Stepped(search.Step);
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
