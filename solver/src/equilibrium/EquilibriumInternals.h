// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the inside of EquilibriumSolver, shared by its units: the per-solve
// state, the kept factorization and assembly, and the two minimizers (truncated Newton in
// NewtonIterations.cpp, L-BFGS in QuasiNewton.cpp).
#pragma once

#include "equilibrium/HessianInverse.h"
#include "geometry/RigidMotion.h"
#include "geometry/Timing.h"
#include "linalg/HessianAssembly.h"
#include "linalg/SpringLaplacian.h"

#include "springblend/energy/SpringEnergy.h"
#include "springblend/equilibrium/EquilibriumSolver.h"
#include "springblend/geometry/Geometry.h"

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace springblend
{

namespace equilibrium
{

/// Diagonal shift relative to the mean stiffness: keeps the rigid modes well posed and changes
/// no equilibrium (the gradient has no rigid component).
constexpr double Regularization = 1e-9;
/// After the exact Hessian was found indefinite in a solve, it is tried again only once the
/// residual (as in GradientTolerance) is below this: near the equilibrium it is definite.
constexpr double ExactHessianResidual = 1e-3;
/// A factor kept from an earlier solve whose rest lengths differ from this one's by at most
/// this fraction each is used from the start (RefactorAtStart does not apply): a nudge of the
/// weights by 1e-4 after a sweep changes the cactus's by about 1e-5, one of its 36 sweep steps
/// by about 1e-2.
constexpr double KeptFactorRestChange = 1e-3;
/// A solve whose largest gradient entry is within this fraction of GradientTolerance is at its
/// equilibrium to round-off (a network at rest: a frame at a shape's pose, whose gradient is
/// 5e-15 of the force scale on the finger), with no step and no factorization to take.
constexpr double RoundOffResidual = 1e-6;

/// Whether a solve is at its equilibrium to round-off (RoundOffResidual): the free gradient `g`
/// finite (the largest entry of one with a NaN may read as small) and its `residual` (the
/// largest entry over the force scale) that small.
inline bool AtRest(double residual, const Eigen::VectorXd& g, const EquilibriumOptions& options)
{
  return residual <= RoundOffResidual * options.GradientTolerance && g.allFinite();
}
/// A truncated Newton step's conjugate gradients: at most this many iterations ...
constexpr int MaxKrylovIterations = 25;
/// ... and a step that needed more than this is taken, then the Hessian is refactored (the
/// kept factor no longer preconditions well).
constexpr int RefactorKrylovIterations = 12;

/// What one Solve carries from iteration to iteration.
struct SolveState
{
  const Eigen::VectorXd& RestLengths;
  const EquilibriumOptions& Options;
  std::vector<const EnergyTerm*> Terms; ///< beside the springs
  double Shift = 0.0;                   ///< the diagonal regularization
  std::vector<double> CurvatureScales;  ///< of the terms (FactorCurvatureScalesOf)
  EquilibriumReport& Report;
  bool Refactor = false;    ///< the next step needs a new factorization
  bool ExactFailed = false; ///< once indefinite here, the exact Hessian waits for the end
};

/// Whether a tet flagged in `valid` is inverted (zero or negative volume) at `points`.
inline bool InvertsAny(const std::vector<bool>& valid, const Points& points, const Tetrahedra& tets)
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

/// `later`, a solve that went on after (or redid) `earlier`, reports both: the earlier one's
/// start energy and the counts and timings of the two together.
inline void AddEarlierSolve(EquilibriumReport& later, const EquilibriumReport& earlier)
{
  later.InitialEnergy = earlier.InitialEnergy;
  later.Iterations += earlier.Iterations;
  later.Factorizations += earlier.Factorizations;
  later.ProjectedFallbacks += earlier.ProjectedFallbacks;
  later.KrylovSteps += earlier.KrylovSteps;
  later.KrylovIterations += earlier.KrylovIterations;
  later.Timings += earlier.Timings;
  later.Stalled = later.Stalled || earlier.Stalled;
}

/// The CurvatureScale of the `terms` that a kept factor must have been made with: all but
/// the local ones (EnergyTerm::IsLocal), which a factor without them still preconditions.
inline std::vector<double> FactorCurvatureScalesOf(const std::vector<const EnergyTerm*>& terms)
{
  std::vector<double> scales;
  for (const EnergyTerm* term : terms)
  {
    if (!term->IsLocal())
    {
      scales.push_back(term->CurvatureScale());
    }
  }
  return scales;
}

/// The largest point move of a 3#free step.
inline double LargestMove(const Eigen::VectorXd& step)
{
  double largest = 0.0;
  for (Eigen::Index p = 0; p < step.size() / 3; ++p)
  {
    largest = std::max(largest, step.segment<3>(3 * p).norm());
  }
  return largest;
}

} // namespace equilibrium

struct EquilibriumSolver::Internals
{
  const SpringNetwork& Network;
  DegreesOfFreedom Dofs;
  HessianAssembly Assembly;
  /// The kept inverse of the projected Hessian, of the kind InverseKind (made by the first
  /// solve that needs one, again when a solve asks for another kind).
  std::unique_ptr<HessianInverse> Inverse;
  LinearSolver InverseKind = LinearSolver::Cholesky;
  std::vector<double> FactorCurvatureScales; ///< the kept factor's terms' CurvatureScale
  Eigen::VectorXd FactorRestLengths;         ///< the rest lengths the kept factor was made for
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
  }

  /// The kind `options` ask for, Automatic resolved by the size of this network (and, from
  /// MultigridUnknowns on, by the factor's fill), with the reason in words for the report.
  std::pair<LinearSolver, std::string> KindAndReason(const EquilibriumOptions& options) const
  {
    if (options.Linear != LinearSolver::Automatic)
    {
      return { options.Linear, "asked for" };
    }
    const std::string unknowns = "automatic: " + std::to_string(3 * Dofs.FreePoints) + " unknowns";
    if (3 * Dofs.FreePoints < options.Tuning.MultigridUnknowns)
    {
      return { LinearSolver::Cholesky, unknowns };
    }
    if (options.Tuning.MultigridFactorEntries <= 0.0 || FillEntries <= 0.0)
    {
      return { LinearSolver::Multigrid,
        unknowns + ", at least " + std::to_string(options.Tuning.MultigridUnknowns) };
    }
    const std::string fill = "the factor's fill " +
      std::to_string(static_cast<long long>(FillEntries)) + " entries (" +
      std::to_string(static_cast<int>(FillEntries / (3.0 * Dofs.FreePoints))) + " per unknown)";
    return FillEntries < options.Tuning.MultigridFactorEntries
      ? std::make_pair(LinearSolver::Cholesky, unknowns + ", but " + fill)
      : std::make_pair(LinearSolver::Multigrid, unknowns + ", " + fill);
  }
  LinearSolver KindFor(const EquilibriumOptions& options) const
  {
    return KindAndReason(options).first;
  }

  /// Automatic above MultigridUnknowns: the Cholesky factor's entries, from its analysis
  /// (made once per solver; the analyzed factor is kept where it is chosen).
  void MeasureFill(const EquilibriumOptions& options)
  {
    if (FillEntries != 0.0 || options.Linear != LinearSolver::Automatic ||
      3 * Dofs.FreePoints < options.Tuning.MultigridUnknowns ||
      options.Tuning.MultigridFactorEntries <= 0.0)
    {
      return;
    }
    // (-1: measured, but the factor cannot say (no CHOLMOD): the unknowns alone decide.)
    const double entries = InverseOf(LinearSolver::Cholesky).FactorEntries();
    FillEntries = entries > 0.0 ? entries : -1.0;
  }
  double FillEntries = 0.0; ///< MeasureFill's: the Cholesky factor's entries (0: not
                            ///< measured yet)

  /// The kept inverse of `kind` (a new, empty one where the kept one is of another kind).
  HessianInverse& InverseOf(LinearSolver kind)
  {
    if (!Inverse || InverseKind != kind)
    {
      Inverse = HessianInverse::Create(kind, Assembly.Lower());
      InverseKind = kind;
    }
    return *Inverse;
  }

  /// Whether a solve with the kept inverse is the Newton step of the Hessian assembled last:
  /// an exact factor of it, with no blocks off the factor's pattern (self-contact pairs make
  /// the factor a preconditioner only: their coupling is not in it).
  bool SolveIsNewtonStep() const
  {
    return Inverse && Inverse->IsExact() && Assembly.OffPattern().empty();
  }

  /// Whether a kept inverse of `kind` was made with the terms of `state`.
  bool HasInverseFor(const equilibrium::SolveState& state) const
  {
    return Inverse && InverseKind == KindFor(state.Options) && Inverse->HasFactor() &&
      FactorCurvatureScales == state.CurvatureScales;
  }

  /// Whether the kept inverse fits `state` (HasInverseFor) and was made for rest lengths that
  /// differ from its by at most KeptFactorRestChange each (a nudge of the weights).
  bool KeptInverseIsNear(const equilibrium::SolveState& state) const
  {
    if (!HasInverseFor(state) || FactorRestLengths.size() != state.RestLengths.size())
    {
      return false;
    }
    const Eigen::ArrayXd change =
      (state.RestLengths - FactorRestLengths).array().abs() / state.RestLengths.array().abs();
    return change.size() == 0 || change.maxCoeff() <= equilibrium::KeptFactorRestChange;
  }

  /// A new inverse of the Hessian assembled last (at `points`); false where it failed.
  bool FactorizeAssembled(equilibrium::SolveState& state, const Points& points);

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
    return Inverse->Solve(b);
  }

  /// H^-1 b with the fresh factor of the Hessian assembled last: a Newton step. A
  /// single-precision factor's solve is refined once (x += H^-1 (b - H x)), since its error,
  /// small against the step, is not small against a stiff penalty's force (a pressing contact:
  /// unrefined, the finger pressed by a blocking sphere converged far slower; bench/README.md).
  Eigen::VectorXd NewtonSolve(const Eigen::VectorXd& b)
  {
    Eigen::VectorXd x = SolveWithFactor(b);
    if (Inverse->IsSinglePrecision())
    {
      x += SolveWithFactor(Eigen::VectorXd(b - Assembly.Multiply(x)));
    }
    return x;
  }

  /// The total energy (springs and the other terms) at `x`; its gradient into `g` when given.
  double Energy(equilibrium::SolveState& state, const Points& x, Eigen::VectorXd* g) const
  {
    ScopedTimer timer(state.Report.Timings.Energy);
    double e = SpringEnergy(Network, state.RestLengths, x, g);
    for (const EnergyTerm* term : state.Terms)
    {
      e += term->Energy(x, g);
    }
    return e;
  }

  /// The largest fraction of `step` (3#free) from `points` that the terms allow a line search
  /// (EnergyTerm::StepBound: self-contact keeps the surface from passing through itself).
  double StepBound(
    equilibrium::SolveState& state, const Points& points, const Eigen::VectorXd& step) const
  {
    double bound = 1.0;
    Points to;
    for (const EnergyTerm* term : state.Terms)
    {
      if (to.rows() == 0)
      {
        to = points;
        Dofs.AddStep(to, points, step, 1.0);
      }
      ScopedTimer timer(state.Report.Timings.Energy);
      bound = std::min(bound, term->StepBound(points, to));
    }
    return bound;
  }

  void Assemble(equilibrium::SolveState& state, const Points& points, bool project)
  {
    ScopedTimer timer(state.Report.Timings.Assembly);
    Assembly.Assemble(state.RestLengths, points, project, state.Shift, state.Terms);
  }

  EquilibriumReport Minimize(const Eigen::VectorXd& restLengths, Points& points,
    const EquilibriumOptions& options, const IterationCallback& callback,
    const std::vector<const EnergyTerm*>& terms);
  /// Minimize without the report's Linear.
  EquilibriumReport MinimizeWith(const Eigen::VectorXd& restLengths, Points& points,
    const EquilibriumOptions& options, const IterationCallback& callback,
    const std::vector<const EnergyTerm*>& terms);
  EquilibriumReport MinimizeTruncatedNewton(const Eigen::VectorXd& restLengths, Points& points,
    const EquilibriumOptions& options, const IterationCallback& callback,
    const std::vector<const EnergyTerm*>& terms);
  EquilibriumReport MinimizeQuasiNewton(const Eigen::VectorXd& restLengths, Points& points,
    const EquilibriumOptions& options, const IterationCallback& callback,
    const std::vector<const EnergyTerm*>& terms);
  /// The start of a solve at `points`: the triangular-solve counters reset, the energy and
  /// `gradient` there (the energy recorded in the report), and the scales of the convergence
  /// test (the points' diagonal, the force of the stiffest spring at the mean rest length).
  struct SolveScales
  {
    double Diagonal = 1.0;
    double Force = 1.0;
  };
  SolveScales BeginSolve(equilibrium::SolveState& state, const Points& points,
    Eigen::VectorXd& gradient, double& energy);
  std::unique_ptr<SpringLaplacian> Laplacian; ///< made by the first quasi-Newton solve
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> InitialInverseHessian(
    bool factored, EquilibriumReport& report);
  /// A factorization of the projected Hessian at `points` kept (false where it failed).
  bool FactorProjected(equilibrium::SolveState& state, const Points& points);
  Eigen::VectorXd KrylovStep(
    equilibrium::SolveState& state, const Points& points, const Eigen::VectorXd& g);
  Eigen::VectorXd FactorizedStep(
    equilibrium::SolveState& state, const Points& points, const Eigen::VectorXd& g);
  double ExtendStep(equilibrium::SolveState& state, Points& points, const Eigen::VectorXd& step,
    double slope, double& energy, Eigen::VectorXd& gradient);

  /// The Newton direction at `points` for the free gradient `g`: a truncated Newton step
  /// with the kept factor when it is fresh enough (`krylov` true), else one with a new
  /// factorization; without rigid motions when nothing holds the shape. Empty when nothing
  /// sound came out.
  Eigen::VectorXd Direction(
    equilibrium::SolveState& state, const Points& points, const Eigen::VectorXd& g, bool& krylov)
  {
    Eigen::VectorXd step;
    krylov = false;
    if (!state.Refactor && equilibrium::MaxKrylovIterations > 0)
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

} // namespace springblend
