// SPDX-License-Identifier: BSD-3-Clause
// vtkBlendDistortionFilter on shapes with known answers.
#include "FilterTestUtilities.h"

#include "vtkBlendDistortionFilter.h"

#include "vtkCellData.h"
#include "vtkPointData.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <gtest/gtest.h>

using namespace springblend_test;

namespace
{

double Metric(vtkBlendDistortionFilter* filter, const char* name)
{
  return filter->GetMetricsOutput()->GetValueByName(0, name).ToDouble();
}

Surface Cube()
{
  // A closed cube of 12 outward triangles.
  Surface cube;
  cube.Points.resize(8, 3);
  cube.Points << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  cube.Triangles.resize(12, 3);
  cube.Triangles << 0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7,
    2, 7, 6, 3, 0, 4, 3, 4, 7;
  return cube;
}

} // namespace

TEST(BlendDistortionFilter, ScaledCubeHasClosedFormErrors)
{
  const Surface cube = Cube();
  Surface scaled = cube;
  const double s = 1.1;
  scaled.Points *= s;
  vtkNew<vtkBlendDistortionFilter> filter;
  filter->SetBlendData(ToPolyData(scaled));
  filter->AddReferenceData(ToPolyData(cube));
  filter->AddReferenceData(ToPolyData(cube));
  filter->SetAlpha(0.3);
  filter->Update();
  EXPECT_NEAR(Metric(filter, "VolumeError"), s * s * s - 1, 1e-12);
  EXPECT_NEAR(Metric(filter, "AreaError"), s * s - 1, 1e-12);
  EXPECT_NEAR(Metric(filter, "TriangleAreaDistortionMean"), s * s - 1, 1e-12);
  EXPECT_NEAR(Metric(filter, "TriangleAreaDistortionMax"), s * s - 1, 1e-12);
  EXPECT_NEAR(Metric(filter, "EdgeStrainMean"), s - 1, 1e-12);
  EXPECT_NEAR(Metric(filter, "EdgeStrainMax"), s - 1, 1e-12);
  vtkPolyData* surface = filter->GetSurfaceOutput();
  ASSERT_NE(surface->GetCellData()->GetArray("AreaDistortion"), nullptr);
  EXPECT_NEAR(surface->GetPointData()->GetArray("EdgeStrain")->GetTuple1(3), s - 1, 1e-12);
}

TEST(BlendDistortionFilter, TheReferenceBlendAgainstTwoScalesIsExactlyWeighted)
{
  // References of scale 1 and 2 blended with weights (0.75, 0.25): the blend with the weighted
  // volume s^3 = 0.75 + 0.25 * 8 has zero volume error.
  const Surface cube = Cube();
  Surface big = cube, blend = cube;
  big.Points *= 2.0;
  blend.Points *= std::cbrt(0.75 + 0.25 * 8.0);
  vtkNew<vtkBlendDistortionFilter> filter;
  filter->SetBlendData(ToPolyData(blend));
  filter->AddReferenceData(ToPolyData(cube));
  filter->AddReferenceData(ToPolyData(big));
  filter->SetWeights({ 0.75, 0.25 });
  filter->Update();
  EXPECT_NEAR(Metric(filter, "VolumeError"), 0.0, 1e-12);
  EXPECT_GT(std::abs(Metric(filter, "AreaError")), 1e-3); // area does not scale the same way
  // Interpolated edge lengths scale the cube by 1.25: area 1.5625 against A* = 1.75.
  EXPECT_NEAR(
    Metric(filter, "InterpolatedLengthTriangleAreaDistortionMean"), 1.0 - 1.5625 / 1.75, 1e-12);
}

TEST(BlendDistortionFilter, ARigidlyMovedShapeHasNoDistortion)
{
  const Surface bar = MakeBar(10, 12, 4.0, 0.5, 0.8);
  Surface moved = bar;
  moved.Points =
    RigidlyMoved(bar.Points, 1.3, Eigen::Vector3d(0.2, 1.0, 0.4), Eigen::Vector3d(5.0, -2.0, 1.0));
  vtkNew<vtkBlendDistortionFilter> filter;
  filter->SetBlendData(ToPolyData(moved));
  filter->AddReferenceData(ToPolyData(bar));
  filter->AddReferenceData(ToPolyData(bar));
  filter->Update();
  for (const char* name :
    { "VolumeError", "AreaError", "TriangleAreaDistortionMean", "TriangleAreaDistortionMax",
      "EdgeStrainMean", "EdgeStrainMax", "InterpolatedLengthTriangleAreaDistortionMean" })
  {
    EXPECT_NEAR(Metric(filter, name), 0.0, 1e-12) << name;
  }
}

TEST(BlendDistortionFilter, MismatchedReferenceIsAnError)
{
  vtkNew<MessageObserver> messages;
  vtkNew<vtkBlendDistortionFilter> filter;
  messages->Observe(filter);
  filter->SetBlendData(ToPolyData(Cube()));
  filter->AddReferenceData(ToPolyData(MakeSphere(1)));
  filter->AddReferenceData(ToPolyData(Cube()));
  filter->Update();
  EXPECT_TRUE(messages->HasError("reference 0 has 42 points, the blend has 8"))
    << messages->AllErrors();
  EXPECT_EQ(filter->GetMetricsOutput()->GetNumberOfColumns(), 0);
}

TEST(BlendDistortionFilter, TrianglesWithoutAPositiveReferenceAreaAreLeftOutAndCounted)
{
  // Two separate right triangles of area 0.5; in the second reference the first is squeezed to
  // a tenth of its area and the second doubled. Weights (-0.25, 1.25) extrapolate the first's
  // reference area to -0.25 * 0.5 + 1.25 * 0.05 < 0; the second's stays positive.
  Surface pair;
  pair.Points.resize(6, 3);
  pair.Points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 3, 0, 0, 4, 0, 0, 3, 1, 0;
  pair.Triangles.resize(2, 3);
  pair.Triangles << 0, 1, 2, 3, 4, 5;
  Surface changed = pair;
  changed.Points(1, 0) = 0.1;
  changed.Points(4, 0) = 5.0;
  vtkNew<vtkBlendDistortionFilter> filter;
  filter->SetBlendData(ToPolyData(pair));
  filter->AddReferenceData(ToPolyData(pair));
  filter->AddReferenceData(ToPolyData(changed));
  filter->SetWeights({ -0.25, 1.25 });
  filter->Update();
  EXPECT_EQ(Metric(filter, "TrianglesLeftOut"), 1.0);
  vtkDataArray* distortion = filter->GetSurfaceOutput()->GetCellData()->GetArray("AreaDistortion");
  ASSERT_NE(distortion, nullptr);
  EXPECT_TRUE(std::isnan(distortion->GetTuple1(0)));
  // The second: area 0.5 against -0.25 * 0.5 + 1.25 * 1 = 1.125.
  const double second = std::abs(0.5 / 1.125 - 1.0);
  EXPECT_NEAR(distortion->GetTuple1(1), second, 1e-12);
  EXPECT_NEAR(Metric(filter, "TriangleAreaDistortionMax"), second, 1e-12);
  EXPECT_NEAR(Metric(filter, "TriangleAreaDistortionMean"), second, 1e-12);
  EXPECT_TRUE(std::isfinite(Metric(filter, "InterpolatedLengthTriangleAreaDistortionMean")));
  // Interpolation (no negative weight) leaves nothing out.
  filter->SetWeights({ 0.5, 0.5 });
  filter->Update();
  EXPECT_EQ(Metric(filter, "TrianglesLeftOut"), 0.0);
}

TEST(BlendDistortionFilter, CountsTheTrianglesThatCrossAnother)
{
  // The cube is closed and clean; pushing one top corner through the bottom makes the top's
  // triangles at that corner cross the bottom face.
  const Surface cube = Cube();
  vtkNew<vtkBlendDistortionFilter> filter;
  filter->SetBlendData(ToPolyData(cube));
  filter->AddReferenceData(ToPolyData(cube));
  filter->AddReferenceData(ToPolyData(cube));
  filter->Update();
  EXPECT_EQ(Metric(filter, "SelfIntersectingTriangles"), 0.0);
  Surface folded = cube;
  folded.Points.row(6) << 0.6, 0.6, -0.5; // corner (1, 1, 1) below the bottom (z = 0)
  filter->SetBlendData(ToPolyData(folded));
  filter->Update();
  EXPECT_GT(Metric(filter, "SelfIntersectingTriangles"), 0.0);
}
