// SPDX-License-Identifier: BSD-3-Clause
// The equilibrium solver: energy never increases, equilibria are reached, rest stays at rest,
// fixed points stay fixed.
#include "TestShapes.h"

#include "springblend/energy/Contact.h"
#include "springblend/energy/SpringEnergy.h"
#include "springblend/equilibrium/EquilibriumSolver.h"
#include "springblend/geometry/Geometry.h"
#include "springblend/network/Tetrahedralize.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

using namespace springblend;

namespace
{

using springblend_test::Perturbed;
using Fixture = springblend_test::Ball;

Fixture MakeBall()
{
  return springblend_test::MakeBall(2, { 1.0, 0.1 });
}

/// L-BFGS on the kept factor, refactored after 3 iterations with one factor (unless its
/// gradient reaches its tolerance within 3 more).
EquilibriumOptions FactoredEveryThree()
{
  EquilibriumOptions options;
  options.Method = EquilibriumMethod::FactoredQuasiNewton;
  options.Tuning.RefactorQuasiNewtonIterations = 3;
  return options;
}

/// The ball's spring lengths with its points moved by up to 5 % (`seed`).
Eigen::VectorXd PerturbedRestLengths(const Fixture& ball, unsigned seed)
{
  return ball.Network.Lengths(Perturbed(ball.Rest, 0.05, seed));
}

} // namespace

class EquilibriumModes : public ::testing::TestWithParam<HessianMode>
{
};

TEST_P(EquilibriumModes, EnergyNeverIncreasesAndTheRestShapeIsRecovered)
{
  const Fixture ball = MakeBall();
  Points x = Perturbed(ball.Rest, 0.15, 11);
  EquilibriumSolver solver(ball.Network);
  EquilibriumOptions options;
  options.Hessian = GetParam();
  options.RecordEnergies = true;
  const Eigen::VectorXd rest = ball.Network.Lengths(ball.Rest);
  const EquilibriumReport report = solver.Solve(rest, x, options);
  ASSERT_TRUE(report.Converged) << report.Iterations << " iterations, residual " << report.Residual;
  for (size_t i = 1; i < report.Energies.size(); ++i)
  {
    EXPECT_LE(report.Energies[i], report.Energies[i - 1]) << "iteration " << i;
  }
  EXPECT_LT(report.Energy, 1e-12 * report.InitialEnergy);
  EXPECT_LT(RigidDeviation(x, ball.Rest, x.rows()), 1e-5 * BoundingBoxDiagonal(ball.Rest));
  // The gradient really vanishes.
  Eigen::VectorXd gradient;
  SpringEnergy(ball.Network, rest, x, &gradient);
  EXPECT_LT(gradient.lpNorm<Eigen::Infinity>(), 1e-6 * rest.mean());
}

INSTANTIATE_TEST_SUITE_P(Hessians, EquilibriumModes,
  ::testing::Values(HessianMode::Projected, HessianMode::ExactWhereDefinite));

TEST(Equilibrium, ExactAndProjectedHessiansReachTheSameEquilibrium)
{
  const Fixture ball = MakeBall();
  // Rest lengths of a squashed ball: a true equilibrium with springs in tension and compression.
  Points squashed = ball.Rest;
  squashed.col(2) *= 0.6;
  Eigen::VectorXd rest = 0.5 * (ball.Network.Lengths(ball.Rest) + ball.Network.Lengths(squashed));
  EquilibriumSolver solver(ball.Network);
  EquilibriumOptions options;
  options.MaxIterations = 500;
  int iterations[2];
  double energies[2];
  for (int mode = 0; mode < 2; ++mode)
  {
    Points x = ball.Rest;
    options.Hessian = static_cast<HessianMode>(mode);
    const EquilibriumReport report = solver.Solve(rest, x, options);
    ASSERT_TRUE(report.Converged);
    iterations[mode] = report.Iterations;
    energies[mode] = report.Energy;
  }
  EXPECT_LE(iterations[1], iterations[0]) << "the exact Hessian should not be slower";
  EXPECT_NEAR(energies[0], energies[1], 1e-6 * energies[0]);
}

TEST(Equilibrium, ANetworkAtRestStaysAtRest)
{
  const Fixture ball = MakeBall();
  Points x = ball.Rest;
  EquilibriumSolver solver(ball.Network);
  const EquilibriumReport report = solver.Solve(ball.Network.Lengths(ball.Rest), x);
  EXPECT_TRUE(report.Converged);
  EXPECT_LE(report.Iterations, 1);
  EXPECT_LT((x - ball.Rest).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Equilibrium, FixedPointsStayWhereTheyAre)
{
  const Fixture ball = MakeBall();
  std::vector<bool> fixed(ball.Network.NumberOfPoints, false);
  for (int p = 0; p < ball.Network.NumberOfSurfacePoints; ++p)
  {
    fixed[p] = true;
  }
  Points x = ball.Rest;
  x.topRows(ball.Network.NumberOfSurfacePoints) *= 1.2; // inflate the held surface
  const Points held = x.topRows(ball.Network.NumberOfSurfacePoints);
  EquilibriumSolver solver(ball.Network, fixed);
  const EquilibriumReport report = solver.Solve(ball.Network.Lengths(ball.Rest), x);
  EXPECT_TRUE(report.Converged);
  EXPECT_EQ(x.topRows(ball.Network.NumberOfSurfacePoints), held);
  EXPECT_LT(report.Energy, report.InitialEnergy);
}

TEST(Equilibrium, MaxIterationsReturnsTheBestIterateUnconverged)
{
  const Fixture ball = MakeBall();
  Points x = Perturbed(ball.Rest, 0.3, 5);
  EquilibriumSolver solver(ball.Network);
  EquilibriumOptions options;
  options.Method = EquilibriumMethod::TruncatedNewton;
  options.MaxIterations = 1;
  options.Hessian = HessianMode::Projected;
  const EquilibriumReport report = solver.Solve(ball.Network.Lengths(ball.Rest), x, options);
  EXPECT_FALSE(report.Converged);
  EXPECT_EQ(report.Iterations, 1);
  EXPECT_LT(report.Energy, report.InitialEnergy);
}

EquilibriumOptions Newton()
{
  EquilibriumOptions options;
  options.Method = EquilibriumMethod::TruncatedNewton;
  return options;
}

/// A warm-started sweep squashing the ball to `squash` of its height in `steps` solves.
struct Sweep
{
  Points Result;
  int Iterations = 0;
  int Factorizations = 0;
};

Sweep SquashBall(const Fixture& ball, double squash, int steps, const EquilibriumOptions& options)
{
  Points squashed = ball.Rest;
  squashed.col(2) *= squash;
  const Eigen::VectorXd r0 = ball.Network.Lengths(ball.Rest);
  const Eigen::VectorXd r1 = ball.Network.Lengths(squashed);
  EquilibriumSolver solver(ball.Network);
  Sweep sweep;
  sweep.Result = ball.Rest;
  for (int step = 1; step <= steps; ++step)
  {
    const double t = static_cast<double>(step) / steps;
    const EquilibriumReport report = solver.Solve((1 - t) * r0 + t * r1, sweep.Result, options);
    EXPECT_TRUE(report.Converged) << "step " << step;
    sweep.Iterations += report.Iterations;
    sweep.Factorizations += report.Factorizations;
  }
  return sweep;
}

TEST(Equilibrium, ReusedFactorizationsReachThePlainNewtonEquilibriumWithFewerFactorizations)
{
  const Fixture ball = MakeBall();
  EquilibriumOptions plain = Newton(), reused = Newton();
  plain.Tuning.ReuseFactorization = false;
  const Sweep a = SquashBall(ball, 0.7, 5, plain);
  const Sweep b = SquashBall(ball, 0.7, 5, reused);
  EXPECT_LT(b.Factorizations, a.Factorizations);
  EXPECT_LT(
    RigidDeviation(b.Result, a.Result, a.Result.rows()), 1e-5 * BoundingBoxDiagonal(ball.Rest));
}

TEST(Equilibrium, TruncatedNewtonOnTheExactHessianNeedsFewerIterationsThanOnTheProjectedOne)
{
  const Fixture ball = MakeBall();
  EquilibriumOptions projected = Newton(), exact = Newton();
  projected.Tuning.KrylovExactHessian = false;
  const Sweep a = SquashBall(ball, 0.6, 8, projected);
  const Sweep b = SquashBall(ball, 0.6, 8, exact);
  EXPECT_LT(b.Iterations, a.Iterations);
  EXPECT_LT(
    RigidDeviation(b.Result, a.Result, a.Result.rows()), 1e-5 * BoundingBoxDiagonal(ball.Rest));
}

TEST(Equilibrium, WithoutFixedPointsTheStepsDoNotMoveTheCentroid)
{
  const Fixture ball = MakeBall();
  Points x = Perturbed(ball.Rest, 0.15, 13);
  const Eigen::RowVector3d before = x.colwise().mean();
  EquilibriumSolver solver(ball.Network);
  solver.Solve(ball.Network.Lengths(ball.Rest), x);
  EXPECT_LT((x.colwise().mean() - before).norm(), 1e-9);
}

TEST(Contact, ThePenaltysForceAndCurvatureAreItsDerivativesAndContinuous)
{
  for (const double smoothing : { 0.0, 0.2 })
  {
    ContactPenalty penalty;
    penalty.Stiffness = 3.0;
    penalty.Smoothing = smoothing;
    EXPECT_EQ(penalty.PointEnergy(0.0), 0.0);
    EXPECT_EQ(penalty.Force(0.0), 0.0);
    EXPECT_EQ(penalty.Curvature(0.0), 0.0);
    const double h = 1e-6;
    for (const double d : { 0.05, 0.15, 0.2, 0.25, 0.7 })
    {
      const double force = (penalty.PointEnergy(d + h) - penalty.PointEnergy(d - h)) / (2 * h);
      const double curvature = (penalty.Force(d + h) - penalty.Force(d - h)) / (2 * h);
      EXPECT_NEAR(penalty.Force(d), force, 1e-6) << smoothing << " " << d;
      EXPECT_NEAR(penalty.Curvature(d), curvature, 1e-5) << smoothing << " " << d;
    }
    if (smoothing > 0.0)
    {
      // Beyond the smoothing depth the curvature is the stiffness itself.
      EXPECT_DOUBLE_EQ(penalty.Curvature(0.5), penalty.Stiffness);
    }
  }
}

TEST(Equilibrium, TheInversionBarrierKeepsValidTetsValid)
{
  // Rest lengths of a folded ball: one interior point mirrored through the plane of a face of
  // one of its tets, so the rest shape has inverted tets. From the valid ball, the plain solve
  // goes to the folded shape (zero energy); with the barrier no valid tet inverts.
  const Fixture ball = MakeBall();
  const Tetrahedra& tets = ball.Network.Tets;
  // The first interior point, and a tet it is a corner of.
  const int moved = ball.Network.NumberOfSurfacePoints;
  ASSERT_LT(moved, ball.Network.NumberOfPoints);
  Eigen::Index t = 0;
  while (t < tets.rows() && (tets.row(t).array() != moved).all())
  {
    ++t;
  }
  ASSERT_LT(t, tets.rows());
  int corner = 0;
  while (tets(t, corner) != moved)
  {
    ++corner;
  }
  const Eigen::Vector3d a = ball.Rest.row(tets(t, (corner + 1) % 4));
  const Eigen::Vector3d b = ball.Rest.row(tets(t, (corner + 2) % 4));
  const Eigen::Vector3d c = ball.Rest.row(tets(t, (corner + 3) % 4));
  const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
  Points folded = ball.Rest;
  const Eigen::Vector3d p = folded.row(moved);
  folded.row(moved) = (p - 2.0 * (p - a).dot(normal) * normal).transpose();
  const Eigen::VectorXd restVolumes = TetrahedronVolumes(ball.Rest, tets);
  ASSERT_GT(CountInvertedTetrahedra(TetrahedronVolumes(folded, tets), restVolumes), 0);
  const Eigen::VectorXd rest = ball.Network.Lengths(folded);
  // Only the moved point is free: the rest of the ball holds it in place.
  std::vector<bool> fixed(ball.Network.NumberOfPoints, true);
  fixed[moved] = false;
  // Without the barrier, with it on a redo, with it from the start (no solve to redo).
  Points redone;
  int redoIterations = 0;
  for (const int variant : { 0, 1, 2 })
  {
    EquilibriumSolver solver(ball.Network, fixed);
    solver.SetInversionBarrier({ ball.Rest });
    EquilibriumOptions options;
    options.PreventInversion = variant > 0;
    options.Tuning.InversionBarrierFromStart = variant == 2;
    options.MaxIterations = 1000; // against the wall, the barrier solve slides slowly
    Points x = ball.Rest;
    const EquilibriumReport report = solver.Solve(rest, x, options);
    EXPECT_TRUE(report.Converged) << "variant " << variant << ": " << report.Iterations
                                  << " iterations, residual " << report.Residual;
    const int inverted = CountInvertedTetrahedra(TetrahedronVolumes(x, tets), restVolumes);
    if (variant == 0)
    {
      EXPECT_GT(inverted, 0) << "the plain solve should fold the ball, or this test shows nothing";
      continue;
    }
    EXPECT_EQ(inverted, 0) << "variant " << variant;
    EXPECT_EQ(report.BarrierSolves, 1) << "variant " << variant;
    EXPECT_EQ(report.InversionRedos, variant == 1 ? 1 : 0) << "variant " << variant;
    if (variant == 1)
    {
      EXPECT_NE(report.Path.find("redone with the inversion barrier"), std::string::npos)
        << report.Path;
      redone = x;
      redoIterations = report.Iterations;
      continue;
    }
    EXPECT_NE(report.Path.find("; with the inversion barrier from the start"), std::string::npos)
      << report.Path;
    EXPECT_LT(report.Iterations, redoIterations) << "the solve without the barrier is saved";
    EXPECT_LT((x - redone).rowwise().norm().maxCoeff(), 1e-4 * BoundingBoxDiagonal(ball.Rest))
      << "the same equilibrium as the redo";
  }
}

class QuasiNewton : public ::testing::TestWithParam<EquilibriumMethod>
{
};

TEST_P(QuasiNewton, ReachesTheNewtonEquilibrium)
{
  // L-BFGS with the spring Laplacian or with the kept factor: the same equilibrium as truncated
  // Newton, from the same start, with the energy never increasing.
  const Fixture ball = MakeBall();
  const Eigen::VectorXd rest = ball.Network.Lengths(Perturbed(ball.Rest, 0.05, 31));
  Points newton = Perturbed(ball.Rest, 0.1, 32);
  Points quasi = newton;
  EquilibriumSolver newtonSolver(ball.Network);
  EquilibriumOptions options;
  options.MaxIterations = 1000;
  const EquilibriumReport a = newtonSolver.Solve(rest, newton, options);
  EquilibriumSolver quasiSolver(ball.Network);
  options.Method = GetParam();
  options.RecordEnergies = true;
  const EquilibriumReport b = quasiSolver.Solve(rest, quasi, options);
  ASSERT_TRUE(a.Converged);
  ASSERT_TRUE(b.Converged) << b.Iterations << " iterations, residual " << b.Residual;
  for (size_t i = 1; i < b.Energies.size(); ++i)
  {
    EXPECT_LE(b.Energies[i], b.Energies[i - 1]);
  }
  EXPECT_LT(b.Energy, a.Energy + 1e-9 * b.InitialEnergy); // the same minimum, to the tolerance
  EXPECT_LT(RigidDeviation(quasi, newton, quasi.rows()), 1e-4 * BoundingBoxDiagonal(newton));
  std::cout << "Newton " << a.Iterations << " iterations, L-BFGS " << b.Iterations << "\n";
}

INSTANTIATE_TEST_SUITE_P(Equilibrium, QuasiNewton,
  ::testing::Values(EquilibriumMethod::QuasiNewton, EquilibriumMethod::FactoredQuasiNewton));

TEST(Equilibrium, FactoredQuasiNewtonRefactorsWhenSlowAndReusesTheFactorOtherwise)
{
  // A large change from the start: the kept factor grows stale and is refactored after
  // RefactorQuasiNewtonIterations; the next, small change reuses the factor (no new one).
  const Fixture ball = MakeBall();
  EquilibriumSolver solver(ball.Network);
  const EquilibriumOptions options = FactoredEveryThree();
  const Eigen::VectorXd rest = PerturbedRestLengths(ball, 41);
  Points points = Perturbed(ball.Rest, 0.2, 42);
  const EquilibriumReport large = solver.Solve(rest, points, options);
  ASSERT_TRUE(large.Converged);
  EXPECT_GT(large.Iterations, 3);
  EXPECT_GE(large.Factorizations, 2) << "no refactorization after 3 iterations";
  // The small change starts near its equilibrium (gradient within 5x its tolerance): the
  // kept factor is reused, with or without RefactorAtStart.
  const Eigen::VectorXd nearby = rest * (1.0 + 1e-7);
  const EquilibriumReport small = solver.Solve(nearby, points, options);
  ASSERT_TRUE(small.Converged);
  EXPECT_EQ(small.Factorizations, 0) << "the kept factor was not reused";
  // A larger change: without RefactorAtStart the kept factor goes on; with it, a solve whose
  // rest lengths are farther from the factor's than KeptFactorRestChange factors at its start.
  Points again = points;
  EquilibriumOptions keep = options;
  keep.Tuning.RefactorAtStart = false;
  const EquilibriumReport kept = solver.Solve(rest * (1.0 + 1e-4), again, keep);
  ASSERT_TRUE(kept.Converged);
  EXPECT_EQ(kept.Factorizations, 0) << "RefactorAtStart off still factored";
  // With it too, where the kept factor was made for rest lengths within KeptFactorRestChange
  // (0.1 %) of these (a nudge: here 2e-4, its gradient above 5x its tolerance).
  Points nudged = points;
  const EquilibriumReport nudge = solver.Solve(rest * (1.0 + 2e-4), nudged, options);
  ASSERT_TRUE(nudge.Converged);
  EXPECT_EQ(nudge.Factorizations, 0) << "a factor made for rest lengths 2e-4 away was not kept";
  const EquilibriumReport refactored = solver.Solve(rest * (1.0 + 5e-3), points, options);
  ASSERT_TRUE(refactored.Converged);
  EXPECT_GE(refactored.Factorizations, 1) << "no factorization at the start of a far solve";
}

TEST(Equilibrium, FactoredQuasiNewtonFinishesWithAFactorWhoseGradientFallsFastEnough)
{
  // A sweep's step (from one blend's equilibrium to the next's, refactored at its start): past
  // RefactorQuasiNewtonIterations its gradient, falling at the rate it has fallen with this
  // factor, reaches its tolerance within as many more iterations, so it is finished with this
  // factor (a residual rule alone, within 5 x the tolerance, refactors it); the slow solve of
  // FactoredQuasiNewtonRefactorsWhenSlow... is refactored.
  const Fixture ball = MakeBall();
  EquilibriumSolver solver(ball.Network);
  const EquilibriumOptions options = FactoredEveryThree();
  const Eigen::VectorXd rest = PerturbedRestLengths(ball, 41);
  const Eigen::VectorXd other = PerturbedRestLengths(ball, 44);
  Points points = ball.Rest;
  ASSERT_TRUE(solver.Solve(rest, points, options).Converged);
  const EquilibriumReport step = solver.Solve(0.7 * rest + 0.3 * other, points, options);
  ASSERT_TRUE(step.Converged);
  EXPECT_GT(step.Iterations, 4) << "converged before the rule applies";
  EXPECT_EQ(step.Factorizations, 1);
}

TEST(Equilibrium, PreparedSolverGivesTheSameEquilibrium)
{
  // Prepare makes the kept factor's analysis ahead of the first solve: the solve then only
  // factors, and reaches the same equilibrium as a solver that analyzes in its first solve.
  const Fixture ball = MakeBall();
  EquilibriumOptions options;
  options.Method = EquilibriumMethod::FactoredQuasiNewton;
  const Eigen::VectorXd rest = ball.Network.Lengths(Perturbed(ball.Rest, 0.05, 43));
  EquilibriumSolver lazy(ball.Network);
  Points fromLazy = Perturbed(ball.Rest, 0.1, 44);
  const EquilibriumReport first = lazy.Solve(rest, fromLazy, options);
  EquilibriumSolver prepared(ball.Network);
  prepared.Prepare(options);
  Points fromPrepared = Perturbed(ball.Rest, 0.1, 44);
  const EquilibriumReport second = prepared.Solve(rest, fromPrepared, options);
  ASSERT_TRUE(first.Converged);
  ASSERT_TRUE(second.Converged);
  EXPECT_GE(second.Factorizations, 1);
  EXPECT_EQ(second.Iterations, first.Iterations);
  EXPECT_LT((fromPrepared - fromLazy).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Equilibrium, FactoredQuasiNewtonFactorsNothingAtAnEquilibrium)
{
  // A solve that starts at its equilibrium (a blend at a shape itself) returns at once: no
  // factorization (at 137k points one costs a minute).
  const Fixture ball = MakeBall();
  EquilibriumSolver solver(ball.Network);
  EquilibriumOptions options;
  options.Method = EquilibriumMethod::FactoredQuasiNewton;
  Points points = ball.Rest;
  const EquilibriumReport report = solver.Solve(ball.Network.Lengths(ball.Rest), points, options);
  EXPECT_TRUE(report.Converged);
  EXPECT_EQ(report.Factorizations, 0);
  EXPECT_EQ(report.Iterations, 0);
  // At it to round-off too: rest lengths a few units in the last place off, as the blend's
  // arithmetic leaves them at a shape's weights (the finger's frame at the source: a gradient
  // of 5e-15 of the force scale) ...
  const Eigen::VectorXd roundOff = ball.Network.Lengths(ball.Rest) * (1.0 + 4e-16);
  for (const EquilibriumMethod method :
    { EquilibriumMethod::FactoredQuasiNewton, EquilibriumMethod::TruncatedNewton })
  {
    EquilibriumOptions byMethod = options;
    byMethod.Method = method;
    EquilibriumSolver fresh(ball.Network);
    const EquilibriumReport atRest = fresh.Solve(roundOff, points, byMethod);
    EXPECT_TRUE(atRest.Converged);
    EXPECT_GT(atRest.Residual, 0.0) << "not a round-off gradient: the case above again";
    EXPECT_EQ(atRest.Factorizations, 0);
    EXPECT_EQ(atRest.Iterations, 0);
  }
  // ... but not one a millionth of the way from its equilibrium: that one takes its steps.
  const EquilibriumReport near = solver.Solve(roundOff * (1.0 + 1e-6), points, options);
  EXPECT_TRUE(near.Converged);
  EXPECT_GE(near.Iterations, 1);
}
