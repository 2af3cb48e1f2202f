// SPDX-License-Identifier: BSD-3-Clause
// The start of a far blend by the interpolated deformation gradients (blend/GradientBlend.h):
// the shapes at their own weights, the half of a bend at half the weights, rotations past half
// a turn interpolated without folding, and a cold blend from it landing where a sweep does.
#include "blend/GradientBlend.h"

#include "TestShapes.h"

#include "springblend/blend/Blend.h"
#include "springblend/blend/SpringBlender.h"
#include "springblend/geometry/Geometry.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace springblend;

namespace
{

/// A square bar of tets along z (each cube of the grid in six tets around its diagonal), length
/// 4 and side 0.5, and its points bent by `bend` radians in the x-z plane: every cross-section
/// turned about y by its share of the bend, the bar's axis on an arc.
struct TetBar
{
  Points Straight;
  Tetrahedra Tets;
};

TetBar MakeTetBar(int along)
{
  const int across = 2;
  const double side = 0.5;
  const double length = 4.0;
  const auto index = [&](int i, int j, int k) { return (k * (across + 1) + j) * (across + 1) + i; };
  TetBar bar;
  bar.Straight.resize((across + 1) * (across + 1) * (along + 1), 3);
  for (int k = 0; k <= along; ++k)
  {
    for (int j = 0; j <= across; ++j)
    {
      for (int i = 0; i <= across; ++i)
      {
        bar.Straight.row(index(i, j, k)) << side * (i / double(across) - 0.5),
          side * (j / double(across) - 0.5), length * k / along;
      }
    }
  }
  // The six tets of a cube share its diagonal from corner 0 to corner 7 (Kuhn's split).
  const int paths[6][2] = { { 1, 3 }, { 1, 5 }, { 2, 3 }, { 2, 6 }, { 4, 5 }, { 4, 6 } };
  bar.Tets.resize(6 * across * across * along, 4);
  Eigen::Index t = 0;
  for (int k = 0; k < along; ++k)
  {
    for (int j = 0; j < across; ++j)
    {
      for (int i = 0; i < across; ++i)
      {
        const auto corner = [&](int c)
        { return index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)); };
        for (const auto& path : paths)
        {
          bar.Tets.row(t++) << corner(0), corner(path[0]), corner(path[1]), corner(7);
        }
      }
    }
  }
  // Orient every tet positively.
  const Eigen::VectorXd volumes = TetrahedronVolumes(bar.Straight, bar.Tets);
  for (Eigen::Index s = 0; s < bar.Tets.rows(); ++s)
  {
    if (volumes[s] < 0.0)
    {
      std::swap(bar.Tets(s, 2), bar.Tets(s, 3));
    }
  }
  return bar;
}

Points Bent(const Points& straight, double bend)
{
  const double length = straight.col(2).maxCoeff();
  const double radius = length / bend;
  Points bent(straight.rows(), 3);
  for (Eigen::Index p = 0; p < straight.rows(); ++p)
  {
    const double phi = bend * straight(p, 2) / length;
    const double r = radius - straight(p, 0);
    bent.row(p) << radius - r * std::cos(phi), straight(p, 1), r * std::sin(phi);
  }
  return bent;
}

Points Linear(const Points& a, const Points& b, double alpha)
{
  return (1.0 - alpha) * a + alpha * b;
}

double MaxDeviation(const Points& a, const Points& b)
{
  return (a - b).rowwise().norm().maxCoeff();
}

} // namespace

TEST(GradientBlend, TheShapesAreReproducedAtTheirOwnWeights)
{
  const TetBar bar = MakeTetBar(16);
  const Points bent = Bent(bar.Straight, 0.9 * M_PI);
  const GradientBlend blend(bar.Tets, { bar.Straight, bent });
  const double diagonal = BoundingBoxDiagonal(bar.Straight);
  EXPECT_LT(MaxDeviation(blend.At({ 1.0, 0.0 }, bar.Straight), bar.Straight), 1e-6 * diagonal);
  EXPECT_LT(MaxDeviation(blend.At({ 0.0, 1.0 }, bent), bent), 1e-6 * diagonal);
}

TEST(GradientBlend, HalfTheWeightsGiveHalfTheBendWhereTheLinearBlendCollapses)
{
  const TetBar bar = MakeTetBar(32);
  const double diagonal = BoundingBoxDiagonal(bar.Straight);
  const Eigen::VectorXd source = TetrahedronVolumes(bar.Straight, bar.Tets);
  // Past half a turn the cross-sections' rotations wrap around: 1.5 pi and its half, 0.75 pi.
  for (double bend : { 0.9 * M_PI, 1.5 * M_PI })
  {
    const Points bent = Bent(bar.Straight, bend);
    const GradientBlend blend(bar.Tets, { bar.Straight, bent });
    const Points linear = Linear(bar.Straight, bent, 0.5);
    const Points half = blend.At({ 0.5, 0.5 }, linear);
    EXPECT_EQ(CountInvertedTetrahedra(TetrahedronVolumes(half, bar.Tets), source), 0) << bend;
    EXPECT_LT(RigidDeviation(half, Bent(bar.Straight, 0.5 * bend), half.rows()), 1e-2 * diagonal)
      << bend;
    const double volume = TetrahedronVolumes(half, bar.Tets).sum() / source.sum();
    const double linearVolume = TetrahedronVolumes(linear, bar.Tets).sum() / source.sum();
    EXPECT_NEAR(volume, 1.0, 0.01) << bend;
    EXPECT_LT(linearVolume, 0.9) << bend << ": the linear blend collapses the bend";
  }
}

TEST(GradientBlend, AColdBlendFromItLandsWhereASweepDoes)
{
  const springblend_test::Surface straight = springblend_test::MakeBar(12, 16, 4.0, 0.5, 0.0);
  const springblend_test::Surface bent = springblend_test::MakeBar(12, 16, 4.0, 0.5, 1.2 * M_PI);
  const std::vector<Points> shapes = { straight.Points, bent.Points };
  SpringBlender cold;
  cold.Build(shapes, straight.Triangles);
  const BlendResult direct = cold.Blend(AlphaWeights(0.5));
  ASSERT_TRUE(direct.Report.Converged);
  SpringBlender swept;
  swept.Build(shapes, straight.Triangles);
  BlendResult step;
  for (double alpha = 0.1; alpha < 0.55; alpha += 0.1)
  {
    step = swept.Blend(AlphaWeights(alpha));
    ASSERT_TRUE(step.Report.Converged) << alpha;
  }
  const double diagonal = BoundingBoxDiagonal(straight.Points);
  EXPECT_LT(MaxDeviation(direct.Coordinates, step.Coordinates), 1e-4 * diagonal);
  const Points& source = cold.ShapeCoordinates()[0];
  EXPECT_EQ(CountInvertedTetrahedra(TetrahedronVolumes(direct.Coordinates, cold.Network().Tets),
              TetrahedronVolumes(source, cold.Network().Tets)),
    0);
  // One solve from the start at the blend's own weights, not substeps from the source.
  EXPECT_EQ(direct.SelfContactSolves, 0);
  EXPECT_EQ(direct.TotalIterations, direct.Report.Iterations);
}
