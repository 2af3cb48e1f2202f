// Acceptance checks on the real shapes of ../shared/data (skipped where it is absent):
// cactus0 -> cactus15 in nine steps on one filter instance.
#include "FilterTestUtilities.h"

#include "vtkSpringBlendFilter.h"
#include "vtkUnstructuredGrid.h"

#include "springblend/Geometry.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace springblend_test;

namespace
{
bool Exists(const std::string& path)
{
  return std::ifstream(path).good();
}
} // namespace

TEST(RealData, CactusNineStepsOnOneFilterInstance)
{
  const std::string folder = SPRINGBLEND_SHARED_DATA "/cactus/";
  if (!Exists(folder + "cactus0.ply"))
  {
    GTEST_SKIP() << "no " << folder;
  }
  vtkNew<vtkSpringBlendFilter> filter;
  vtkNew<MessageObserver> messages;
  messages->Observe(filter);
  filter->SetSourceData(ReadPly(folder + "cactus0.ply"));
  filter->SetTargetData(ReadPly(folder + "cactus15.ply"));
  for (int step = 1; step <= 9; ++step)
  {
    filter->SetAlpha(step / 9.0);
    filter->Update();
    ASSERT_TRUE(messages->Errors.empty()) << messages->AllErrors();
    vtkUnstructuredGrid* mesh = filter->GetMeshOutput();
    EXPECT_EQ(Field(mesh, "Converged"), 1.0) << step;
    EXPECT_LT(std::abs(Field(mesh, "VolumeError")), 0.005) << step;
    EXPECT_LT(Field(mesh, "TriangleAreaDistortionMean"), 0.01) << step;
    std::cout << "cactus alpha " << step / 9.0 << ": " << Field(mesh, "Iterations")
              << " iterations, " << Field(mesh, "SolveSeconds") << " s, volume error "
              << Field(mesh, "VolumeError") << " (linear " << Field(mesh, "LinearVolumeError")
              << ")\n";
  }
  EXPECT_EQ(filter->GetNetworkBuildCount(), 1) << "the network was rebuilt";
}

TEST(RealData, CactusThreeShapesWithWeights)
{
  const std::string folder = SPRINGBLEND_SHARED_DATA "/cactus/";
  if (!Exists(folder + "cactus0.ply"))
  {
    GTEST_SKIP() << "no " << folder;
  }
  vtkNew<vtkSpringBlendFilter> filter;
  vtkNew<MessageObserver> messages;
  messages->Observe(filter);
  filter->SetSourceData(ReadPly(folder + "cactus0.ply"));
  auto middle = ReadPly(folder + "cactus13.ply");
  filter->AddTargetData(middle);
  filter->AddTargetData(ReadPly(folder + "cactus15.ply"));
  filter->SetWeights(std::vector<double>{ 0.0, 1.0, 0.0 });
  filter->Update();
  ASSERT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  EXPECT_LT(springblend::RigidDeviation(ToPoints(filter->GetSurfaceOutput()), ToPoints(middle),
              middle->GetNumberOfPoints()),
    1e-3 * std::sqrt(middle->GetLength2()));
  filter->SetWeights(std::vector<double>{ 1.0 / 3, 1.0 / 3, 1.0 / 3 });
  filter->Update();
  EXPECT_EQ(Field(filter->GetMeshOutput(), "Converged"), 1.0);
  EXPECT_LT(std::abs(Field(filter->GetMeshOutput(), "VolumeError")), 0.005);
  std::cout << "cactus (1/3, 1/3, 1/3): volume error " << Field(filter->GetMeshOutput(), "VolumeError")
            << " (linear " << Field(filter->GetMeshOutput(), "LinearVolumeError") << "), "
            << Field(filter->GetMeshOutput(), "Iterations") << " iterations\n";
}
