// SPDX-License-Identifier: BSD-3-Clause
// Acceptance checks on the real shapes of ../shared/data (skipped where it is absent):
// cactus0 -> cactus15 in nine steps on one filter instance.
#include "FilterTestUtilities.h"

#include "vtkSpringBlendFilter.h"
#include "vtkUnstructuredGrid.h"

#include "springblend/blend/SpringBlender.h"
#include "springblend/energy/SpringNetwork.h"
#include "springblend/geometry/Geometry.h"
#include "springblend/network/Embedding.h"
#include "springblend/network/Tetrahedralize.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

using namespace springblend_test;

namespace
{
/// The cactus folder of ../shared/data (skips the test without it) and a filter with
/// cactus0 as the source, its messages observed.
class RealData : public ::testing::Test
{
protected:
  const std::string Folder = SPRINGBLEND_SHARED_DATA "/cactus/";
  vtkNew<vtkSpringBlendFilter> Filter;
  vtkNew<MessageObserver> Messages;

  void SetUp() override
  {
    if (!std::ifstream(Folder + "cactus0.ply").good())
    {
      GTEST_SKIP() << "no " << Folder;
    }
    Messages->Observe(Filter);
    Filter->SetSourceData(ReadPly(Folder + "cactus0.ply"));
  }
};

/// The centaur of ../shared/data/centaur (skips the test without it): centaur0 and centaur1.
class RealDataCentaur : public ::testing::Test
{
protected:
  springblend_test::Surface Source, Target;

  void SetUp() override
  {
    const std::string folder = SPRINGBLEND_SHARED_DATA "/centaur/";
    if (!std::ifstream(folder + "centaur0.off").good())
    {
      GTEST_SKIP() << "no " << folder;
    }
    Source = ToSurface(ReadSurface(folder + "centaur0.off"));
    Target = ToSurface(ReadSurface(folder + "centaur1.off"));
  }
};
} // namespace

TEST_F(RealData, CactusNineStepsOnOneFilterInstance)
{
  Filter->SetTargetData(ReadPly(Folder + "cactus15.ply"));
  for (int step = 1; step <= 9; ++step)
  {
    Filter->SetAlpha(step / 9.0);
    Filter->Update();
    ASSERT_TRUE(Messages->Errors.empty()) << Messages->AllErrors();
    vtkUnstructuredGrid* mesh = Filter->GetMeshOutput();
    EXPECT_EQ(Field(mesh, "Converged"), 1.0) << step;
    EXPECT_LT(std::abs(Field(mesh, "VolumeError")), 0.005) << step;
    EXPECT_LT(Field(mesh, "TriangleAreaDistortionMean"), 0.01) << step;
    std::cout << "cactus alpha " << step / 9.0 << ": " << Field(mesh, "Iterations")
              << " iterations, " << Field(mesh, "SolveSeconds") << " s, volume error "
              << Field(mesh, "VolumeError") << " (linear " << Field(mesh, "LinearVolumeError")
              << ")\n";
  }
  EXPECT_EQ(Filter->GetNetworkBuildCount(), 1) << "the network was rebuilt";
}

TEST_F(RealData, CactusThreeShapesWithWeights)
{
  auto middle = ReadPly(Folder + "cactus13.ply");
  Filter->AddTargetData(middle);
  Filter->AddTargetData(ReadPly(Folder + "cactus15.ply"));
  Filter->SetWeights(std::vector<double>{ 0.0, 1.0, 0.0 });
  Filter->Update();
  ASSERT_TRUE(Messages->Errors.empty()) << Messages->AllErrors();
  EXPECT_LT(springblend::RigidDeviation(
              ToPoints(Filter->GetSurfaceOutput()), ToPoints(middle), middle->GetNumberOfPoints()),
    1e-3 * std::sqrt(middle->GetLength2()));
  Filter->SetWeights(std::vector<double>{ 1.0 / 3, 1.0 / 3, 1.0 / 3 });
  Filter->Update();
  EXPECT_EQ(Field(Filter->GetMeshOutput(), "Converged"), 1.0);
  EXPECT_LT(std::abs(Field(Filter->GetMeshOutput(), "VolumeError")), 0.005);
  std::cout << "cactus (1/3, 1/3, 1/3): volume error "
            << Field(Filter->GetMeshOutput(), "VolumeError") << " (linear "
            << Field(Filter->GetMeshOutput(), "LinearVolumeError") << "), "
            << Field(Filter->GetMeshOutput(), "Iterations") << " iterations\n";
}

TEST(RealDataCow, TheEmbeddingConvergesAndAStalledLBfgsHandsOverToNewton)
{
  // The animal of ../shared/data/cow: L-BFGS on the kept factor crawled against the stiff
  // volume term for minutes while the gradient was measured against the springs' forces
  // alone. Now L-BFGS (the default) embeds it without a stall, truncated Newton where it is
  // asked for too, to the same interior; asked for a tolerance it cannot reach in a few
  // factors (1e-9) L-BFGS stalls and hands over to truncated Newton, which goes further.
  const std::string folder = SPRINGBLEND_SHARED_DATA "/cow/";
  if (!std::ifstream(folder + "cow.obj").good())
  {
    GTEST_SKIP() << "no " << folder;
  }
  const springblend_test::Surface source = ToSurface(ReadSurface(folder + "cow.obj"));
  const springblend_test::Surface target = ToSurface(ReadSurface(folder + "cow-3.obj"));
  ASSERT_EQ(source.Points.rows(), 11666);
  ASSERT_EQ(target.Points.rows(), source.Points.rows());
  const springblend::TetMesh mesh = springblend::Tetrahedralize(source.Points, source.Triangles);
  const springblend::SpringNetwork network =
    springblend::BuildVolumetricNetwork(static_cast<int>(mesh.Coordinates.rows()),
      static_cast<int>(source.Points.rows()), mesh.Tets, source.Triangles, {});
  springblend::EmbeddingOptions options;
  options.Equilibrium.MaxIterations = 1000;
  options.Equilibrium.Method = springblend::EquilibriumMethod::TruncatedNewton;
  const springblend::EmbeddingResult newton =
    springblend::EmbedInterior(network, mesh.Coordinates, target.Points, options);
  std::cout << "truncated Newton: " << newton.TotalIterations << " iterations, "
            << newton.InvertedTets << " inverted\n";
  EXPECT_TRUE(newton.Report.Converged);
  EXPECT_FALSE(newton.Report.Stalled);
  EXPECT_LT(newton.TotalIterations, 30);
  EXPECT_EQ(newton.InvertedTets, 0);
  const double diagonal = springblend::BoundingBoxDiagonal(target.Points);
  options.Equilibrium.Method = springblend::EmbeddingOptions().Equilibrium.Method;
  ASSERT_EQ(options.Equilibrium.Method, springblend::EquilibriumMethod::FactoredQuasiNewton);
  for (const double tolerance : { 1e-6, 1e-9 })
  {
    options.Equilibrium.Tolerance = options.Equilibrium.GradientTolerance = tolerance;
    const springblend::EmbeddingResult quasi =
      springblend::EmbedInterior(network, mesh.Coordinates, target.Points, options);
    std::cout << "L-BFGS on the kept factor, tolerance " << tolerance << ": "
              << quasi.TotalIterations << " iterations, " << quasi.Report.Factorizations
              << " factorizations, stalled " << quasi.Report.Stalled << ", residual "
              << quasi.Report.Residual << ", step " << quasi.Report.Step << ", path "
              << quasi.Report.Path << "\n";
    EXPECT_EQ(quasi.Report.Stalled, tolerance < 1e-6) << "tolerance " << tolerance;
    if (tolerance < 1e-6)
    {
      // Newton goes on from where L-BFGS stalled, down to what the energy resolves in double
      // precision (its steps end at about 1e-18 of the diagonal with the residual between 1e-9
      // and 1e-7, converged or not by a hair).
      EXPECT_NE(quasi.Report.Path.find("stalled -> truncated Newton"), std::string::npos);
      EXPECT_LT(quasi.Report.Residual, 1e-6);
    }
    else
    {
      EXPECT_TRUE(quasi.Report.Converged) << "tolerance " << tolerance;
    }
    EXPECT_LT(quasi.TotalIterations, 200) << "tolerance " << tolerance;
    EXPECT_EQ(quasi.InvertedTets, 0) << "tolerance " << tolerance;
    EXPECT_LT((quasi.Coordinates - newton.Coordinates).rowwise().norm().maxCoeff(), 1e-3 * diagonal)
      << "tolerance " << tolerance;
  }
}

TEST_F(RealDataCentaur, TheFallbacksWindingNumbersFillTheInside)
{
  // The centaur of ../shared/data/centaur crosses itself (5 triangles): the global fallback's
  // kept tets fill the volume the surface encloses, with every winding number by the tree.
  springblend::WindingNumberReport report;
  const auto start = std::chrono::steady_clock::now();
  const springblend::TetMesh mesh =
    springblend::TetrahedralizeByWindingNumber(Source.Points, Source.Triangles, &report);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double filled = springblend::TetrahedronVolumes(mesh.Coordinates, mesh.Tets).sum();
  const double enclosed = springblend::SignedVolume(Source.Points, Source.Triangles);
  std::cout << mesh.Tets.rows() << " tets in " << seconds << " s, of which winding numbers "
            << report.WindingSeconds << " s; filled " << filled << " of " << enclosed << "\n";
  EXPECT_GT(mesh.Tets.rows(), Source.Points.rows());
  EXPECT_NEAR(filled / enclosed, 1.0, 0.03);
}

TEST_F(RealDataCentaur, TheFirstBlendsRedoWithTheInversionBarrierEnds)
{
  // The centaur's free blend at 0.5 inverts tets that are nearly flat in the target (folds the
  // untangling left at a relative volume of 1e-5); the redo with the inversion barrier crept
  // along walls that thin for minutes. With the barrier's smallest reach it ends, converged,
  // no tet inverted, the triangles less distorted than the linear blend's.
  ASSERT_EQ(Source.Points.rows(), 15768);
  ASSERT_EQ(Target.Points.rows(), Source.Points.rows());
  springblend::SpringBlender blender;
  springblend::BuildOptions options;
  blender.Build({ Source.Points, Target.Points }, Source.Triangles, options);
  springblend::SelfContactOptions off;
  off.Enabled = false;
  blender.SetSelfContact(off);
  const auto start = std::chrono::steady_clock::now();
  const springblend::BlendResult blend = blender.Blend({ 0.5, 0.5 });
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << blend.TotalIterations << " iterations in " << seconds << " s: " << blend.Report.Path
            << "\n";
  EXPECT_TRUE(blend.Report.Converged);
  EXPECT_NE(blend.Report.Path.find("inversion barrier"), std::string::npos);
  EXPECT_LT(blend.TotalIterations, 600);
  // The interpolated rotations at 0.5 invert a tet (the legs), so the first substep starts
  // with the barrier, as the second does after it: neither is solved twice.
  EXPECT_EQ(blend.InversionRedos, 0);
  const springblend::SpringNetwork& network = blender.Network();
  EXPECT_EQ(springblend::CountInvertedTetrahedra(
              springblend::TetrahedronVolumes(blend.Coordinates, network.Tets),
              blender.ShapeTetVolumes()[0]),
    0);
  const int n = static_cast<int>(Source.Points.rows());
  const std::vector<const springblend::Points*> shapes = { &Source.Points, &Target.Points };
  const springblend::DistortionMetrics spring = springblend::ComputeDistortion(
    blend.Coordinates.topRows(n), Source.Triangles, shapes, { 0.5, 0.5 });
  const springblend::DistortionMetrics linear = springblend::ComputeDistortion(
    blend.LinearCoordinates.topRows(n), Source.Triangles, shapes, { 0.5, 0.5 });
  std::cout << "mean triangle area distortion: spring " << spring.TriangleAreaDistortionMean
            << ", linear " << linear.TriangleAreaDistortionMean << "\n";
  EXPECT_LT(spring.TriangleAreaDistortionMean, linear.TriangleAreaDistortionMean);
}

TEST_F(RealDataCentaur, AFirstBlendPastTheMiddleComesFromTheEasierSide)
{
  // At 0.52 the target is the nearest shape, but from it the first free substep falls into a
  // minimum whose crossings the self-contact took over a thousand Newton iterations to undo
  // (285 crossing pairs left). The first substep's energy per squared weight step chooses the
  // source: 313 iterations (391 since a growing sliver's area term weighs up to twice), the
  // crossings only where the shapes cross.
  springblend::SpringBlender blender;
  blender.Build({ Source.Points, Target.Points }, Source.Triangles, springblend::BuildOptions());
  const springblend::BlendResult blend = blender.Blend({ 0.48, 0.52 });
  std::cout << blend.TotalIterations << " iterations, " << blend.SelfIntersections
            << " crossing pairs, " << blend.OwnSelfIntersections << " outside the shapes' own\n";
  EXPECT_LT(blend.TotalIterations, 500);
  EXPECT_EQ(blend.OwnSelfIntersections, 0);
  EXPECT_EQ(springblend::CountInvertedTetrahedra(
              springblend::TetrahedronVolumes(blend.Coordinates, blender.Network().Tets),
              blender.ShapeTetVolumes()[0]),
    0);
}

// A network written by VTK's XML writer and read back blends as the shapes do, within 1e-12
// of the diagonal at three weights: the cactus (volumetric) and the ICT face (a shell).
class RealDataNetworkFile : public ::testing::TestWithParam<std::pair<const char*, const char*>>
{
};

TEST_P(RealDataNetworkFile, BlendsExactlyLikeTheShapes)
{
  const std::string source = SPRINGBLEND_SHARED_DATA "/" + std::string(GetParam().first);
  const std::string target = SPRINGBLEND_SHARED_DATA "/" + std::string(GetParam().second);
  if (!std::ifstream(source).good() || !std::ifstream(target).good())
  {
    GTEST_SKIP() << "no " << source;
  }
  const double deviation = NetworkFileDeviation({ ReadSurface(source), ReadSurface(target) },
    { { 0.7, 0.3 }, { 0.5, 0.5 }, { 0.1, 0.9 } },
    ::testing::TempDir() + "springblend_real" + std::string(1, GetParam().first[0]) + ".vtu");
  std::cout << GetParam().first << ": network file against shapes, largest difference " << deviation
            << " of the diagonal\n";
  EXPECT_LE(deviation, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(CactusAndFace, RealDataNetworkFile,
  ::testing::Values(std::make_pair("cactus/cactus0.ply", "cactus/cactus15.ply"),
    std::make_pair("ict-face-head/generic_neutral_mesh.obj", "ict-face-head/jawOpen.obj")));
