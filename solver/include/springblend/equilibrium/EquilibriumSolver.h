// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the static equilibrium of a spring network for given rest lengths.
//
// Newton's method on SpringEnergy with a sparse Cholesky factorization (CHOLMOD, supernodal)
// whose symbolic analysis is done once per network and set of fixed points. A numeric
// factorization (of the per-spring projected Hessian: always definite) is kept across
// iterations and solves as the preconditioner of conjugate gradients on the current exact
// Hessian (truncated Newton: near the equilibrium it converges fast, where the projected
// Hessian converges only linearly), and the Hessian is refactored only when the conjugate
// gradients get slow. A backtracking line search never
// lets the energy increase. The rigid-motion null space of a network without fixed points is
// made well posed by a tiny diagonal shift: the gradient of a rigidly invariant energy has no
// component along rigid motions, so the shift changes the steps, not the equilibrium.
#pragma once

#include "springblend/energy/EnergyTerm.h"
#include "springblend/energy/SpringNetwork.h"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace springblend
{

enum class HessianMode : int
{
  /// Per-spring projection: always positive definite, converges linearly.
  Projected = 0,
  /// The exact Hessian where its factorization succeeds and its step descends, the projected
  /// one otherwise.
  ExactWhereDefinite = 1,
};

enum class EquilibriumMethod : int
{
  /// Newton steps by conjugate gradients on the exact Hessian, preconditioned by a kept sparse
  /// Cholesky factor of the projected Hessian (refactored when they get slow).
  TruncatedNewton = 0,
  /// L-BFGS whose initial Hessian is the spring Laplacian (SpringLaplacian.h), factored once
  /// per network: more, much cheaper iterations (an n x n solve with 3 right-hand sides each).
  QuasiNewton = 1,
  /// L-BFGS whose initial Hessian is the kept sparse Cholesky factor of the projected Hessian
  /// (the truncated Newton's preconditioner), refactored after RefactorQuasiNewtonIterations
  /// iterations of one solve: one triangular solve and one gradient per iteration, no Hessian
  /// assembly between factorizations.
  FactoredQuasiNewton = 2,
};

/// The linear algebra under the Newton and L-BFGS iterations (the kept inverse of the
/// projected Hessian): one class each behind HessianInverse
/// (solver/src/equilibrium/HessianInverse.h).
enum class LinearSolver : int
{
  /// A sparse Cholesky factor (CHOLMOD supernodal): exact, its cost grows like n^2 for a 3D
  /// network and its memory like n^(4/3).
  Cholesky = 0,
  /// Smoothed-aggregation algebraic multigrid (one V-cycle): approximate, its cost and memory
  /// grow like the network.
  Multigrid = 1,
  /// Multigrid where the free unknowns are at least EquilibriumTuning::MultigridUnknowns and
  /// the Cholesky factor would have at least EquilibriumTuning::MultigridFactorEntries entries
  /// (a large solid), Cholesky otherwise.
  Automatic = 2,
};

/// The solver's internal tuning: a user sets none of these; tests of the variants and the
/// blender's own solves do. Each is named with the reason for its value (figures:
/// bench/README.md).
struct EquilibriumTuning
{
  /// LinearSolver::Automatic: below this many free unknowns (3 per point) Cholesky without
  /// asking its analysis how large its factor would be ...
  int MultigridUnknowns = 200000;
  /// ... and from there on, multigrid where the Cholesky factor would have at least this many
  /// entries (in single precision about the most a 4 GB run holds beside the network). Below
  /// it Cholesky was the faster on every network measured, large solids included
  /// (bench/README.md, seventeenth round). 0: the unknowns alone decide.
  double MultigridFactorEntries = 8e8;
  /// FactoredQuasiNewton: a solve that has taken this many iterations since its last
  /// factorization refactors at its current point and starts its memory again, unless its
  /// gradient, falling at the rate it has fallen with this factor, reaches its tolerance
  /// within as many more (fewer: more factorizations; more: more iterations; both slower on
  /// the finger and cactus sweeps, measured before the rate's rule, which this also sizes).
  int RefactorQuasiNewtonIterations = 12;
  /// FactoredQuasiNewton: a solve that starts with its gradient above 5 x GradientTolerance
  /// factors at its start point instead of going on with a factor kept from an earlier solve
  /// (made for other rest lengths, it makes little progress there).
  bool RefactorAtStart = true;
  /// Reuse the last factorization (from this solve or an earlier one) as the preconditioner
  /// of conjugate gradients on the current Hessian (a truncated Newton step) and refactor only
  /// when that gets slow. Off: plain Newton, one factorization per iteration (validation).
  bool ReuseFactorization = true;
  /// The conjugate gradients' relative residual in a truncated Newton step ...
  double KrylovTolerance = 1e-2;
  /// ... on the exact Hessian (stopping at a direction of negative curvature; CG on the
  /// projected Hessian when the first direction already has one), or on the projected one.
  bool KrylovExactHessian = true;
  /// With PreventInversion: solve with the inversion barrier from the start instead of first
  /// without it (the blender's self-contact solve at weights whose free solve had to be redone
  /// with the barrier: its solve without the barrier inverts a tet too, and would be redone;
  /// the centaur: bench/README.md).
  bool InversionBarrierFromStart = false;
};

/// How a solve runs and when it has converged.
struct EquilibriumOptions
{
  /// How the equilibrium is found; all stop at the same convergence test.
  EquilibriumMethod Method = EquilibriumMethod::FactoredQuasiNewton;
  /// The kept inverse of the projected Hessian.
  LinearSolver Linear = LinearSolver::Automatic;
  /// Converged when the largest point step is below Tolerance x bounding-box diagonal ...
  double Tolerance = 1e-6;
  /// ... and the largest gradient entry is below GradientTolerance x the force scale: the
  /// largest stiffness of the springs and of the terms whose forces grow like theirs (the
  /// volume and area terms: EnergyTerm::ForceStiffness) times the mean rest length.
  double GradientTolerance = 1e-6;
  /// Iterations at most per solve (a solve that hands over from L-BFGS to truncated Newton
  /// may take as many again).
  int MaxIterations = 1000;
  /// Which Hessian the Newton steps use. Projected by default: with the kept factorizations
  /// it was faster on the finger and cactus sweeps (the exact Hessian is indefinite away from
  /// the equilibrium and costs a failed factorization each time it is tried).
  HessianMode Hessian = HessianMode::Projected;
  /// With SetInversionBarrier: the equilibrium inverts none of the guarded tets that are valid
  /// at the start of the solve. Where the solve without it inverted one, it is redone from the
  /// start with a clamped log barrier (InversionBarrier.h) on them, which is zero unless a tet
  /// comes within 5 % of its size to zero volume. Tets already inverted at the start are free
  /// to come back.
  bool PreventInversion = true;
  /// Keep the energy after every iteration in the report.
  bool RecordEnergies = false;
  EquilibriumTuning Tuning;
};

/// Where the time of solves went, seconds (wall clock).
struct SolveTimings
{
  double Assembly = 0.0;      ///< Hessian assembly
  double Factorization = 0.0; ///< numeric factorizations
  double Triangular = 0.0;    ///< solves with a factor (Newton steps and preconditioning)
  double Energy = 0.0;        ///< energy and gradient (line search included)
  int TriangularSolves = 0;   ///< solves with a factor
  SolveTimings& operator+=(const SolveTimings& other)
  {
    Assembly += other.Assembly;
    Factorization += other.Factorization;
    Triangular += other.Triangular;
    Energy += other.Energy;
    TriangularSolves += other.TriangularSolves;
    return *this;
  }
};

struct EquilibriumReport
{
  bool Converged = false;
  int Iterations = 0;         ///< Newton steps taken
  int Factorizations = 0;     ///< numeric factorizations, including failed ones
  int ProjectedFallbacks = 0; ///< factorizations where the exact Hessian was not used
  int KrylovSteps = 0;        ///< steps solved by preconditioned conjugate gradients
  int KrylovIterations = 0;   ///< their conjugate-gradient iterations
  int BarrierSolves = 0; ///< 1 where the solve had the inversion barrier (from the start or redone)
  int InversionRedos = 0; ///< 1 where it inverted a tet and was redone with the barrier
  /// The linear algebra used (Automatic resolved by the network's size).
  LinearSolver Linear = LinearSolver::Cholesky;
  double InitialEnergy = 0.0;
  double Energy = 0.0;   ///< at the returned configuration
  double Step = 0.0;     ///< the last step's largest point move / diagonal
  double Residual = 0.0; ///< the last gradient's largest entry / force scale
  bool Aborted = false;  ///< the progress callback asked to stop
  /// L-BFGS stopped making progress (its gradient fell less than tenfold in 40 iterations, or
  /// it needed a ninth factorization) and handed over to truncated Newton
  /// (FactoredQuasiNewton) or stopped (QuasiNewton).
  bool Stalled = false;
  /// The path the solve took, in words: the minimizers in order and why one handed over, the
  /// linear algebra and why, the inversion barrier's redo ("factored L-BFGS, stalled ->
  /// truncated Newton; Cholesky (automatic: 8,448 unknowns)").
  std::string Path;
  SolveTimings Timings;         ///< where the time went
  std::vector<double> Energies; ///< after each iteration (RecordEnergies), first is initial
};

/// Called once per Newton iteration with the iteration number and energy; return false to stop.
using IterationCallback = std::function<bool(int iteration, double energy)>;

class EquilibriumSolver
{
public:
  /// Prepare the solve over `network`; `fixedPoints` (empty, or one flag per point) marks the
  /// points held where they are. Does the symbolic analysis of the Hessian.
  EquilibriumSolver(const SpringNetwork& network, std::vector<bool> fixedPoints = {});
  ~EquilibriumSolver();
  EquilibriumSolver(const EquilibriumSolver&) = delete;
  EquilibriumSolver& operator=(const EquilibriumSolver&) = delete;

  /// Minimize the energy of the springs for `restLengths` (#S) plus the other `terms` (the
  /// volume term, contact), starting from and writing into `points` (#P by 3). Fixed points
  /// keep their rows of `points`. Returns the best iterate when it does not converge.
  EquilibriumReport Solve(const Eigen::VectorXd& restLengths, Points& points,
    const EquilibriumOptions& options = {}, const IterationCallback& callback = {},
    const std::vector<const EnergyTerm*>& terms = {});

  int NumberOfFreeDegreesOfFreedom() const;

  /// The linear algebra a solve with `options` uses here (Automatic resolved by the size).
  LinearSolver LinearSolverFor(const EquilibriumOptions& options) const;

  /// The symbolic analysis (fill-reducing ordering, supernodes) of the factor that solves with
  /// `options` keep, which the first such solve makes otherwise; nothing for multigrid. It
  /// depends only on the network and the fixed points: a network build makes it, so that the
  /// first blend only factors (on the ICT face a good part of a sweep's first step;
  /// bench/README.md).
  void Prepare(const EquilibriumOptions& options = {});

  /// The inversion barrier (PreventInversion) over `shapes` (all network points of each shape,
  /// source first): it keeps valid the tets that are valid in every shape (a blend towards a
  /// shape in which a tet is inverted must be free to invert it), and it reaches no shape: a
  /// tet feels it only below half its smallest volume in the shapes. Without it (the default)
  /// no barrier is added.
  void SetInversionBarrier(const std::vector<Points>& shapes);

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace springblend
