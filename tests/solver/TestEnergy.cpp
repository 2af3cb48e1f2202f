// SPDX-License-Identifier: BSD-3-Clause
// The spring energy: its gradient and Hessian blocks against finite differences.
#include "TestShapes.h"

#include "springblend/energy/SpringEnergy.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <random>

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
