// SPDX-License-Identifier: BSD-3-Clause
// The whole method on generated and real shapes: the end shapes are reproduced, rigid motion
// of the inputs moves the result the same way, and volume is kept where the linear blend
// loses it.
#include "TestShapes.h"

#include "network/Neighbourhood.h"
#include "springblend/blend/Blend.h"
#include "springblend/blend/SpringBlender.h"
#include "springblend/energy/VolumeTerm.h"
#include "springblend/geometry/Geometry.h"
#include "springblend/geometry/SelfIntersection.h"
#include "springblend/network/Embedding.h"
#include "springblend/network/Tetrahedralize.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace springblend;

namespace
{

std::vector<const Points*> Pointers(const std::vector<Points>& shapes)
{
  std::vector<const Points*> pointers;
  for (const Points& shape : shapes)
  {
    pointers.push_back(&shape);
  }
  return pointers;
}

struct BarPair
{
  std::vector<Points> Shapes;
  springblend::Triangles Faces;
};

BarPair MakeBarPair(double bend = M_PI / 2)
{
  const springblend_test::Surface straight = springblend_test::MakeBar(12, 16, 4.0, 0.5, 0.0);
  const springblend_test::Surface bent = springblend_test::MakeBar(12, 16, 4.0, 0.5, bend);
  return { { straight.Points, bent.Points }, straight.Triangles };
}

} // namespace

TEST(SpringBlender, EndWeightsReproduceTheShapesUpToRigidMotion)
{
  const BarPair bars = MakeBarPair();
  SpringBlender blender;
  const BuildReport build = blender.Build(bars.Shapes, bars.Faces);
  ASSERT_TRUE(build.Volumetric);
  EXPECT_EQ(build.InvertedTets[1], 0);
  const double diagonal = BoundingBoxDiagonal(bars.Shapes[0]);
  const Eigen::Index n = bars.Shapes[0].rows();
  for (double alpha : { 0.0, 1.0 })
  {
    const BlendResult result = blender.Blend(AlphaWeights(alpha));
    EXPECT_TRUE(result.Report.Converged);
    const Points& expected = bars.Shapes[alpha == 0.0 ? 0 : 1];
    EXPECT_LT(RigidDeviation(result.Coordinates, expected, n), 1e-6 * diagonal) << alpha;
  }
}

TEST(SpringBlender, KeepsVolumeWhereTheLinearBlendLosesIt)
{
  const BarPair bars = MakeBarPair(M_PI);
  SpringBlender blender;
  blender.Build(bars.Shapes, bars.Faces);
  const std::vector<double> weights = AlphaWeights(0.5);
  const BlendResult result = blender.Blend(weights);
  ASSERT_TRUE(result.Report.Converged);
  const DistortionMetrics spring =
    ComputeDistortion(result.Coordinates, bars.Faces, Pointers(bars.Shapes), weights);
  const DistortionMetrics linear =
    ComputeDistortion(result.LinearCoordinates, bars.Faces, Pointers(bars.Shapes), weights);
  EXPECT_LT(std::abs(spring.VolumeError), 0.01);
  EXPECT_GT(std::abs(linear.VolumeError), 0.05);
  EXPECT_LT(std::abs(spring.VolumeError), 0.2 * std::abs(linear.VolumeError));
  EXPECT_LT(spring.TriangleAreaDistortionMean, linear.TriangleAreaDistortionMean);
}

TEST(SpringBlender, RigidMotionOfAllInputsMovesTheResultTheSameWay)
{
  const BarPair bars = MakeBarPair();
  const double angle = 0.7;
  const Eigen::Vector3d axis(1.0, 2.0, -0.5), shift(3.0, -1.0, 2.0);
  BarPair moved = bars;
  for (Points& shape : moved.Shapes)
  {
    shape = springblend_test::RigidlyMoved(shape, angle, axis, shift);
  }
  // A surface network: TetGen's interior points on a rotated copy of this very symmetric bar
  // are not the rotated interior points (degenerate Delaunay choices), the network would differ.
  BuildOptions surfaceNetwork;
  surfaceNetwork.Mode = NetworkMode::Surface;
  SpringBlender a, b;
  a.Build(bars.Shapes, bars.Faces, surfaceNetwork);
  b.Build(moved.Shapes, moved.Faces, surfaceNetwork);
  const BlendResult ra = a.Blend(AlphaWeights(0.4));
  const BlendResult rb = b.Blend(AlphaWeights(0.4));
  const Eigen::Index n = bars.Shapes[0].rows();
  const Points expected =
    springblend_test::RigidlyMoved(ra.Coordinates.topRows(n), angle, axis, shift);
  const double diagonal = BoundingBoxDiagonal(bars.Shapes[0]);
  EXPECT_LT((rb.Coordinates.topRows(n) - expected).rowwise().norm().maxCoeff(), 1e-5 * diagonal);
}

TEST(SpringBlender, WarmStartsGiveTheSameEquilibriumInFewerIterations)
{
  const BarPair bars = MakeBarPair();
  SpringBlender blender;
  blender.Build(bars.Shapes, bars.Faces);
  const BlendResult first = blender.Blend(AlphaWeights(0.5));
  const BlendResult near = blender.Blend(AlphaWeights(0.55));
  SpringBlender cold;
  cold.Build(bars.Shapes, bars.Faces);
  const BlendResult direct = cold.Blend(AlphaWeights(0.55));
  ASSERT_TRUE(near.Report.Converged && direct.Report.Converged);
  EXPECT_LE(near.TotalIterations, direct.TotalIterations);
  const Eigen::Index n = bars.Shapes[0].rows();
  EXPECT_LT((near.Coordinates - direct.Coordinates).topRows(n).rowwise().norm().maxCoeff(),
    1e-4 * BoundingBoxDiagonal(bars.Shapes[0]));
  EXPECT_GT(first.TotalIterations, 0);
}

TEST(SpringBlender, ACurvedPathOfThreeWeightsIsPredictedAndLandsOnTheColdBlends)
{
  // Straight, bent and thickened bars; the bend moves linearly, the thickening along a
  // parabola, as two animation channels do: the weights leave the line through the last two
  // blends, where the predictor across the recent blends takes over.
  const BarPair bars = MakeBarPair();
  Points thick = bars.Shapes[0];
  thick.col(1) *= 1.3;
  thick.col(2) *= 1.3;
  const std::vector<Points> shapes = { bars.Shapes[0], bars.Shapes[1], thick };
  SpringBlender animated;
  animated.Build(shapes, bars.Faces);
  const auto weightsAt = [](int frame)
  {
    const double t = frame / 8.0, thickening = 0.4 * 4.0 * t * (1.0 - t);
    return std::vector<double>{ 1.0 - 0.6 * t - thickening, 0.6 * t, thickening };
  };
  int predicted = 0, cold = 0;
  const double diagonal = BoundingBoxDiagonal(bars.Shapes[0]);
  const Eigen::Index n = bars.Shapes[0].rows();
  for (int frame = 1; frame <= 6; ++frame)
  {
    const BlendResult step = animated.Blend(weightsAt(frame));
    ASSERT_TRUE(step.Report.Converged);
    if (frame < 4)
    {
      continue; // the predictor needs blends behind it
    }
    SpringBlender fresh;
    fresh.Build(shapes, bars.Faces);
    const BlendResult direct = fresh.Blend(weightsAt(frame));
    ASSERT_TRUE(direct.Report.Converged);
    EXPECT_LT((step.Coordinates - direct.Coordinates).topRows(n).rowwise().norm().maxCoeff(),
      1e-4 * diagonal)
      << "frame " << frame;
    predicted += step.TotalIterations;
    SpringBlender stepwise; // from the frame before without the blends behind it
    stepwise.Build(shapes, bars.Faces);
    stepwise.Blend(weightsAt(frame - 1));
    cold += stepwise.Blend(weightsAt(frame)).TotalIterations;
  }
  EXPECT_LT(predicted, cold) << "predicted " << predicted << " against " << cold;
}

TEST(SpringBlender, ANudgeOfTheWeightsKeepsTheFactorAndLandsOnTheColdBlend)
{
  const BarPair bars = MakeBarPair();
  SpringBlender blender;
  blender.Build(bars.Shapes, bars.Faces);
  for (double alpha : { 0.4, 0.45, 0.5 })
  {
    ASSERT_TRUE(blender.Blend(AlphaWeights(alpha)).Report.Converged);
  }
  const BlendResult nudged = blender.Blend(AlphaWeights(0.5 + 1e-3));
  ASSERT_TRUE(nudged.Report.Converged);
  EXPECT_EQ(nudged.TotalFactorizations, 0) << "the factor kept from Alpha 0.5 was not used";
  EXPECT_LE(nudged.TotalIterations, 5);
  SpringBlender cold;
  cold.Build(bars.Shapes, bars.Faces);
  const BlendResult direct = cold.Blend(AlphaWeights(0.5 + 1e-3));
  const Eigen::Index n = bars.Shapes[0].rows();
  EXPECT_LT((nudged.Coordinates - direct.Coordinates).topRows(n).rowwise().norm().maxCoeff(),
    1e-4 * BoundingBoxDiagonal(bars.Shapes[0]));
}

TEST(SpringBlender, WeightsAreCheckedWithClearMessages)
{
  const BarPair bars = MakeBarPair();
  SpringBlender blender;
  blender.Build(bars.Shapes, bars.Faces);
  auto message = [&](const std::vector<double>& weights)
  {
    try
    {
      blender.Blend(weights);
    }
    catch (const Error& error)
    {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_NE(message({ 0.2, 0.3, 0.5 }).find("expected 2 weights"), std::string::npos);
  EXPECT_NE(message({ 0.2, 0.3 }).find("sum to 0.5, not 1"), std::string::npos);
  EXPECT_EQ(message({ -0.5, 1.5 }), std::string()) << "extrapolation is allowed";
}

TEST(SpringBlender, BadShapesAreRefusedWithTheirFault)
{
  const BarPair bars = MakeBarPair();
  SpringBlender blender;
  auto message = [&](const std::vector<Points>& shapes, const Triangles& triangles)
  {
    try
    {
      blender.Build(shapes, triangles);
    }
    catch (const Error& error)
    {
      return std::string(error.what());
    }
    return std::string();
  };
  std::vector<Points> shapes = bars.Shapes;
  shapes[1].conservativeResize(shapes[1].rows() - 1, 3); // not x = x.topRows(): aliasing
  const std::string expected = "target 1 has " + std::to_string(shapes[1].rows()) +
    " points, the source has " + std::to_string(bars.Shapes[0].rows());
  EXPECT_NE(message(shapes, bars.Faces).find(expected), std::string::npos)
    << message(shapes, bars.Faces);
  shapes = bars.Shapes;
  shapes[1](3, 1) = std::nan("");
  EXPECT_NE(message(shapes, bars.Faces).find("target 1 has non-finite"), std::string::npos);
  shapes = bars.Shapes;
  // Collinear corners (not coincident points, which are a fault of their own).
  shapes[0].row(bars.Faces(5, 1)) =
    0.5 * (shapes[0].row(bars.Faces(5, 0)) + shapes[0].row(bars.Faces(5, 2)));
  EXPECT_NE(message(shapes, bars.Faces).find("degenerate"), std::string::npos);
  Triangles open = bars.Faces.topRows(bars.Faces.rows() - 2);
  BuildOptions volumetric;
  volumetric.Mode = NetworkMode::Volumetric;
  try
  {
    blender.Build(bars.Shapes, open, volumetric);
    FAIL() << "an open surface was accepted for a volumetric network";
  }
  catch (const Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("boundary edges"), std::string::npos);
  }
  EXPECT_FALSE(blender.IsBuilt());
}

TEST(SpringBlender, FingerKeepsVolumeAndArea)
{
  const std::string folder = SPRINGBLEND_TEST_DATA "/finger/";
  const springblend_test::Surface f0 = springblend_test::ReadAsciiPly(folder + "finger0.ply");
  const springblend_test::Surface f1 = springblend_test::ReadAsciiPly(folder + "finger1.ply");
  const std::vector<Points> shapes = { f0.Points, f1.Points };
  SpringBlender blender;
  const BuildReport build = blender.Build(shapes, f0.Triangles);
  ASSERT_TRUE(build.Volumetric);
  const double diagonal = BoundingBoxDiagonal(f0.Points);
  for (double alpha : { 0.25, 0.5, 0.75, 1.0 })
  {
    const std::vector<double> weights = AlphaWeights(alpha);
    const BlendResult result = blender.Blend(weights);
    ASSERT_TRUE(result.Report.Converged) << alpha;
    const DistortionMetrics metrics =
      ComputeDistortion(result.Coordinates, f0.Triangles, Pointers(shapes), weights);
    EXPECT_LT(std::abs(metrics.VolumeError), 0.005) << alpha;
    EXPECT_LT(metrics.TriangleAreaDistortionMean, 0.01) << alpha;
    if (alpha == 1.0)
    {
      EXPECT_LT(RigidDeviation(result.Coordinates, f1.Points, f1.Points.rows()), 1e-4 * diagonal);
    }
  }
}

TEST(SpringBlender, ASelfIntersectingSurfaceBlendsThroughTheWindingNumberFallback)
{
  // Two overlapping spheres merged into one triangle list: TetGen's constrained mode refuses
  // it; the fallback fills the union.
  const springblend_test::Surface a = springblend_test::MakeSphere(2);
  const Eigen::Index n = a.Points.rows();
  Points both(2 * n, 3), apart(2 * n, 3);
  both << a.Points, (a.Points.rowwise() + Eigen::RowVector3d(1.0, 0.1, 0.05));
  // The target: the second ball swung by 25 degrees about the joint, like a bending limb.
  const Points swung = springblend_test::RigidlyMoved(both.bottomRows(n), 25.0 * M_PI / 180.0,
    Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d::Zero());
  const Eigen::RowVector3d joint(0.5, 0.05, 0.0);
  const Points jointMoved = springblend_test::RigidlyMoved(
    joint, 25.0 * M_PI / 180.0, Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d::Zero());
  apart << a.Points, (swung.rowwise() + (joint - jointMoved.row(0)));
  Triangles triangles(2 * a.Triangles.rows(), 3);
  triangles << a.Triangles, (a.Triangles.array() + static_cast<int>(n));
  SpringBlender blender;
  const BuildReport build = blender.Build({ both, apart }, triangles);
  ASSERT_TRUE(build.Volumetric);
  EXPECT_TRUE(build.Fallback);
  ASSERT_FALSE(build.Warnings.empty());
  EXPECT_NE(build.Warnings[0].find("intersects itself"), std::string::npos) << build.Warnings[0];
  EXPECT_GT(blender.Network().NumberOfPoints, 2 * n) << "no interior points";
  // The kept tets fill the union of the two unit balls (about 5.9 for these centres), not
  // their sum (8.4): the overlap is counted once.
  const double filled =
    TetrahedronVolumes(blender.ShapeCoordinates()[0], blender.Network().Tets).sum();
  EXPECT_GT(filled, 4.5);
  EXPECT_LT(filled, 7.0);
  // Interior points embed sensibly: the tets that invert are (almost all) slivers spanned by
  // surface points alone, which the held target surface decides; few with an interior corner.
  const SpringNetwork& network = blender.Network();
  const Eigen::VectorXd target = TetrahedronVolumes(blender.ShapeCoordinates()[1], network.Tets);
  int withInterior = 0;
  for (Eigen::Index t = 0; t < network.Tets.rows(); ++t)
  {
    if (target[t] <= 0.0 && network.Tets.row(t).maxCoeff() >= network.NumberOfSurfacePoints)
    {
      ++withInterior;
    }
  }
  std::cout << build.InvertedTets[1] << " of " << network.Tets.rows() << " tets inverted, "
            << withInterior << " with an interior corner\n";
  EXPECT_LT(withInterior, network.Tets.rows() / 50);
  const BlendResult result = blender.Blend(AlphaWeights(0.5));
  EXPECT_TRUE(result.Report.Converged);
  // No worse than the linear blend on any triangle statistic. (Before the fallback left the
  // buried sheets out of the tets and the tets joining the two balls' surfaces at the crease
  // out, the largest was 10.9 % against 4.6 %: the sheet of one ball buried in the other was
  // tied to the other ball's volume.)
  const std::vector<Points> surfaces = { both, apart };
  const DistortionMetrics spring =
    ComputeDistortion(result.Coordinates, triangles, Pointers(surfaces), AlphaWeights(0.5));
  const DistortionMetrics linear =
    ComputeDistortion(result.LinearCoordinates, triangles, Pointers(surfaces), AlphaWeights(0.5));
  std::cout << "triangle distortion mean " << spring.TriangleAreaDistortionMean << " (linear "
            << linear.TriangleAreaDistortionMean << "), max " << spring.TriangleAreaDistortionMax
            << " (linear " << linear.TriangleAreaDistortionMax << "), volume error "
            << spring.VolumeError << " (linear " << linear.VolumeError << "), filled " << filled
            << ", build " << build.TetrahedralizeSeconds << " + " << build.EmbedSeconds
            << " s, blend " << result.Seconds << " s, " << result.TotalIterations
            << " iterations\n";
  EXPECT_LE(spring.TriangleAreaDistortionMean, linear.TriangleAreaDistortionMean);
  EXPECT_LE(spring.TriangleAreaDistortionMax, linear.TriangleAreaDistortionMax);
  EXPECT_LT(RigidDeviation(blender.Blend(AlphaWeights(1.0)).Coordinates, apart, 2 * n),
    1e-5 * BoundingBoxDiagonal(apart));
}

TEST(SpringBlender, ABarSwungOutOfABallItIsFusedWithBlendsNoWorseThanLinear)
{
  // A bar stuck into a ball (its base and the ball's sheet around it buried in each other),
  // swung by 25 degrees about a joint inside the ball: the part of the bar inside the ball moves
  // against the ball's volume, which must not drag it (or the ball's sheet inside the bar).
  const springblend_test::Surface ball = springblend_test::MakeSphere(2);
  const springblend_test::Surface bar = springblend_test::MakeBar(12, 12, 3.0, 0.5, 0.0);
  const Eigen::Index nb = ball.Points.rows(), nr = bar.Points.rows();
  const Points straight = bar.Points.rowwise() + Eigen::RowVector3d(0.0, 0.05, 0.2);
  const Eigen::RowVector3d joint(0.0, 0.0, 0.9);
  const Points swung =
    springblend_test::RigidlyMoved(straight.rowwise() - joint, 25.0 * M_PI / 180.0,
      Eigen::Vector3d(0.0, 1.0, 0.0), Eigen::Vector3d::Zero())
      .rowwise() +
    joint;
  std::vector<Points> shapes(2, Points(nb + nr, 3));
  shapes[0] << ball.Points, straight;
  shapes[1] << ball.Points, swung;
  Triangles triangles(ball.Triangles.rows() + bar.Triangles.rows(), 3);
  triangles << ball.Triangles, (bar.Triangles.array() + static_cast<int>(nb));
  SpringBlender blender;
  const BuildReport build = blender.Build(shapes, triangles);
  ASSERT_TRUE(build.Volumetric);
  EXPECT_TRUE(build.Fallback);
  ASSERT_FALSE(build.Warnings.empty());
  EXPECT_NE(build.Warnings[0].find("buried in another part"), std::string::npos)
    << build.Warnings[0];
  // The kept tets fill the union (about 5.7), not the sum of the two volumes (6.2).
  const double sum =
    SignedVolume(ball.Points, ball.Triangles) + SignedVolume(bar.Points, bar.Triangles);
  const double filled =
    TetrahedronVolumes(blender.ShapeCoordinates()[0], blender.Network().Tets).sum();
  EXPECT_GT(filled, 0.85 * sum);
  EXPECT_LT(filled, 0.96 * sum);
  EXPECT_EQ(build.InvertedTets[1], 0);
  const std::vector<double> weights = AlphaWeights(0.5);
  const BlendResult result = blender.Blend(weights);
  ASSERT_TRUE(result.Report.Converged);
  const DistortionMetrics spring =
    ComputeDistortion(result.Coordinates, triangles, Pointers(shapes), weights);
  const DistortionMetrics linear =
    ComputeDistortion(result.LinearCoordinates, triangles, Pointers(shapes), weights);
  std::cout << "triangle distortion mean " << spring.TriangleAreaDistortionMean << " (linear "
            << linear.TriangleAreaDistortionMean << "), max " << spring.TriangleAreaDistortionMax
            << " (linear " << linear.TriangleAreaDistortionMax << "), volume error "
            << spring.VolumeError << " (linear " << linear.VolumeError << "), filled " << filled
            << " of " << sum << ", build " << build.TetrahedralizeSeconds << " + "
            << build.EmbedSeconds << " s\n";
  EXPECT_LE(spring.TriangleAreaDistortionMean, linear.TriangleAreaDistortionMean);
  EXPECT_LE(spring.TriangleAreaDistortionMax, linear.TriangleAreaDistortionMax);
  EXPECT_LT(std::abs(spring.VolumeError), std::abs(linear.VolumeError));
  EXPECT_LT(RigidDeviation(blender.Blend(AlphaWeights(1.0)).Coordinates, shapes[1], nb + nr),
    1e-5 * BoundingBoxDiagonal(shapes[1]));
}

TEST(Embedding, TheEquilibriumUndoesTheHarmonicMapsInversions)
{
  // A bar folded by 270 degrees: the harmonic extension of the surface displacement folds the
  // interior through itself; the equilibrium of the source's springs and the volume term,
  // untangled where a tet is left inverted, unfolds all of it (the surface allows it).
  const springblend_test::Surface straight = springblend_test::MakeBar(12, 24, 4.0, 0.5, 0.0);
  const springblend_test::Surface folded = springblend_test::MakeBar(12, 24, 4.0, 0.5, 1.5 * M_PI);
  const TetMesh mesh = Tetrahedralize(straight.Points, straight.Triangles);
  const SpringNetwork network = BuildVolumetricNetwork(static_cast<int>(mesh.Coordinates.rows()),
    static_cast<int>(straight.Points.rows()), mesh.Tets, straight.Triangles, {});
  const EmbeddingResult embedding = EmbedInterior(network, mesh.Coordinates, folded.Points);
  std::cout << "harmonic: " << embedding.HarmonicInvertedTets
            << " inverted, equilibrium: " << embedding.InvertedTets << " of " << network.Tets.rows()
            << "\n";
  EXPECT_TRUE(embedding.Report.Converged);
  EXPECT_GT(embedding.HarmonicInvertedTets, 0);
  EXPECT_EQ(embedding.InvertedTets, 0);
}

TEST(Embedding, ASolveOverTheNeighbourhoodOfItsFreePointsIsTheSolveOverTheNetwork)
{
  // The untangling's solves: a slab of a bar's interior points free, pulled by springs whose
  // rest lengths changed and by a volume term; the solve over their neighbourhood (the springs
  // and tets that touch them) ends where the one over the whole network does, in as many
  // iterations, and leaves every other point where it was.
  const springblend_test::Surface bar = springblend_test::MakeBar(12, 48, 8.0, 1.0, 0.0);
  const TetMesh mesh = Tetrahedralize(bar.Points, bar.Triangles);
  const SpringNetwork network = BuildVolumetricNetwork(static_cast<int>(mesh.Coordinates.rows()),
    static_cast<int>(bar.Points.rows()), mesh.Tets, bar.Triangles, {});
  std::vector<bool> fixed(network.NumberOfPoints, true);
  int free = 0;
  for (int p = network.NumberOfSurfacePoints; p < network.NumberOfPoints; ++p)
  {
    fixed[p] = std::abs(mesh.Coordinates(p, 2) - 4.0) > 0.6;
    free += fixed[p] ? 0 : 1;
  }
  std::cout << free << " of " << network.NumberOfPoints << " points free\n";
  ASSERT_GT(free, 3);
  Eigen::VectorXd restLengths = network.Lengths(mesh.Coordinates);
  for (Eigen::Index s = 0; s < restLengths.size(); ++s)
  {
    restLengths[s] *= 1.0 + 0.1 * std::sin(3.0 * static_cast<double>(s));
  }
  Points start = mesh.Coordinates;
  start.col(0) += 0.02 * start.col(1); // a shear of the interior (the fixed points too)
  const Eigen::VectorXd volumes = 0.9 * TetrahedronVolumes(mesh.Coordinates, network.Tets);
  EquilibriumOptions options;
  options.Method = EquilibriumMethod::TruncatedNewton;

  Points whole = start;
  const VolumeTerm volume(network.Tets, volumes, mesh.Coordinates, 10.0);
  const EquilibriumReport all =
    EquilibriumSolver(network, fixed).Solve(restLengths, whole, options, {}, { &volume });

  const Neighbourhood part(network, fixed);
  EXPECT_LT(4 * part.Network.NumberOfSprings(), network.NumberOfSprings());
  const Points partSource = part.PointsOf(mesh.Coordinates);
  const VolumeTerm partVolume(
    part.Network.Tets, Neighbourhood::Of(volumes, part.Tets), partSource, 10.0);
  Points partPoints = part.PointsOf(start);
  const Eigen::VectorXd partRestLengths = Neighbourhood::Of(restLengths, part.Springs);
  const EquilibriumOptions partOptions =
    part.OptionsFor(options, network, start, restLengths, partPoints, partRestLengths, 10.0);
  const EquilibriumReport some =
    EquilibriumSolver(part.Network, part.Fixed)
      .Solve(partRestLengths, partPoints, partOptions, {}, { &partVolume });
  Points local = start;
  part.ScatterFree(partPoints, local);

  std::cout << "whole network: " << all.Iterations << " iterations, " << network.NumberOfSprings()
            << " springs; neighbourhood: " << some.Iterations << " iterations, "
            << part.Network.NumberOfSprings() << " springs, " << free << " free points\n";
  ASSERT_TRUE(all.Converged);
  ASSERT_TRUE(some.Converged);
  EXPECT_GT((whole - start).cwiseAbs().maxCoeff(), 1e-3) << "the free points did not move";
  EXPECT_LT((local - whole).cwiseAbs().maxCoeff(), 1e-6 * BoundingBoxDiagonal(start));
  EXPECT_LE(std::abs(some.Iterations - all.Iterations), 1);
  for (int p = 0; p < network.NumberOfPoints; ++p)
  {
    if (fixed[p])
    {
      EXPECT_EQ(local.row(p), start.row(p)) << "fixed point " << p << " moved";
    }
  }
}

TEST(SpringBlender, SeveralClosedComponentsBlendAsOneNetwork)
{
  // Two separate bars, one of them bending: TetGen meshes both interiors, the network has two
  // components (each blind to its own rigid motion), and the blend keeps both volumes.
  const BarPair bar = MakeBarPair();
  const Eigen::Index n = bar.Shapes[0].rows();
  std::vector<Points> shapes(2, Points(2 * n, 3));
  Triangles faces(2 * bar.Faces.rows(), 3);
  faces << bar.Faces, bar.Faces.array() + static_cast<int>(n);
  const Eigen::RowVector3d offset(3.0, 0.0, 0.0);
  for (int k = 0; k < 2; ++k)
  {
    shapes[k].topRows(n) = bar.Shapes[k];
    shapes[k].bottomRows(n) = bar.Shapes[0].rowwise() + offset; // the second bar stays straight
  }
  SpringBlender blender;
  const BuildReport report = blender.Build(shapes, faces);
  EXPECT_TRUE(report.Volumetric);
  const BlendResult result = blender.Blend({ 0.5, 0.5 });
  ASSERT_TRUE(result.Report.Converged);
  const Points surface = result.Coordinates.topRows(2 * n);
  const DistortionMetrics metrics =
    ComputeDistortion(surface, faces, Pointers(shapes), { 0.5, 0.5 });
  const DistortionMetrics linear =
    ComputeDistortion(0.5 * (shapes[0] + shapes[1]), faces, Pointers(shapes), { 0.5, 0.5 });
  EXPECT_LT(std::abs(metrics.VolumeError), 0.01);
  EXPECT_LT(std::abs(metrics.VolumeError), 0.5 * std::abs(linear.VolumeError));
  // The straight bar keeps its shape: each component ends at its own equilibrium.
  const Points second = surface.bottomRows(n);
  const Points straight = bar.Shapes[0].rowwise() + offset;
  EXPECT_LT(RigidDeviation(second, straight, n), 1e-4 * BoundingBoxDiagonal(straight));
}

TEST(SpringBlender, ANonManifoldSurfaceGetsASurfaceNetworkWithAWarning)
{
  // A fin on a sphere: one extra triangle on an edge that two triangles already share.
  const springblend_test::Surface sphere = springblend_test::MakeSphere(1);
  const Eigen::Index n = sphere.Points.rows();
  const int a = sphere.Triangles(0, 0), b = sphere.Triangles(0, 1);
  Points source(n + 1, 3);
  source.topRows(n) = sphere.Points;
  source.row(n) = 2.0 * (0.5 * (sphere.Points.row(a) + sphere.Points.row(b)));
  Triangles faces(sphere.Triangles.rows() + 1, 3);
  faces << sphere.Triangles, a, b, static_cast<int>(n);
  Points target = source;
  target.row(n) = 1.5 * target.row(n); // the fin grows
  SpringBlender blender;
  const BuildReport report = blender.Build({ source, target }, faces);
  EXPECT_FALSE(report.Volumetric);
  ASSERT_FALSE(report.Warnings.empty());
  EXPECT_NE(report.Warnings[0].find("1 non-manifold edges"), std::string::npos)
    << report.Warnings[0];
  const BlendResult result = blender.Blend({ 0.5, 0.5 });
  EXPECT_TRUE(result.Report.Converged);
  EXPECT_TRUE(result.Coordinates.allFinite());
  // Volumetric on it is an error that names the fault.
  BuildOptions volumetric;
  volumetric.Mode = NetworkMode::Volumetric;
  try
  {
    blender.Build({ source, target }, faces, volumetric);
    ADD_FAILURE() << "a volumetric network was built on a non-manifold surface";
  }
  catch (const Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("1 non-manifold edges"), std::string::npos)
      << error.what();
  }
}

TEST(Embedding, AnInteriorTheTargetCannotHoldEndsWithinItsBudget)
{
  // A ball whose target turns a cap inside out (reflected through the plane z = 0.2, through
  // the rest of the ball): no embedding of the interior is free of inverted tets. The
  // untangling stops within its rounds and its iterations and says what is left.
  const springblend_test::Surface ball = springblend_test::MakeSphere(2);
  Points turned = ball.Points;
  for (Eigen::Index p = 0; p < turned.rows(); ++p)
  {
    if (turned(p, 2) > 0.2)
    {
      turned(p, 2) = 0.2 - 1.5 * (turned(p, 2) - 0.2);
    }
  }
  const TetMesh mesh = Tetrahedralize(ball.Points, ball.Triangles);
  const SpringNetwork network = BuildVolumetricNetwork(static_cast<int>(mesh.Coordinates.rows()),
    static_cast<int>(ball.Points.rows()), mesh.Tets, ball.Triangles, {});
  EmbeddingOptions options;
  options.Equilibrium.MaxIterations = 1000;
  options.UntanglingIterations = 5;
  const EmbeddingResult embedding = EmbedInterior(network, mesh.Coordinates, turned, options);
  std::cout << embedding.InvertedTets << " of " << network.Tets.rows() << " tets inverted after "
            << embedding.UntanglingRounds << " untangling rounds, " << embedding.TotalIterations
            << " iterations\n";
  EXPECT_GT(embedding.InvertedTets, 0);
  EXPECT_LE(embedding.UntanglingRounds, options.UntanglingRounds);
  // The main solve, then each round at most twice its iterations (a redo with the barrier).
  EXPECT_LE(embedding.TotalIterations,
    options.Equilibrium.MaxIterations +
      2 * options.UntanglingRounds * options.UntanglingIterations);
  // Built into a blender, the tets left inverted leave the network with a warning naming them.
  SpringBlender blender;
  BuildOptions build;
  build.Embedding = options;
  const BuildReport report = blender.Build({ ball.Points, turned }, ball.Triangles, build);
  const bool named = std::any_of(report.Warnings.begin(), report.Warnings.end(),
    [](const std::string& w) { return w.find("stay inverted in target 1") != std::string::npos; });
  EXPECT_TRUE(named);
  EXPECT_EQ(report.InvertedTets[1], 0);
  const BlendResult result = blender.Blend(AlphaWeights(0.5));
  EXPECT_TRUE(result.Coordinates.allFinite());
}

TEST(SpringBlender, PartsPressedSlightlyIntoEachOtherArePulledApartForTetGen)
{
  // Two balls whose surfaces overlap by about 5 % of a radius (a hand resting on a thigh): the
  // crossing triangles are pulled apart locally, TetGen's constrained mode fills the surface,
  // and the interior is embedded in the surface as given. Deep overlaps take the global route
  // (ASelfIntersectingSurfaceBlendsThroughTheWindingNumberFallback).
  const springblend_test::Surface a = springblend_test::MakeSphere(3);
  const Eigen::Index n = a.Points.rows();
  Points both(2 * n, 3);
  both << a.Points, (a.Points.rowwise() + Eigen::RowVector3d(1.9, 0.03, 0.02));
  Triangles triangles(2 * a.Triangles.rows(), 3);
  triangles << a.Triangles, (a.Triangles.array() + static_cast<int>(n));
  const std::vector<std::pair<int, int>> crossing = SelfIntersectingTrianglePairs(both, triangles);
  ASSERT_FALSE(crossing.empty());
  SeparationReport separation;
  const Points apart = SeparateSelfIntersections(both, triangles, crossing, &separation);
  EXPECT_EQ(CountSelfIntersections(apart, triangles), 0);
  EXPECT_GT(separation.MovedPoints, 0);
  EXPECT_LT(separation.LargestMove, 0.02);
  // Only the crossing region moved.
  const Eigen::VectorXd moved = (apart - both).rowwise().norm();
  EXPECT_EQ((moved.array() > 0.0).count(), separation.MovedPoints);
  EXPECT_LT(separation.MovedPoints, both.rows() / 10);

  Points target = both;
  target.bottomRows(n) = springblend_test::RigidlyMoved(both.bottomRows(n), 10.0 * M_PI / 180.0,
    Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d::Zero());
  SpringBlender blender;
  const BuildReport build = blender.Build({ both, target }, triangles);
  EXPECT_TRUE(build.Separated);
  EXPECT_FALSE(build.Fallback);
  ASSERT_FALSE(build.Warnings.empty());
  EXPECT_NE(build.Warnings[0].find("pulled apart"), std::string::npos) << build.Warnings[0];
  // The source's network points are the surface as given, not the separated one.
  EXPECT_EQ((blender.ShapeCoordinates()[0].topRows(2 * n) - both).norm(), 0.0);
  const BlendResult result = blender.Blend(AlphaWeights(0.5));
  EXPECT_TRUE(result.Report.Converged);
}
