// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for vtkSpringBlendFilter: small vtkPolyData made from the fuzzer's bytes,
// with the faults users feed in: non-finite, duplicate and collinear points, line and vertex
// cells, holes, targets with other point counts or other cells, weights of the wrong number or
// sum, Alpha outside [0, 1], an obstacle anywhere. The filter must give either a blend with
// finite points or an error with empty outputs, never crash or hang, and never modify its
// inputs.
//
//   build-fuzz/bin/springblend_filter_fuzz -max_total_time=60
#include "FilterTestUtilities.h" // shapes as vtkPolyData
#include "FuzzBytes.h"

#include "vtkSpringBlendFilter.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkSphere.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

using springblend_fuzz::Bytes;

namespace
{

/// A copy of everything a filter may not change: points and cells.
struct Snapshot
{
  std::vector<double> Coordinates;
  std::vector<vtkIdType> Cells;
  explicit Snapshot(vtkPolyData* data)
  {
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
    {
      double p[3];
      data->GetPoint(i, p);
      Coordinates.insert(Coordinates.end(), p, p + 3);
    }
    for (vtkCellArray* cells : { data->GetVerts(), data->GetLines(), data->GetPolys() })
    {
      vtkIdType n;
      const vtkIdType* ids;
      for (cells->InitTraversal(); cells->GetNextCell(n, ids);)
      {
        Cells.push_back(n);
        Cells.insert(Cells.end(), ids, ids + n);
      }
    }
  }
  bool operator==(const Snapshot& other) const
  {
    // Bitwise: NaN coordinates must stay NaN.
    return Cells == other.Cells && Coordinates.size() == other.Coordinates.size() &&
      std::equal(Coordinates.begin(), Coordinates.end(), other.Coordinates.begin(),
        [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; });
  }
};

vtkSmartPointer<vtkPolyData> Mutated(const springblend_test::Surface& base, Bytes& bytes)
{
  springblend_test::Surface surface = base;
  const Eigen::Index n = surface.Points.rows();
  const double scale = bytes.Next(0.3, 2.0);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      surface.Points(i, c) = scale * surface.Points(i, c) + bytes.Next(-0.2, 0.2);
    }
  }
  const auto point = [&] { return static_cast<Eigen::Index>(bytes.Choice(static_cast<int>(n))); };
  if (bytes.OneIn(12))
  {
    surface.Points(point(), bytes.Choice(3)) = bytes.OneIn(2)
      ? std::numeric_limits<double>::quiet_NaN()
      : std::numeric_limits<double>::infinity();
  }
  if (bytes.OneIn(12))
  {
    surface.Points.row(point()) = surface.Points.row(point()); // a duplicate point
  }
  if (bytes.OneIn(12))
  {
    const auto f =
      static_cast<Eigen::Index>(bytes.Choice(static_cast<int>(surface.Triangles.rows())));
    surface.Points.row(surface.Triangles(f, 2)) = 0.5 *
      (surface.Points.row(surface.Triangles(f, 0)) + surface.Points.row(surface.Triangles(f, 1)));
  }
  if (bytes.OneIn(8))
  {
    surface.Triangles.conservativeResize(surface.Triangles.rows() - 1, 3); // a hole
  }
  auto data = springblend_test::ToPolyData(surface);
  if (bytes.OneIn(12))
  {
    vtkNew<vtkCellArray> lines;
    const vtkIdType ids[2] = { point(), point() };
    lines->InsertNextCell(2, ids);
    data->SetLines(lines);
  }
  if (bytes.OneIn(12))
  {
    vtkNew<vtkCellArray> verts;
    const vtkIdType id = point();
    verts->InsertNextCell(1, &id);
    data->SetVerts(verts);
  }
  if (bytes.OneIn(16))
  {
    data->SetPolys(vtkNew<vtkCellArray>()); // no surface at all
  }
  return data;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  vtkObject::GlobalWarningDisplayOff(); // errors are expected: the fuzzer checks the outcome
  Bytes bytes{ data, size };
  const springblend_test::Surface sphere = springblend_test::MakeSphere(bytes.Choice(2));
  vtkNew<vtkSpringBlendFilter> filter;
  std::vector<vtkSmartPointer<vtkPolyData>> inputs;
  inputs.push_back(Mutated(sphere, bytes));
  filter->SetSourceData(inputs[0]);
  const int targets = bytes.Choice(3); // none is an error too
  for (int k = 0; k < targets; ++k)
  {
    auto target = bytes.OneIn(10) ? inputs[0] : Mutated(sphere, bytes);
    if (bytes.OneIn(12))
    {
      // Other point count: one point less.
      auto shorter = vtkSmartPointer<vtkPolyData>::New();
      shorter->DeepCopy(target);
      shorter->GetPoints()->SetNumberOfPoints(shorter->GetNumberOfPoints() - 1);
      target = shorter;
    }
    inputs.push_back(target);
    filter->AddTargetData(target);
  }
  std::vector<Snapshot> before;
  for (vtkPolyData* input : inputs)
  {
    before.emplace_back(input);
  }
  filter->SetNetworkMode(bytes.Choice(3));
  filter->SetMaxIterations(30);
  vtkNew<vtkSphere> ball;
  if (bytes.OneIn(4))
  {
    ball->SetCenter(bytes.Next(-2, 2), bytes.Next(-2, 2), bytes.Next(-2, 2));
    ball->SetRadius(bytes.Next(0.05, 3.0));
    filter->SetObstacleFunction(ball);
  }
  const int updates = 1 + bytes.Choice(2); // a second update: changed Alpha or weights
  for (int u = 0; u < updates; ++u)
  {
    if (bytes.OneIn(3))
    {
      const int count = 1 + bytes.Choice(4);
      filter->SetNumberOfWeights(count);
      double sum = 0.0;
      for (int k = 1; k < count; ++k)
      {
        const double w = bytes.Next(-1.0, 2.0);
        filter->SetWeight(k, w);
        sum += w;
      }
      filter->SetWeight(0, bytes.OneIn(8) ? 0.5 : 1.0 - sum);
    }
    else
    {
      filter->RemoveAllWeights();
      filter->SetAlpha(bytes.Next(-0.5, 1.5));
    }
    filter->Update();
    vtkUnstructuredGrid* mesh = filter->GetMeshOutput();
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      {
        std::abort(); // a blend must never come back with NaN or infinite points
      }
    }
  }
  for (size_t k = 0; k < inputs.size(); ++k)
  {
    if (!(Snapshot(inputs[k]) == before[k]))
    {
      std::abort(); // the filter modified an input
    }
  }
  return 0;
}
