// SPDX-License-Identifier: BSD-3-Clause
// The checks of an open face's blend (issue 13), shared by the synthetic face's tests and the
// ICT face's realdata tests.
#pragma once

#include "FilterTestUtilities.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSpringBlendFilter.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace springblend_test
{

/// A cold Alpha 0.5 from `source` to `target` (named `name` in the figures it prints): a shell
/// behind the open face, converged, no inverted tet, the source's points and cells on output 2,
/// the mean triangle area distortion within max(linear, 1.1 x the interpolated-length bound);
/// and Newton, the validation path, converged like on a closed shape (at most 20 iterations:
/// no negative-curvature stalls) to the same surface as the default L-BFGS within 1e-4 of the
/// diagonal.
inline void CheckShellFaceBlend(vtkPolyData* source, vtkPolyData* target, const std::string& name)
{
  const auto makeFilter = [&]
  {
    auto filter = vtkSmartPointer<vtkSpringBlendFilter>::New();
    filter->SetSourceData(source);
    filter->SetTargetData(target);
    filter->SetAlpha(0.5);
    return filter;
  };
  auto filter = makeFilter();
  vtkNew<MessageObserver> messages;
  messages->Observe(filter);
  filter->Update();
  ASSERT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  vtkUnstructuredGrid* mesh = filter->GetMeshOutput();
  const vtkIdType n = source->GetNumberOfPoints();
  EXPECT_GT(mesh->GetNumberOfPoints(), n) << "no shell behind the open face";
  EXPECT_EQ(Field(mesh, "Converged"), 1.0);
  EXPECT_EQ(Field(mesh, "InvertedTets"), 0.0);
  EXPECT_EQ(Field(mesh, "EmbeddingInvertedTets"), 0.0);
  vtkPolyData* surface = filter->GetSurfaceOutput();
  ASSERT_EQ(surface->GetNumberOfPoints(), n);
  ASSERT_EQ(surface->GetNumberOfPolys(), source->GetNumberOfPolys());
  EXPECT_EQ(FirstDifferentPolygon(source, surface), -1);
  const auto spring = MeanAreaDistortionAndBound(surface, source, target, 0.5);
  const double linear = Field(mesh, "LinearTriangleAreaDistortionMean");
  EXPECT_LE(spring.first, std::max(linear, 1.1 * spring.second));
  std::cout << name << " alpha 0.5: " << Field(mesh, "Iterations") << " iterations, "
            << Field(mesh, "SolveSeconds") << " s, mean area distortion " << spring.first
            << " (linear " << linear << ", bound " << spring.second << ")\n";
  auto newton = makeFilter();
  newton->SetEquilibriumMethodToNewton();
  newton->Update();
  vtkUnstructuredGrid* newtonMesh = newton->GetMeshOutput();
  EXPECT_EQ(Field(newtonMesh, "Converged"), 1.0);
  EXPECT_LE(Field(newtonMesh, "Iterations"), 20.0);
  EXPECT_LT(
    MaxPointDistance(newton->GetSurfaceOutput(), surface), 1e-4 * std::sqrt(source->GetLength2()));
  std::cout << "  Newton: " << Field(newtonMesh, "Iterations") << " iterations, "
            << Field(newtonMesh, "SolveSeconds") << " s\n";
}

} // namespace springblend_test
