// SPDX-License-Identifier: BSD-3-Clause
// The multigrid inverse of the projected Hessian: a hierarchy of several levels, a symmetric
// positive definite cycle that makes conjugate gradients converge in a few iterations, and
// equilibria equal to the Cholesky ones with either method; Automatic picks by size.
#include "TestShapes.h"

// The solver's private units (solver/src) are tested directly.
#include "linalg/ConjugateGradient.h"
#include "linalg/HessianAssembly.h"
#include "linalg/Multigrid.h"
#include "linalg/SparseCholesky.h"

#include "springblend/equilibrium/EquilibriumSolver.h"
#include "springblend/geometry/Geometry.h"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>
#include <limits>

#include <iostream>
#include <omp.h>
#include <string>

using namespace springblend;

namespace
{

using springblend_test::Perturbed;

/// A ball large enough for a hierarchy (about 2k points, 6k unknowns).
springblend_test::Ball MakeBall()
{
  return springblend_test::MakeBall(3, { 1.0, 0.1 });
}

} // namespace

class MultigridCycle : public ::testing::TestWithParam<int>
{
};

TEST_P(MultigridCycle, IsSymmetricPositiveDefiniteAndPreconditionsTheHessian)
{
  // Large enough (more than 5k unknowns) for the Galerkin products on two threads; factored
  // at 1,500 unknowns (two levels) or at 100 (more: the coarser levels are not smoothed).
  const springblend_test::Ball ball = springblend_test::MakeBall(4, { 1.0, 0.1 });
  const Points x = Perturbed(ball.Rest, 0.03, 51);
  const Eigen::VectorXd rest = ball.Network.Lengths(Perturbed(ball.Rest, 0.03, 52));
  const DegreesOfFreedom dofs(ball.Network.NumberOfPoints, {});
  HessianAssembly assembly(ball.Network, dofs);
  assembly.Assemble(rest, x, true, 1e-6 * ball.Network.Stiffness.mean(), {});
  AggregationMultigrid multigrid(GetParam());
  ASSERT_TRUE(multigrid.Setup(assembly.Lower(), x));
  const std::vector<int> sizes = multigrid.LevelSizes();
  ASSERT_GE(sizes.size(), GetParam() < 1000 ? 3u : 2u) << "too few levels";
  EXPECT_LE(sizes.back(), GetParam());
  EXPECT_EQ(sizes.front(), 3 * ball.Network.NumberOfPoints);
  for (size_t l = 1; l < sizes.size(); ++l)
  {
    EXPECT_LT(sizes[l], sizes[l - 1] / 4) << "level " << l << " hardly coarser";
  }

  const Eigen::VectorXd u = Eigen::VectorXd::Random(sizes.front());
  const Eigen::VectorXd v = Eigen::VectorXd::Random(sizes.front());
  const Eigen::VectorXd mu = multigrid.Apply(u), mv = multigrid.Apply(v);
  EXPECT_NEAR(u.dot(mv), v.dot(mu), 1e-9 * u.norm() * mv.norm()); // symmetric
  EXPECT_GT(u.dot(mu), 0.0);                                      // positive
  EXPECT_GT(v.dot(mv), 0.0);

  // Conjugate gradients on the Hessian: the cycle needs a few iterations, a tenth of Jacobi's.
  const LinearOperator multiply = [&](const Eigen::VectorXd& w) { return assembly.Multiply(w); };
  const LinearOperator cycle = [&](const Eigen::VectorXd& r) { return multigrid.Apply(r); };
  const Eigen::VectorXd diagonal = assembly.Lower().diagonal();
  const LinearOperator jacobi = [&](const Eigen::VectorXd& r) -> Eigen::VectorXd
  { return r.cwiseQuotient(diagonal); };
  Eigen::VectorXd a, b;
  const KrylovResult withCycle = PreconditionedConjugateGradient(multiply, cycle, u, 2000, 1e-8, a);
  const KrylovResult withJacobi =
    PreconditionedConjugateGradient(multiply, jacobi, u, 2000, 1e-8, b);
  ASSERT_EQ(withCycle.Status, KrylovStatus::Converged);
  EXPECT_LT((assembly.Multiply(a) + u).norm(), 1e-7 * u.norm());
  EXPECT_LT(withCycle.Iterations, 60);
  EXPECT_LT(10 * withCycle.Iterations, withJacobi.Iterations);
  std::cout << "levels";
  for (int size : sizes)
  {
    std::cout << " " << size;
  }
  std::cout << "; CG iterations to 1e-8: multigrid " << withCycle.Iterations << ", Jacobi "
            << withJacobi.Iterations << "\n";
}

INSTANTIATE_TEST_SUITE_P(Multigrid, MultigridCycle, ::testing::Values(1500, 100));

TEST(Multigrid, ANegativeDefiniteMatrixFailsAndKeepsNothing)
{
  const springblend_test::Ball ball = MakeBall();
  const DegreesOfFreedom dofs(ball.Network.NumberOfPoints, {});
  HessianAssembly assembly(ball.Network, dofs);
  assembly.Assemble(ball.Network.Lengths(ball.Rest), ball.Rest, true, 0.0, {});
  SparseCholesky::Matrix negative = -assembly.Lower();
  AggregationMultigrid multigrid;
  EXPECT_FALSE(multigrid.Setup(negative, ball.Rest));
  EXPECT_FALSE(multigrid.HasHierarchy());
}

class MultigridEquilibrium : public ::testing::TestWithParam<EquilibriumMethod>
{
};

TEST_P(MultigridEquilibrium, ReachesTheCholeskyEquilibrium)
{
  // Large changes of the rest lengths (the hierarchy is rebuilt and refreshed on the way):
  // the same minimum as with the Cholesky factor, the energy never increasing.
  const springblend_test::Ball ball = MakeBall();
  const Eigen::VectorXd rest = ball.Network.Lengths(Perturbed(ball.Rest, 0.04, 53));
  Points cholesky = Perturbed(ball.Rest, 0.08, 54);
  Points multigrid = cholesky;
  EquilibriumOptions options;
  options.Method = GetParam();
  options.MaxIterations = 500;
  options.RecordEnergies = true;
  options.Linear = LinearSolver::Cholesky;
  EquilibriumSolver choleskySolver(ball.Network);
  const EquilibriumReport a = choleskySolver.Solve(rest, cholesky, options);
  options.Linear = LinearSolver::Multigrid;
  EquilibriumSolver multigridSolver(ball.Network);
  const EquilibriumReport b = multigridSolver.Solve(rest, multigrid, options);
  ASSERT_TRUE(a.Converged);
  ASSERT_TRUE(b.Converged) << b.Iterations << " iterations, residual " << b.Residual;
  EXPECT_EQ(a.Linear, LinearSolver::Cholesky);
  EXPECT_EQ(b.Linear, LinearSolver::Multigrid);
  for (size_t i = 1; i < b.Energies.size(); ++i)
  {
    EXPECT_LE(b.Energies[i], b.Energies[i - 1]) << "iteration " << i;
  }
  EXPECT_LT(std::abs(b.Energy - a.Energy), 1e-9 * b.InitialEnergy);
  EXPECT_LT(
    RigidDeviation(multigrid, cholesky, multigrid.rows()), 1e-4 * BoundingBoxDiagonal(cholesky));
  std::cout << "iterations: Cholesky " << a.Iterations << " (" << a.Factorizations
            << " factorizations), multigrid " << b.Iterations << " (" << b.Factorizations
            << " setups)\n";
}

INSTANTIATE_TEST_SUITE_P(Equilibrium, MultigridEquilibrium,
  ::testing::Values(EquilibriumMethod::TruncatedNewton, EquilibriumMethod::FactoredQuasiNewton));

TEST(Multigrid, AutomaticPicksMultigridFromMultigridUnknownsOn)
{
  const springblend_test::Ball ball = MakeBall();
  const Eigen::VectorXd rest = ball.Network.Lengths(Perturbed(ball.Rest, 0.02, 55));
  EquilibriumOptions options;
  options.Method = EquilibriumMethod::FactoredQuasiNewton;
  ASSERT_EQ(options.Linear, LinearSolver::Automatic);
  const int unknowns = 3 * ball.Network.NumberOfPoints;
  options.Tuning.MultigridFactorEntries = 0.0; // the unknowns alone decide
  for (const int threshold : { unknowns + 1, unknowns })
  {
    options.Tuning.MultigridUnknowns = threshold;
    Points x = ball.Rest;
    EquilibriumSolver solver(ball.Network);
    const EquilibriumReport report = solver.Solve(rest, x, options);
    EXPECT_TRUE(report.Converged);
    EXPECT_EQ(
      report.Linear, threshold > unknowns ? LinearSolver::Cholesky : LinearSolver::Multigrid);
  }
  // From MultigridUnknowns on, a factor with fewer entries than MultigridFactorEntries stays
  // Cholesky's, and a larger one goes to multigrid; the path says which and why.
  options.Tuning.MultigridUnknowns = unknowns;
  for (const double fill : { 1e18, 1.0 })
  {
    options.Tuning.MultigridFactorEntries = fill;
    Points x = ball.Rest;
    EquilibriumSolver solver(ball.Network);
    const EquilibriumReport report = solver.Solve(rest, x, options);
    EXPECT_TRUE(report.Converged);
    EXPECT_EQ(report.Linear, fill > 1.0 ? LinearSolver::Cholesky : LinearSolver::Multigrid);
    EXPECT_NE(report.Path.find("the factor's fill"), std::string::npos) << report.Path;
  }
}

TEST(SparseCholesky, FactorsInBothPrecisionsLikeADenseFactorAndFailsOnIndefinite)
{
  // The projected Hessian of a ball's network (plus a small shift): solves with the factor,
  // ordered by unknowns and by points, in double and in single precision (the own supernodal
  // factorization where CHOLMOD is there), against Eigen's dense LL^T.
  const springblend_test::Ball ball = springblend_test::MakeBall(2, {});
  const std::vector<bool> fixed(ball.Network.NumberOfPoints, false);
  const DegreesOfFreedom dofs(ball.Network.NumberOfPoints, fixed);
  HessianAssembly assembly(ball.Network, dofs);
  const Eigen::VectorXd rest = ball.Network.Lengths(ball.Rest);
  assembly.Assemble(rest, 1.1 * ball.Rest, true, 1e-3, {});
  const Eigen::MatrixXd dense = Eigen::MatrixXd(assembly.Lower()).selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(dense.rows(), -1.0, 2.0);
  const Eigen::VectorXd exact = dense.llt().solve(b);
  const Eigen::MatrixXd columns = Eigen::MatrixXd::Random(dense.rows(), 3);
  const Eigen::MatrixXd exactColumns = dense.llt().solve(columns);
  for (const auto precision :
    { SparseCholesky::Precision::Double, SparseCholesky::Precision::Single })
  {
    const bool single = precision == SparseCholesky::Precision::Single &&
      std::string(SparseCholesky::BackendName()) == "CHOLMOD supernodal";
    // Single precision: the rounding of the factor times the condition number (about 1e3
    // here); one step of refinement shows the factor is this matrix's.
    const double bound = single ? 1e-3 : 1e-10;
    for (const int blockSize : { 1, 3 })
    {
      SCOPED_TRACE(
        std::string(single ? "single" : "double") + ", blocks of " + std::to_string(blockSize));
      SparseCholesky factor(precision);
      factor.AnalyzePattern(assembly.Lower(), blockSize);
      ASSERT_TRUE(factor.Factorize(assembly.Lower()));
      EXPECT_EQ(factor.IsSinglePrecision(), single);
      const Eigen::VectorXd x = factor.Solve(b);
      EXPECT_LT((x - exact).norm(), bound * exact.norm());
      const Eigen::VectorXd refined = x + factor.Solve(Eigen::VectorXd(b - dense * x));
      EXPECT_LT((refined - exact).norm(), 1e-7 * exact.norm());
      EXPECT_LT((factor.Solve(columns) - exactColumns).norm(), bound * exactColumns.norm());
      // Negated: not positive definite, no factor kept; factored again, the solves follow the
      // new factor.
      const SparseCholesky::Matrix negated = -assembly.Lower();
      EXPECT_FALSE(factor.Factorize(negated));
      EXPECT_FALSE(factor.HasFactor());
      const SparseCholesky::Matrix doubled = 2.0 * assembly.Lower();
      ASSERT_TRUE(factor.Factorize(doubled));
      EXPECT_LT((factor.Solve(b) - 0.5 * exact).norm(), bound * exact.norm());
    }
  }
}

namespace
{
/// An m^3 grid's vector Laplacian (3 unknowns per point, as a Hessian has, coupled), its
/// diagonal 6 + `shift` times the coupling, ordered by points: the lower triangle.
SparseCholesky::Matrix GridVectorLaplacian(int m, double shift)
{
  const int points = m * m * m, n = 3 * points;
  std::vector<Eigen::Triplet<double>> entries;
  auto id = [m](int i, int j, int k) { return (i * m + j) * m + k; };
  const Eigen::Matrix3d coupling =
    (Eigen::Matrix3d() << 1.0, 0.2, 0.1, 0.2, 1.0, 0.3, 0.1, 0.3, 1.0).finished();
  auto add = [&](int p, int q, const Eigen::Matrix3d& block)
  {
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (3 * p + r >= 3 * q + c)
        {
          entries.emplace_back(3 * p + r, 3 * q + c, block(r, c));
        }
      }
    }
  };
  for (int i = 0; i < m; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int k = 0; k < m; ++k)
      {
        const int p = id(i, j, k);
        add(p, p, (6.0 + shift) * coupling);
        for (const int q : { i + 1 < m ? id(i + 1, j, k) : -1, j + 1 < m ? id(i, j + 1, k) : -1,
               k + 1 < m ? id(i, j, k + 1) : -1 })
        {
          if (q >= 0)
          {
            add(q, p, -coupling);
          }
        }
      }
    }
  }
  SparseCholesky::Matrix lower(n, n);
  lower.setFromTriplets(entries.begin(), entries.end());
  lower.makeCompressed();
  return lower;
}

/// The single-precision factor of `lower` on 1 to 4 OpenMP threads (more than this machine
/// may have: the answer must not depend on it) against the double-precision factor, refined
/// once against the matrix; `split`: whether its tree is split among the threads.
void ExpectTheOneThreadAnswerOnAnyNumberOfThreads(const SparseCholesky::Matrix& lower, bool split)
{
  const Eigen::Index n = lower.rows();
  const SparseCholesky::Matrix full = SparseCholesky::Matrix(lower.selfadjointView<Eigen::Lower>());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0).array().sin();
  SparseCholesky reference(SparseCholesky::Precision::Double);
  reference.AnalyzePattern(lower, 3);
  ASSERT_TRUE(reference.Factorize(lower));
  const Eigen::VectorXd exact = reference.Solve(b);
  const int machine = omp_get_max_threads();
  Eigen::VectorXd serial;
  for (int threads = 1; threads <= 4; ++threads)
  {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    omp_set_num_threads(threads);
    SparseCholesky single(SparseCholesky::Precision::Single);
    single.AnalyzePattern(lower, 3);
    ASSERT_TRUE(single.Factorize(lower));
    if (std::string(SparseCholesky::BackendName()) == "CHOLMOD supernodal")
    {
      if (split)
      {
        EXPECT_GE(single.Threads(), std::min(threads, 2)); // a split where there are threads
        EXPECT_LE(single.Threads(), threads);
      }
      else
      {
        EXPECT_EQ(single.Threads(), 1);
      }
    }
    std::cout << threads << " OpenMP threads: the factor's tree on " << single.Threads() << "\n";
    const Eigen::VectorXd x = single.Solve(b);
    EXPECT_LT((x - exact).norm(), 1e-4 * exact.norm());
    const Eigen::VectorXd refined = x + single.Solve(Eigen::VectorXd(b - full * x));
    EXPECT_LT((refined - exact).norm(), 1e-8 * exact.norm());
    EXPECT_EQ(single.Solve(b), x); // the same answer every time (a fixed split)
    if (threads == 1)
    {
      serial = x;
    }
    EXPECT_LT((x - serial).norm(), 1e-6 * serial.norm()); // rounding only
  }
  omp_set_num_threads(machine);
}
}

TEST(SparseCholesky, ALargeFactorSolvedOnAnyNumberOfThreadsGivesTheOneThreadAnswer)
{
  // 20^3 points: the factor holds millions of entries, so the single-precision factor splits
  // its tree among OpenMP's threads, one part each, and factors the top's supernodes in tiles.
  ExpectTheOneThreadAnswerOnAnyNumberOfThreads(GridVectorLaplacian(20, 0.01), true);
}

TEST(SparseCholesky, ASupernodeFactoredInTilesOnAnyNumberOfThreadsGivesTheOneThreadAnswer)
{
  // 12^3 points: too few entries for a split, but the top separator's supernode (about 144
  // points, 432 columns: 4 panels of tiles) is factored in tiles on the threads.
  const SparseCholesky::Matrix lower = GridVectorLaplacian(12, 0.01);
  SparseCholesky single(SparseCholesky::Precision::Single);
  single.AnalyzePattern(lower, 3);
  if (std::string(SparseCholesky::BackendName()) == "CHOLMOD supernodal")
  {
    EXPECT_LT(single.FactorEntries(), 1 << 20); // not split
  }
  ExpectTheOneThreadAnswerOnAnyNumberOfThreads(lower, false);
}

TEST(SparseCholesky, AnIndefiniteMatrixFactoredInTilesHasNoFactorOnAnyNumberOfThreads)
{
  // The 12^3 grid's vector Laplacian shifted by -0.2 (its scalar Laplacian's smallest
  // eigenvalue is 6 - 6 cos(pi / 13) = 0.175): indefinite by 0.4 % of the diagonal, along a
  // smooth mode that only the last pivots show (the top separator's, factored in tiles).
  const SparseCholesky::Matrix lower = GridVectorLaplacian(12, -0.2);
  const int machine = omp_get_max_threads();
  for (int threads = 1; threads <= 4; ++threads)
  {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    omp_set_num_threads(threads);
    SparseCholesky single(SparseCholesky::Precision::Single);
    single.AnalyzePattern(lower, 3);
    EXPECT_FALSE(single.Factorize(lower));
    EXPECT_FALSE(single.HasFactor());
  }
  omp_set_num_threads(machine);
}

TEST(SparseCholesky, AMatrixSingularInSinglePrecisionGetsAShiftedSingleFactor)
{
  // [1, 1 - 1e-9; 1 - 1e-9, 1]: positive definite (eigenvalues 1e-9 and 2), singular once
  // rounded to single precision. The single-precision factorization fails unshifted; the
  // factor kept is the single one of A + d diag(A), d between float's epsilon and 100 times
  // that: its solve along the small eigenvalue's vector is about b / (1e-9 + d), not b / 1e-9.
  SparseCholesky::Matrix lower(2, 2);
  lower.insert(0, 0) = 1.0;
  lower.insert(1, 0) = 1.0 - 1e-9;
  lower.insert(1, 1) = 1.0;
  lower.makeCompressed();
  SparseCholesky factor(SparseCholesky::Precision::Single);
  factor.AnalyzePattern(lower);
  ASSERT_TRUE(factor.Factorize(lower));
  const Eigen::Vector2d b(1.0, -1.0);
  const Eigen::VectorXd x = factor.Solve(Eigen::VectorXd(b));
  if (std::string(SparseCholesky::BackendName()) != "CHOLMOD supernodal")
  {
    EXPECT_LT((x - b / 1e-9).norm(), 1e-5 * (b / 1e-9).norm()); // Eigen's double factor
    return;
  }
  EXPECT_TRUE(factor.IsSinglePrecision());
  const double eps = std::numeric_limits<float>::epsilon();
  const double shift = b.norm() / x.norm() - 1e-9; // x = b / (1e-9 + d)
  EXPECT_GT(shift, 0.1 * eps); // d itself, to single precision's round-off at that scale
  EXPECT_LT(shift, 200.0 * eps);
  EXPECT_LT((x.normalized() - b.normalized()).norm(), 1e-3);
  // The next factorization starts unshifted again and lands on the same factor.
  ASSERT_TRUE(factor.Factorize(lower));
  EXPECT_NEAR((factor.Solve(Eigen::VectorXd(b)) - x).norm(), 0.0, 1e-6 * x.norm());
}

TEST(SparseCholesky, AnIndefiniteMatrixHasNoFactorInEitherPrecision)
{
  // [1, 2; 2, 1]: eigenvalues 3 and -1. No shift up to 100 float epsilons makes it positive,
  // and the double factorization refuses it too.
  SparseCholesky::Matrix lower(2, 2);
  lower.insert(0, 0) = 1.0;
  lower.insert(1, 0) = 2.0;
  lower.insert(1, 1) = 1.0;
  lower.makeCompressed();
  SparseCholesky factor(SparseCholesky::Precision::Single);
  factor.AnalyzePattern(lower);
  EXPECT_FALSE(factor.Factorize(lower));
  EXPECT_FALSE(factor.HasFactor());
}

TEST(SparseCholesky, AMatrixWithNoEntriesHasNoFactorInEitherPrecision)
{
  // CHOLMOD's analysis of a matrix with no entries (interior points no spring reaches) gives
  // no symbolic factor: the factorization fails instead of reading it.
  for (const SparseCholesky::Precision precision :
    { SparseCholesky::Precision::Double, SparseCholesky::Precision::Single })
  {
    SparseCholesky::Matrix empty(3, 3);
    empty.makeCompressed();
    SparseCholesky factor(precision);
    factor.AnalyzePattern(empty);
    EXPECT_FALSE(factor.Factorize(empty));
    EXPECT_FALSE(factor.HasFactor());
    EXPECT_EQ(factor.FactorEntries(), 0.0);
  }
}
