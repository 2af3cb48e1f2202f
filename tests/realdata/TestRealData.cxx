// SPDX-License-Identifier: BSD-3-Clause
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
