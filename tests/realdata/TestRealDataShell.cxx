// SPDX-License-Identifier: BSD-3-Clause
// Acceptance checks of issue 13 on the real shapes of ../shared/data (skipped where it is
// absent): the ICT face (open) gets a shell whose blends converge like a closed shape's, keep
// the source's points and cells on output 2, distort no more than linear or the
// interpolated-length bound allow, and do not depend on the history; a sweep and a cold blend
// agree on the finger and the cactus too.
#include "FilterTestUtilities.h"
#include "ShellFaceChecks.h"

#include "vtkSpringBlendFilter.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace springblend_test;

namespace
{
const std::string Data = SPRINGBLEND_SHARED_DATA "/";

class Shapes : public ::testing::TestWithParam<std::pair<const char*, const char*>>
{
protected:
  vtkSmartPointer<vtkPolyData> Source, Target;
  void SetUp() override
  {
    const std::string source = Data + GetParam().first, target = Data + GetParam().second;
    if (!std::ifstream(source).good())
    {
      GTEST_SKIP() << "no " << source;
    }
    Source = ReadSurface(source);
    Target = ReadSurface(target);
  }
  vtkSmartPointer<vtkSpringBlendFilter> MakeFilter()
  {
    auto filter = vtkSmartPointer<vtkSpringBlendFilter>::New();
    filter->SetSourceData(Source);
    filter->SetTargetData(Target);
    return filter;
  }
};

} // namespace

/// Sweeps 0 -> 1 in six steps, then 0.5, on one instance, against a cold 0.5 on a fresh one.
TEST_P(Shapes, SweepEqualsColdBlend)
{
  auto cold = MakeFilter();
  cold->SetAlpha(0.5);
  cold->Update();
  ASSERT_EQ(Field(cold->GetMeshOutput(), "Converged"), 1.0);
  auto swept = MakeFilter();
  for (int step = 0; step <= 6; ++step)
  {
    swept->SetAlpha(step / 6.0);
    swept->Update();
    std::cout << GetParam().second << " sweep alpha " << step / 6.0 << ": "
              << Field(swept->GetMeshOutput(), "Iterations") << " iterations, "
              << Field(swept->GetMeshOutput(), "SolveSeconds") << " s, "
              << Field(swept->GetMeshOutput(), "SelfIntersections")
              << " intersecting triangle pairs\n";
    // Self-contact is on: the surface crosses itself at most where the shapes themselves do
    // (the ICT face's neutral and mouthSmile_L cross at the corners of the mouth).
    EXPECT_EQ(Field(swept->GetMeshOutput(), "OwnSelfIntersections"), 0.0) << step;
  }
  const double diagonal = std::sqrt(Source->GetLength2());
  // At 1 the blend is the target, even where the target crosses itself.
  EXPECT_LT(MaxPointDistance(swept->GetSurfaceOutput(), Target), 1e-4 * diagonal);
  for (double alpha : { 1.0, 0.5 })
  {
    swept->SetAlpha(alpha);
    swept->Update();
  }
  EXPECT_LT(MaxPointDistance(swept->GetSurfaceOutput(), cold->GetSurfaceOutput()), 1e-4 * diagonal);
}

INSTANTIATE_TEST_SUITE_P(RealData, Shapes,
  ::testing::Values(std::make_pair("finger/finger0.ply", "finger/finger1.ply"),
    std::make_pair("cactus/cactus0.ply", "cactus/cactus15.ply"),
    std::make_pair("ict-face-head/generic_neutral_mesh.obj", "ict-face-head/jawOpen.obj"),
    std::make_pair("ict-face-head/generic_neutral_mesh.obj", "ict-face-head/mouthSmile_L.obj")));

class Closed : public Shapes
{
};

/// A cold Alpha 0.5 on the closed pairs with the default settings (issue 15): no tet inverted
/// in the embedding or the result, the volume within 0.1 %, the mean triangle area distortion
/// below linear's and within the figures of the pure spring network.
TEST_P(Closed, FreeBlendKeepsVolumeAndEveryTet)
{
  auto filter = MakeFilter();
  filter->SetAlpha(0.5);
  filter->Update();
  vtkUnstructuredGrid* mesh = filter->GetMeshOutput();
  ASSERT_EQ(Field(mesh, "Converged"), 1.0);
  EXPECT_EQ(Field(mesh, "EmbeddingInvertedTets"), 0.0);
  EXPECT_EQ(Field(mesh, "InvertedTets"), 0.0);
  EXPECT_LT(std::abs(Field(mesh, "VolumeError")), 1e-3);
  EXPECT_LT(
    Field(mesh, "TriangleAreaDistortionMean"), Field(mesh, "LinearTriangleAreaDistortionMean"));
  EXPECT_LT(Field(mesh, "TriangleAreaDistortionMean"), 1e-3);
  std::cout << GetParam().second << " alpha 0.5: volume error " << Field(mesh, "VolumeError")
            << ", mean area distortion " << Field(mesh, "TriangleAreaDistortionMean") << "\n";
}

INSTANTIATE_TEST_SUITE_P(RealData, Closed,
  ::testing::Values(std::make_pair("finger/finger0.ply", "finger/finger1.ply"),
    std::make_pair("cactus/cactus0.ply", "cactus/cactus15.ply")));

class Face : public Shapes
{
};

/// A cold Alpha 0.5 on the face: the checks of ShellFaceChecks.h.
TEST_P(Face, ShellBlendConvergesAndDistortsLittle)
{
  CheckShellFaceBlend(Source, Target, GetParam().second);
}

INSTANTIATE_TEST_SUITE_P(RealData, Face,
  ::testing::Values(
    std::make_pair("ict-face-head/generic_neutral_mesh.obj", "ict-face-head/jawOpen.obj"),
    std::make_pair("ict-face-head/generic_neutral_mesh.obj", "ict-face-head/mouthSmile_L.obj")));
