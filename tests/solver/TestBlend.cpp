// SPDX-License-Identifier: BSD-3-Clause
// Rest lengths blended by weights.
#include "springblend/Types.h"
#include "springblend/blend/Blend.h"

#include <gtest/gtest.h>

using namespace springblend;

TEST(BlendRestLengths, AffineCombinationOfTheShapes)
{
  const std::vector<Eigen::VectorXd> shapes = { Eigen::Vector3d(1, 2, 3),
    Eigen::Vector3d(3, 2, 1) };
  const BlendedRestLengths blend = BlendRestLengths(shapes, AlphaWeights(0.25));
  EXPECT_TRUE(blend.RestLengths.isApprox(Eigen::Vector3d(1.5, 2.0, 2.5)));
  EXPECT_EQ(blend.Clamped, 0);
}

TEST(BlendRestLengths, ExtrapolationKeepsRestLengthsPositive)
{
  const std::vector<Eigen::VectorXd> shapes = { Eigen::Vector2d(1, 1), Eigen::Vector2d(0.1, 2) };
  const BlendedRestLengths blend = BlendRestLengths(shapes, AlphaWeights(2.0));
  EXPECT_EQ(blend.Clamped, 1);
  EXPECT_GT(blend.RestLengths.minCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(blend.RestLengths[1], 3.0);
}

TEST(BlendRestLengths, WrongNumberOfWeightsIsAnError)
{
  const std::vector<Eigen::VectorXd> shapes = { Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2) };
  try
  {
    BlendRestLengths(shapes, { 0.2, 0.3, 0.5 });
    FAIL() << "no error";
  }
  catch (const Error& error)
  {
    EXPECT_NE(
      std::string(error.what()).find("one weight per shape (2 shapes), got 3"), std::string::npos)
      << error.what();
  }
}
