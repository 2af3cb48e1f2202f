// SPDX-License-Identifier: BSD-3-Clause
// The fast (hierarchical) winding number against the exact sum of solid angles.
#include "TestShapes.h"
#include "geometry/FastWindingNumber.h"

#include "springblend/network/Tetrahedralize.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

using namespace springblend;

namespace
{

/// Uniform points in the box of `surface` grown by a quarter of its extent, plus every
/// surface point and a point just off each of a few triangles on both sides.
Points Queries(const springblend_test::Surface& surface, int count, unsigned seed)
{
  const Eigen::RowVector3d lower = surface.Points.colwise().minCoeff();
  const Eigen::RowVector3d upper = surface.Points.colwise().maxCoeff();
  const Eigen::RowVector3d margin = 0.25 * (upper - lower);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Index faces = std::min<Eigen::Index>(surface.Triangles.rows(), 200);
  Points queries(count + surface.Points.rows() + 2 * faces, 3);
  for (int q = 0; q < count; ++q)
  {
    for (int c = 0; c < 3; ++c)
    {
      queries(q, c) = lower[c] - margin[c] + unit(random) * (upper[c] - lower[c] + 2 * margin[c]);
    }
  }
  queries.middleRows(count, surface.Points.rows()) = surface.Points;
  for (Eigen::Index f = 0; f < faces; ++f)
  {
    const Eigen::Index t = f * surface.Triangles.rows() / faces;
    const Eigen::RowVector3d a = surface.Points.row(surface.Triangles(t, 0));
    const Eigen::RowVector3d b = surface.Points.row(surface.Triangles(t, 1));
    const Eigen::RowVector3d c = surface.Points.row(surface.Triangles(t, 2));
    const Eigen::RowVector3d normal = (b - a).cross(c - a).normalized();
    const double offset = 1e-3 * (b - a).norm();
    queries.row(count + surface.Points.rows() + 2 * f) = (a + b + c) / 3.0 + offset * normal;
    queries.row(count + surface.Points.rows() + 2 * f + 1) = (a + b + c) / 3.0 - offset * normal;
  }
  return queries;
}

/// The largest difference between the fast and the exact winding number over `queries`, and
/// whether the two agree on inside (> 0.5) and on buried (> 1.0) wherever the exact one is
/// not within `margin` of the threshold.
void ExpectClose(const springblend_test::Surface& surface, const Points& queries, double bound)
{
  const FastWindingNumber fast(surface.Points, surface.Triangles);
  const Eigen::VectorXd approximate = fast.At(queries);
  double largest = 0.0;
  int inside = 0;
  for (Eigen::Index q = 0; q < queries.rows(); ++q)
  {
    const double exact =
      WindingNumber(surface.Points, surface.Triangles, queries.row(q).transpose());
    largest = std::max(largest, std::abs(approximate[q] - exact));
    inside += exact > 0.5 ? 1 : 0;
    for (double threshold : { 0.5, 1.0 })
    {
      if (std::abs(exact - threshold) > 10.0 * bound)
      {
        EXPECT_EQ(approximate[q] > threshold, exact > threshold)
          << "query " << q << ": fast " << approximate[q] << ", exact " << exact;
      }
    }
  }
  std::cout << queries.rows() << " queries (" << inside << " inside): largest error " << largest
            << std::endl;
  EXPECT_LT(largest, bound);
  EXPECT_GT(inside, 0);
  EXPECT_LT(inside, queries.rows());
}

} // namespace

TEST(FastWindingNumber, MatchesTheExactSumOnASphere)
{
  const springblend_test::Surface sphere = springblend_test::MakeSphere(4);
  ExpectClose(sphere, Queries(sphere, 2000, 1), 2e-3);
}

TEST(FastWindingNumber, MatchesTheExactSumOnABentBar)
{
  const springblend_test::Surface bar = springblend_test::MakeBar(24, 60, 4.0, 0.3, 2.0);
  ExpectClose(bar, Queries(bar, 2000, 2), 2e-3);
}

TEST(FastWindingNumber, CountsEveryLayerWhereSurfacesOverlap)
{
  // Two overlapping spheres in one triangle list: 2 in the overlap, 1 in one only.
  const springblend_test::Surface a = springblend_test::MakeSphere(3);
  const Eigen::Index n = a.Points.rows();
  springblend_test::Surface both;
  both.Points.resize(2 * n, 3);
  both.Points << a.Points, (a.Points.rowwise() + Eigen::RowVector3d(1.0, 0.1, 0.05));
  both.Triangles.resize(2 * a.Triangles.rows(), 3);
  both.Triangles << a.Triangles, (a.Triangles.array() + static_cast<int>(n));
  const FastWindingNumber fast(both.Points, both.Triangles);
  EXPECT_NEAR(fast(Eigen::Vector3d(0.5, 0.05, 0.025)), 2.0, 2e-3);
  EXPECT_NEAR(fast(Eigen::Vector3d(-0.5, 0.0, 0.0)), 1.0, 2e-3);
  EXPECT_NEAR(fast(Eigen::Vector3d(5.0, 0.0, 0.0)), 0.0, 2e-3);
  ExpectClose(both, Queries(both, 2000, 3), 2e-3);
}

TEST(FastWindingNumber, ConvergesToTheExactSumAsTheAccuracyGrows)
{
  // The first neglected term of the expansion falls like 1 / accuracy^3.
  const springblend_test::Surface bar = springblend_test::MakeBar(24, 60, 4.0, 0.3, 2.0);
  const Points queries = Queries(bar, 1000, 4);
  double previous = 1.0;
  for (double accuracy : { 1.5, 3.0, 6.0 })
  {
    const FastWindingNumber fast(bar.Points, bar.Triangles, accuracy);
    double largest = 0.0;
    for (Eigen::Index q = 0; q < queries.rows(); ++q)
    {
      largest = std::max(largest,
        std::abs(fast(queries.row(q).transpose()) -
          WindingNumber(bar.Points, bar.Triangles, queries.row(q).transpose())));
    }
    EXPECT_LT(largest, 0.25 * previous) << "accuracy " << accuracy;
    previous = largest;
  }
}

TEST(FastWindingNumber, AnEmptySurfaceWindsNowhere)
{
  const FastWindingNumber fast(Points(0, 3), Triangles(0, 3));
  EXPECT_EQ(fast(Eigen::Vector3d::Zero()), 0.0);
}
