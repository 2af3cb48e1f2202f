// SPDX-License-Identifier: BSD-3-Clause
// Rest lengths that carry the blended volumes and areas (blend/ConsistentRestLengths.h): a tet
// that grows takes its blended volume, a surface edge its triangles' factor, an edge two tets
// share the geometric mean of theirs, and a closed shape that doubles in size keeps its blended
// volume by its springs alone.
#include "blend/ConsistentRestLengths.h"

#include "TestShapes.h"

#include "springblend/blend/Blend.h"
#include "springblend/blend/SpringBlender.h"
#include "springblend/energy/SpringNetwork.h"
#include "springblend/geometry/Geometry.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace springblend;

namespace
{

/// The structure spring between points a and b (-1 where there is none).
int SpringBetween(const SpringNetwork& network, int a, int b)
{
  for (Eigen::Index s = 0; s < network.NumberOfSprings(); ++s)
  {
    if (network.Types[s] == SpringType::Structure &&
      ((network.Ends(s, 0) == a && network.Ends(s, 1) == b) ||
        (network.Ends(s, 0) == b && network.Ends(s, 1) == a)))
    {
      return static_cast<int>(s);
    }
  }
  return -1;
}

/// One tet (its four faces the surface) in a shape and in the shape scaled by 2.
struct OneTet
{
  SpringNetwork Network;
  std::vector<Points> Shapes;
  /// The interpolated rest lengths halfway.
  Eigen::VectorXd HalfwayRestLengths() const
  {
    return BlendRestLengths(
      { Network.Lengths(Shapes[0]), Network.Lengths(Shapes[1]) }, AlphaWeights(0.5))
      .RestLengths;
  }
};

OneTet MakeOneTet()
{
  OneTet one;
  Points small(4, 3);
  small << 0, 0, 0, 1, 0, 0, 0.2, 0.9, 0, 0.3, 0.3, 0.8;
  Tetrahedra tets(1, 4);
  tets << 0, 1, 2, 3;
  Triangles faces(4, 3);
  faces << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  one.Network = BuildVolumetricNetwork(4, 4, tets, faces, StiffnessOptions());
  one.Shapes = { small, 2.0 * small };
  return one;
}

} // namespace

TEST(ConsistentRestLengths, AGrowingTetTakesItsBlendedVolume)
{
  const OneTet one = MakeOneTet();
  Eigen::VectorXd rest = one.HalfwayRestLengths();
  const Eigen::VectorXd volumes = 0.5 *
    (TetrahedronVolumes(one.Shapes[0], one.Network.Tets) +
      TetrahedronVolumes(one.Shapes[1], one.Network.Tets));
  // The interpolated lengths are the shape at 1.5, with 1.5^3 = 3.375 of its volume, not the
  // blended 4.5: each length is scaled by (4.5 / 3.375)^(1/3), the shape at 4.5^(1/3).
  ConsistentRestLengths(one.Network).Apply(volumes, Eigen::VectorXd(), rest);
  const Eigen::VectorXd expected = std::cbrt(4.5) * one.Network.Lengths(one.Shapes[0]);
  EXPECT_LT((rest - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ConsistentRestLengths, ASurfaceEdgeTakesItsTrianglesFactor)
{
  const OneTet one = MakeOneTet();
  Eigen::VectorXd rest = one.HalfwayRestLengths();
  const Eigen::VectorXd volumes = 4.5 * TetrahedronVolumes(one.Shapes[0], one.Network.Tets);
  const Eigen::VectorXd areas = 2.5 * TriangleAreas(one.Shapes[0], one.Network.SurfaceTriangles);
  // Every edge is on the surface: the triangles' blended areas (2.5 of the small shape's)
  // decide, sqrt(2.5) of the small shape's lengths; the tet's volume does not.
  ConsistentRestLengths(one.Network).Apply(volumes, areas, rest);
  const Eigen::VectorXd expected = std::sqrt(2.5) * one.Network.Lengths(one.Shapes[0]);
  EXPECT_LT((rest - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ConsistentRestLengths, AnEdgeTwoTetsShareTakesTheGeometricMeanOfTheirFactors)
{
  // Two tets on the triangle 0 1 2, apexes 3 above and 4 below; in the second shape the apex
  // above is twice as high: that tet grows, the other does not.
  Points first(5, 3);
  first << 0, 0, 0, 1, 0, 0, 0.3, 0.9, 0, 0.4, 0.3, 0.7, 0.4, 0.3, -0.7;
  Points second = first;
  second(3, 2) = 1.4;
  Tetrahedra tets(2, 4);
  tets << 0, 1, 2, 3, 0, 2, 1, 4;
  Triangles faces(6, 3);
  faces << 0, 1, 3, 1, 2, 3, 2, 0, 3, 0, 4, 1, 1, 4, 2, 2, 4, 0;
  const SpringNetwork network = BuildVolumetricNetwork(5, 5, tets, faces, StiffnessOptions());
  const std::vector<double> weights = AlphaWeights(0.5);
  const Eigen::VectorXd blended =
    BlendRestLengths({ network.Lengths(first), network.Lengths(second) }, weights).RestLengths;
  Eigen::VectorXd rest = blended;
  const Eigen::VectorXd volumes =
    WeightedSum({ TetrahedronVolumes(first, tets), TetrahedronVolumes(second, tets) }, weights);
  ConsistentRestLengths(network).Apply(volumes, Eigen::VectorXd(), rest);
  const auto factor = [&](int a, int b)
  {
    const int s = SpringBetween(network, a, b);
    EXPECT_GE(s, 0) << a << "-" << b;
    return rest[s] / blended[s];
  };
  const double above = factor(0, 3), below = factor(0, 4);
  EXPECT_GT(std::abs(std::log(above / below)), 1e-3) << "the tets' factors differ";
  EXPECT_NEAR(factor(1, 3), above, 1e-12);
  EXPECT_NEAR(factor(1, 4), below, 1e-12);
  for (const auto& shared : { std::make_pair(0, 1), std::make_pair(1, 2), std::make_pair(0, 2) })
  {
    EXPECT_NEAR(factor(shared.first, shared.second), std::sqrt(above * below), 1e-12);
  }
}

TEST(SpringBlender, AClosedShapeThatDoublesKeepsItsBlendedVolumeByItsSprings)
{
  // A ball and the ball twice as large: halfway, interpolated rest lengths give 1.5^3 = 3.375
  // of its volume for a blend of 4.5 (25 % short). With the rest lengths carrying the blended
  // volumes, the springs alone (the volume term next to nothing, no area term) hold it.
  const springblend_test::Surface ball = springblend_test::MakeSphere(2);
  const Points large = 2.0 * ball.Points;
  const std::vector<double> weights = AlphaWeights(0.5);
  const double expected =
    0.5 * (SignedVolume(ball.Points, ball.Triangles) + SignedVolume(large, ball.Triangles));
  const auto volumeError = [&](double volumeStiffness)
  {
    SpringBlender blender;
    blender.SetVolumeStiffness(volumeStiffness);
    blender.SetAreaStiffness(0.0);
    const BuildReport build = blender.Build({ ball.Points, large }, ball.Triangles);
    EXPECT_TRUE(build.Volumetric);
    const BlendResult result = blender.Blend(weights);
    EXPECT_TRUE(result.Report.Converged);
    const Points surface = result.Coordinates.topRows(ball.Points.rows());
    return SignedVolume(surface, ball.Triangles) / expected - 1.0;
  };
  const double pure = volumeError(0.0);
  const double carried = volumeError(1e-6);
  std::cout << "volume error: pure springs " << pure << ", rest lengths carrying the volumes "
            << carried << "\n";
  EXPECT_LT(pure, -0.2);
  EXPECT_LT(std::abs(carried), 0.01);
}
