// SPDX-License-Identifier: BSD-3-Clause
// The shell network on a synthetic open face (testing/TestShapes.h MakeMask: a rim, two eyes
// and a mouth, the jaw opening), the checks of the ICT face in tests/realdata on a shape
// that needs no data: a shell behind the face, Newton converging like on a closed shape, no
// inverted tet, the distortion bound, the same answer on every path, the input's points and
// cells on output 2.
#include "FilterTestUtilities.h"
#include "ShellFaceChecks.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkSpringBlendFilter.h"
#include "vtkUnstructuredGrid.h"

#include "springblend/energy/SpringNetwork.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <vector>

using namespace springblend_test;

namespace
{

struct Masks
{
  Surface Neutral = MakeMask(4, 0.0);
  Surface Open = MakeMask(4, 0.35);
  vtkSmartPointer<vtkPolyData> Source = ToPolyData(Neutral);
  vtkSmartPointer<vtkPolyData> Target = ToPolyData(Open);
  double Diagonal = std::sqrt(Source->GetLength2());

  vtkSmartPointer<vtkSpringBlendFilter> MakeFilter() const
  {
    auto filter = vtkSmartPointer<vtkSpringBlendFilter>::New();
    filter->SetSourceData(Source);
    filter->SetTargetData(Target);
    return filter;
  }
};

/// The number of boundary loops (connected sets of boundary edges) of a triangle list.
int BoundaryLoops(const springblend::Triangles& triangles, Eigen::Index points)
{
  std::map<std::pair<int, int>, int> uses;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++uses[std::minmax(triangles(t, k), triangles(t, (k + 1) % 3))];
    }
  }
  std::vector<int> parent(points);
  std::iota(parent.begin(), parent.end(), 0);
  const std::function<int(int)> root = [&](int i)
  { return parent[i] == i ? i : parent[i] = root(parent[i]); };
  std::set<int> onBoundary;
  for (const auto& [edge, count] : uses)
  {
    if (count == 1)
    {
      parent[root(edge.first)] = root(edge.second);
      onBoundary.insert(edge.first);
      onBoundary.insert(edge.second);
    }
  }
  std::set<int> loops;
  for (int p : onBoundary)
  {
    loops.insert(root(p));
  }
  return static_cast<int>(loops.size());
}

const Masks& TheMasks()
{
  static const Masks masks;
  return masks;
}

} // namespace

TEST(ShellFace, TheSyntheticFaceIsAnOpenSurfaceWithFourBoundaryLoops)
{
  const Masks& masks = TheMasks();
  const springblend::SurfaceTopology topology =
    springblend::AnalyzeTopology(masks.Neutral.Triangles);
  EXPECT_EQ(BoundaryLoops(masks.Neutral.Triangles, masks.Neutral.Points.rows()), 4);
  EXPECT_EQ(topology.NonManifoldEdges, 0);
  EXPECT_EQ(topology.InconsistentEdges, 0);
  EXPECT_EQ(masks.Neutral.Points.rows(), masks.Open.Points.rows());
  // The jaw moves, the forehead does not.
  double largest = 0.0;
  for (Eigen::Index p = 0; p < masks.Neutral.Points.rows(); ++p)
  {
    largest = std::max(largest, (masks.Open.Points.row(p) - masks.Neutral.Points.row(p)).norm());
  }
  EXPECT_GT(largest, 0.1 * masks.Diagonal);
}

TEST(ShellFace, AColdBlendConvergesWithoutInvertedTetsAndWithinTheBound)
{
  const Masks& masks = TheMasks();
  CheckShellFaceBlend(masks.Source, masks.Target, "mask");
}

TEST(ShellFace, ASweepLandsOnTheColdBlend)
{
  const Masks& masks = TheMasks();
  auto cold = masks.MakeFilter();
  cold->SetAlpha(0.5);
  cold->Update();
  ASSERT_EQ(Field(cold->GetMeshOutput(), "Converged"), 1.0);
  auto swept = masks.MakeFilter();
  for (double alpha : { 0.0, 0.25, 0.5, 0.75, 1.0, 0.5 })
  {
    swept->SetAlpha(alpha);
    swept->Update();
    ASSERT_EQ(Field(swept->GetMeshOutput(), "Converged"), 1.0) << alpha;
  }
  EXPECT_LT(
    MaxPointDistance(swept->GetSurfaceOutput(), cold->GetSurfaceOutput()), 1e-4 * masks.Diagonal);
}
