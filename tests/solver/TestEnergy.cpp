// SPDX-License-Identifier: BSD-3-Clause
// The spring energy: its gradient and Hessian blocks against finite differences; the energy
// terms' sums on threads.
#include "TestShapes.h"

#include "springblend/energy/AreaTerm.h"
#include "springblend/energy/SpringEnergy.h"
#include "springblend/energy/VolumeTerm.h"
#include "springblend/geometry/Geometry.h"

#include "energy/SumOnThreads.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <random>
#include <string>

using namespace springblend;

TEST(SpringEnergy, GradientMatchesFiniteDifferences)
{
  const springblend_test::Surface sphere = springblend_test::MakeSphere(1);
  const SpringNetwork network =
    BuildSurfaceNetwork(static_cast<int>(sphere.Points.rows()), sphere.Triangles, { 1.0, 0.3 });
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(-0.1, 0.1);
  Points x = sphere.Points;
  for (Eigen::Index i = 0; i < x.size(); ++i)
  {
    x.data()[i] += noise(random);
  }
  Eigen::VectorXd rest = network.Lengths(sphere.Points) * 1.1;
  Eigen::VectorXd gradient;
  SpringEnergy(network, rest, x, &gradient);
  const double h = 1e-6;
  for (Eigen::Index d = 0; d < x.size(); ++d)
  {
    Points plus = x, minus = x;
    plus.data()[d] += h;
    minus.data()[d] -= h;
    const double fd =
      (SpringEnergy(network, rest, plus) - SpringEnergy(network, rest, minus)) / (2 * h);
    EXPECT_NEAR(gradient[d], fd, 1e-6 * (1.0 + std::abs(fd))) << "entry " << d;
  }
}

TEST(SpringEnergy, HessianBlockMatchesFiniteDifferencesAndProjectionIsSemiDefinite)
{
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial)
  {
    const Eigen::Vector3d d(coordinate(random), coordinate(random), coordinate(random));
    const double rest = 2.0 * d.norm() * (0.25 + 0.05 * trial); // stretched and compressed
    const double k = 1.5;
    // Force on i as a function of d: k (|d| - r) d / |d|.
    auto force = [&](const Eigen::Vector3d& v) { return (k * (v.norm() - rest) / v.norm()) * v; };
    Eigen::Matrix3d fd;
    const double h = 1e-6;
    for (int c = 0; c < 3; ++c)
    {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[c] = h;
      fd.col(c) = (force(d + e) - force(d - e)) / (2 * h);
    }
    EXPECT_LT((SpringHessianBlock(d, rest, k, false) - fd).norm(), 1e-6 * (1.0 + fd.norm()));
    const Eigen::Matrix3d projected = SpringHessianBlock(d, rest, k, true);
    EXPECT_GE(
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(projected).eigenvalues().minCoeff(), -1e-12);
  }
}

namespace
{
/// `rows` x Columns random indices below `points`, no index twice in a row.
template <int Columns>
Eigen::Matrix<int, Eigen::Dynamic, Columns, Eigen::RowMajor> RandomCells(
  Eigen::Index rows, int points, std::mt19937& random)
{
  std::uniform_int_distribution<int> index(0, points - 1);
  Eigen::Matrix<int, Eigen::Dynamic, Columns, Eigen::RowMajor> cells(rows, Columns);
  for (Eigen::Index r = 0; r < rows; ++r)
  {
    for (int c = 0; c < Columns; ++c)
    {
      do
      {
        cells(r, c) = index(random);
      } while (std::find(&cells(r, 0), &cells(r, 0) + c, cells(r, c)) != &cells(r, 0) + c);
    }
  }
  return cells;
}
}

TEST(SumOnThreads, OnAnyNumberOfThreadsTheEnergiesAndGradientsAreTheOneThreadOnes)
{
  // More springs, tets and triangles than four threads' shares (SumOnThreads.h), between
  // random points: each term's energy and gradient on 2-4 threads are its one-thread ones to
  // rounding, and the same on every call with as many threads, and inside a parallel region.
  const int points = 20000;
  const Eigen::Index items = 4 * ItemsPerThread;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  Points source(points, 3), x(points, 3);
  for (Eigen::Index i = 0; i < source.size(); ++i)
  {
    source.data()[i] = coordinate(random);
    x.data()[i] = source.data()[i] + 0.1 * coordinate(random);
  }
  SpringNetwork network;
  network.NumberOfPoints = network.NumberOfSurfacePoints = points;
  network.Ends = RandomCells<2>(items, points, random);
  network.Stiffness = Eigen::VectorXd::LinSpaced(items, 0.5, 2.0);
  const Eigen::VectorXd rest = 0.9 * network.Lengths(source);
  const Tetrahedra tets = RandomCells<4>(items, points, random);
  const VolumeTerm volume(tets, TetrahedronVolumes(source, tets).cwiseAbs(), source, 3.0);
  const Triangles triangles = RandomCells<3>(items, points, random);
  const AreaTerm area(triangles, 1.2 * TriangleAreas(source, triangles), source, 2.0);
  const auto evaluate = [&](Eigen::VectorXd& g)
  {
    Eigen::Vector3d e;
    e[0] = SpringEnergy(network, rest, x, &g);
    e[1] = volume.Energy(x, &g);
    e[2] = area.Energy(x, &g);
    return e;
  };
  const int machine = omp_get_max_threads();
  omp_set_num_threads(1);
  Eigen::VectorXd serialGradient;
  const Eigen::Vector3d serial = evaluate(serialGradient);
  for (int threads = 2; threads <= 4; ++threads)
  {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    omp_set_num_threads(threads);
    Eigen::VectorXd g, again;
    const Eigen::Vector3d e = evaluate(g);
    EXPECT_LT((e - serial).cwiseAbs().maxCoeff(), 1e-12 * serial.cwiseAbs().maxCoeff());
    EXPECT_LT((g - serialGradient).norm(), 1e-12 * serialGradient.norm());
    EXPECT_EQ(evaluate(again), e);
    EXPECT_EQ(again, g);
    // Without the gradient.
    EXPECT_EQ(SpringEnergy(network, rest, x), e[0]);
    EXPECT_EQ(volume.Energy(x, nullptr), e[1]);
    EXPECT_EQ(area.Energy(x, nullptr), e[2]);
    // Inside a parallel region (one thread runs every share): the same sums.
    Eigen::VectorXd nested;
    Eigen::Vector3d n;
#pragma omp parallel num_threads(2)
    {
#pragma omp single
      n = evaluate(nested);
    }
    EXPECT_EQ(n, e);
    EXPECT_EQ(nested, g);
  }
  omp_set_num_threads(machine);
}
