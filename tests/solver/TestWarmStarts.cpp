// SPDX-License-Identifier: BSD-3-Clause
// The warm starts' bracket: the two solved blends (or shapes) nearest to each other with the
// weights between them, whose offsets the start of a blend between them interpolates.
#include "blend/WarmStarts.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace springblend;

namespace
{
std::vector<double> Alpha(double alpha)
{
  return { 1.0 - alpha, alpha };
}

WarmStarts SolvedAt(const std::vector<double>& alphas)
{
  WarmStarts starts;
  starts.Seed({ Points::Zero(1, 3), Points::Ones(1, 3) });
  for (double alpha : alphas)
  {
    starts.Add(Alpha(alpha), Points::Constant(1, 3, alpha));
  }
  return starts;
}
} // namespace

TEST(WarmStarts, ASegmentsParameterIsFoundOnlyStrictlyInside)
{
  EXPECT_NEAR(SegmentParameter(Alpha(0.2), Alpha(0.6), Alpha(0.3)), 0.25, 1e-12);
  EXPECT_EQ(SegmentParameter(Alpha(0.2), Alpha(0.6), Alpha(0.2)), -1.0) << "an end";
  EXPECT_EQ(SegmentParameter(Alpha(0.2), Alpha(0.6), Alpha(0.7)), -1.0) << "beyond";
  EXPECT_EQ(SegmentParameter(Alpha(0.2), Alpha(0.2), Alpha(0.2)), -1.0) << "no segment";
  // Three shapes: (0.5, 0.5, 0) lies between the first two shapes, (0.4, 0.4, 0.2) off it.
  EXPECT_NEAR(SegmentParameter({ 1, 0, 0 }, { 0, 1, 0 }, { 0.5, 0.5, 0 }), 0.5, 1e-12);
  EXPECT_EQ(SegmentParameter({ 1, 0, 0 }, { 0, 1, 0 }, { 0.4, 0.4, 0.2 }), -1.0);
}

TEST(WarmStarts, TheBracketIsTheTightestAroundTheWeightsWithinTheSpan)
{
  const WarmStarts starts = SolvedAt({ 0.25, 0.5, 2.0 / 3.0 });
  const SolvedBlend* a = nullptr;
  const SolvedBlend* b = nullptr;
  double s = 0.0;
  ASSERT_TRUE(starts.Bracket(Alpha(0.4), 0.5, a, b, s));
  EXPECT_DOUBLE_EQ(a->Weights[1], 0.25);
  EXPECT_DOUBLE_EQ(b->Weights[1], 0.5);
  EXPECT_NEAR(s, 0.6, 1e-12);
  // Between the last solved blend and the second shape (the jaw at 5/6).
  ASSERT_TRUE(starts.Bracket(Alpha(5.0 / 6.0), 0.5, a, b, s));
  EXPECT_DOUBLE_EQ(a->Weights[1], 1.0) << "the shape";
  EXPECT_DOUBLE_EQ(b->Weights[1], 2.0 / 3.0);
  EXPECT_NEAR(s, 0.5, 1e-12);
  EXPECT_FALSE(starts.Bracket(Alpha(5.0 / 6.0), 0.3, a, b, s)) << "wider than the span";
  EXPECT_FALSE(starts.Bracket(Alpha(1.2), 2.0, a, b, s)) << "beyond every solved blend";
}

TEST(WarmStarts, TheNextOnTheLineIsTheNearestOutsideTheBracket)
{
  const WarmStarts starts = SolvedAt({ 1.0 / 6.0, 1.0 / 3.0, 0.5 });
  const SolvedBlend* a = nullptr;
  const SolvedBlend* b = nullptr;
  double s = 0.0, t = 0.0;
  // The jaw at 2/3: between 1/2 and the open jaw, 1/3 beside.
  ASSERT_TRUE(starts.Bracket(Alpha(2.0 / 3.0), 0.5, a, b, s));
  const SolvedBlend* c = starts.NextOnLine(*a, *b, 0.5, t);
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->Weights[1], 1.0 / 3.0, 1e-12);
  // Along the line from a to b (a at 0, b at 1): a parameter outside [0, 1] that gives c.
  EXPECT_TRUE(t < 0.0 || t > 1.0);
  EXPECT_NEAR(a->Weights[1] + t * (b->Weights[1] - a->Weights[1]), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(starts.NextOnLine(*a, *b, 0.1, t), nullptr) << "1/6 beyond the nearer end";
}

TEST(WarmStarts, QuadraticWeightsReproduceAQuadratic)
{
  // f(t) = 2 t^2 - 3 t + 1 through t = -2, 0.5 and 3, evaluated at 1.25 (and at a node).
  const auto f = [](double t) { return 2.0 * t * t - 3.0 * t + 1.0; };
  const std::array<double, 3> l = QuadraticWeights(1.25, -2.0, 0.5, 3.0);
  EXPECT_NEAR(l[0] * f(-2.0) + l[1] * f(0.5) + l[2] * f(3.0), f(1.25), 1e-12);
  EXPECT_NEAR(l[0] + l[1] + l[2], 1.0, 1e-12);
  const std::array<double, 3> atNode = QuadraticWeights(0.5, -2.0, 0.5, 3.0);
  EXPECT_NEAR(atNode[1], 1.0, 1e-12);
  EXPECT_NEAR(atNode[0], 0.0, 1e-12);
}

TEST(WarmStarts, APredictionIsComparedOnlyWhereThereIsOne)
{
  // A tetrahedron about the origin, scaled by alpha: a change no rigid alignment takes out,
  // which the linear extrapolation through 0.25 and 0.5 gives exactly at 0.75.
  Points tet(4, 3);
  tet << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  WarmStarts starts;
  starts.Seed({ 0.0 * tet, tet });
  for (double alpha : { 0.25, 0.5 })
  {
    starts.Add(Alpha(alpha), alpha * tet);
  }
  int evaluations = 0;
  const auto distanceFrom = [&evaluations, &tet](double alpha)
  {
    return [&evaluations, &tet, alpha](const Points& points)
    {
      ++evaluations;
      return (points - alpha * tet).squaredNorm();
    };
  };
  Points start = 0.5 * tet;
  starts.Predict(Alpha(0.1), start, distanceFrom(0.1));
  EXPECT_EQ(evaluations, 0) << "behind the last solved blend: no prediction, nothing compared";
  EXPECT_LT((start - 0.5 * tet).norm(), 1e-15);

  starts.Predict(Alpha(0.75), start, distanceFrom(0.75));
  EXPECT_EQ(evaluations, 2) << "the warm start's energy and the one prediction's";
  EXPECT_LT((start - 0.75 * tet).norm(), 1e-12) << "the prediction, of lower energy, is taken";

  // A warm start of lower energy than every prediction stays.
  Points kept = 0.9 * tet;
  starts.Predict(Alpha(0.75), kept, distanceFrom(0.9));
  EXPECT_LT((kept - 0.9 * tet).norm(), 1e-15);
}

TEST(WarmStarts, ACurvedPathWhoseStepsAreNearlyParallelIsPredictedAlongTheCurve)
{
  // Three shapes; the first channel moves linearly, the second along a sine, as the 16-frame
  // finger animation's do: at the fourth frame the combination across the last two steps
  // needs coefficients beyond MaxAcrossSteps (6) in all, and the quadratic along the curve
  // through the last three blends predicts it.
  Points tet(4, 3);
  tet << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  const auto weightsAt = [](int frame)
  {
    const double t = (frame - 1) / 15.0, variation = 0.3 * std::sin(M_PI * t);
    return std::vector<double>{ 1.0 - t - variation, t, variation };
  };
  const auto shapeAt = [&tet](const std::vector<double>& w)
  {
    Points scaled = tet;
    scaled.col(0) *= 1.0 + w[1];
    scaled.col(1) *= 1.0 + 2.0 * w[2];
    scaled.col(2) *= 1.0 + w[1] * w[2];
    return scaled;
  };
  WarmStarts starts;
  starts.Seed({ tet, shapeAt({ 0.0, 1.0, 0.0 }), shapeAt({ 0.0, 0.0, 1.0 }) });
  for (int frame = 1; frame <= 3; ++frame)
  {
    starts.Add(weightsAt(frame), shapeAt(weightsAt(frame)));
  }
  const Points exact = shapeAt(weightsAt(4));
  const auto distance = [&exact](const Points& points) { return (points - exact).squaredNorm(); };
  Points start = shapeAt(weightsAt(3));
  const double step = (start - exact).norm();
  starts.Predict(weightsAt(4), start, distance);
  EXPECT_LT((start - exact).norm(), 0.05 * step) << "the prediction along the curve misses by "
                                                 << (start - exact).norm() / step << " of the step";
}
