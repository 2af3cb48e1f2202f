// SPDX-License-Identifier: BSD-3-Clause
// The animator's rig on the finger: a painted weight map applies a target to part of the
// shape only, and an in-between shape is passed through exactly at its position.
#include "TestShapes.h"

#include "springblend/blend/Blend.h"
#include "springblend/blend/SpringBlender.h"
#include "springblend/geometry/Geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

using namespace springblend;

namespace
{

const std::string Folder = SPRINGBLEND_TEST_DATA "/finger/";

Points Rows(const Points& points, const std::vector<int>& ids)
{
  Points rows(ids.size(), 3);
  for (size_t i = 0; i < ids.size(); ++i)
  {
    rows.row(i) = points.row(ids[i]);
  }
  return rows;
}

} // namespace

TEST(Rig, AWeightMapAppliesTheTargetWhereItIsPainted)
{
  const springblend_test::Surface f0 = springblend_test::ReadAsciiPly(Folder + "finger0.ply");
  const springblend_test::Surface f1 = springblend_test::ReadAsciiPly(Folder + "finger1.ply");
  const Eigen::Index n = f0.Points.rows();
  // 1 on the half of the points that move most (the bending tip), 0 on the rest.
  const Eigen::VectorXd moves = (f1.Points - f0.Points).rowwise().norm();
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i)
  {
    order[i] = i;
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return moves[a] > moves[b]; });
  const std::vector<int> mapped(order.begin(), order.begin() + n / 2);
  const std::vector<int> unmapped(order.begin() + n / 2, order.end());
  Eigen::VectorXd map = Eigen::VectorXd::Zero(n);
  for (int i : mapped)
  {
    map[i] = 1.0;
  }
  SpringBlender blender;
  blender.Build({ f0.Points, f1.Points }, f0.Triangles);
  EXPECT_THROW(blender.SetWeightMaps({ Eigen::VectorXd::Ones(n - 1) }), Error);
  EXPECT_THROW(blender.SetWeightMaps({ map, map }), Error);
  blender.SetWeightMaps({ map });
  const BlendResult result = blender.Blend({ 0.0, 1.0 });
  ASSERT_TRUE(result.Report.Converged);
  const double diagonal = BoundingBoxDiagonal(f0.Points);
  const Points blend = result.Coordinates.topRows(n);
  const double target = RigidDeviation(Rows(blend, mapped), Rows(f1.Points, mapped), n / 2);
  const double source = RigidDeviation(Rows(blend, unmapped), Rows(f0.Points, unmapped), n - n / 2);
  std::cout << "painted half off the target by " << target / diagonal
            << ", the other half off the source by " << source / diagonal << " of the diagonal\n";
  EXPECT_LT(target, 2e-3 * diagonal);
  EXPECT_LT(source, 2e-3 * diagonal);
  // Without the map the whole finger bends: the unmapped half is far from the source.
  blender.SetWeightMaps({ Eigen::VectorXd() });
  const Points full = blender.Blend({ 0.0, 1.0 }).Coordinates.topRows(n);
  EXPECT_GT(
    RigidDeviation(Rows(full, unmapped), Rows(f0.Points, unmapped), n - n / 2), 1e-2 * diagonal);
}

TEST(Rig, AnInBetweenIsPassedThroughAtItsPosition)
{
  const springblend_test::Surface f0 = springblend_test::ReadAsciiPly(Folder + "finger0.ply");
  const springblend_test::Surface f1 = springblend_test::ReadAsciiPly(Folder + "finger1.ply");
  const springblend_test::Surface var = springblend_test::ReadAsciiPly(Folder + "finger_var.ply");
  const Eigen::Index n = f0.Points.rows();
  const double diagonal = BoundingBoxDiagonal(f0.Points);
  EquilibriumOptions options;
  options.Tolerance = 1e-8;
  options.GradientTolerance = 1e-8;
  SpringBlender rig;
  rig.Build({ f0.Points, f1.Points }, f0.Triangles);
  EXPECT_THROW(rig.SetInBetweens(1, { { 1.0, var.Points } }), Error);
  EXPECT_THROW(rig.SetInBetweens(2, { { 0.5, var.Points } }), Error);
  EXPECT_THROW(rig.SetInBetweens(1, { { 0.5, var.Points.topRows(n - 1) } }), Error);
  rig.SetInBetweens(1, { { 0.5, var.Points } });
  const BlendResult half = rig.Blend({ 0.5, 0.5 }, options);
  ASSERT_TRUE(half.Report.Converged);
  const double atVar = RigidDeviation(half.Coordinates, var.Points, n);
  EXPECT_LT(atVar, 1e-4 * diagonal);
  // Weight 0.25 is halfway along the first segment: the finger0 -> finger_var blend at 0.5.
  const BlendResult quarter = rig.Blend({ 0.75, 0.25 }, options);
  SpringBlender plain;
  plain.Build({ f0.Points, var.Points }, f0.Triangles);
  const BlendResult reference = plain.Blend({ 0.5, 0.5 }, options);
  ASSERT_TRUE(quarter.Report.Converged);
  ASSERT_TRUE(reference.Report.Converged);
  const double apart =
    (quarter.Coordinates.topRows(n) - reference.Coordinates.topRows(n)).rowwise().norm().maxCoeff();
  std::cout << "weight 0.5 off finger_var by " << atVar / diagonal
            << ", weight 0.25 off the finger0 -> finger_var blend by " << apart / diagonal
            << " of the diagonal\n";
  EXPECT_LT(apart, 1e-4 * diagonal);
  // Weight 1 is still the target; without the in-between, 0.5 is not finger_var.
  EXPECT_LT(
    RigidDeviation(rig.Blend({ 0.0, 1.0 }, options).Coordinates, f1.Points, n), 1e-4 * diagonal);
  rig.SetInBetweens(1, {});
  EXPECT_GT(
    RigidDeviation(rig.Blend({ 0.5, 0.5 }, options).Coordinates, var.Points, n), 1e-2 * diagonal);
}
